# The engine. A shared library: the host and every node plugin must see one
# TypeTable and one registry, so it cannot be linked statically into both.
add_library(kg_graph SHARED
  value_types.h value_types.cpp
  params.h params.cpp
  node.h node.cpp
  param_binding.h spec_node.h node_spec.h
  node_library.h
  node_registry.h node_registry.cpp
  plugin_loader.h plugin_loader.cpp
  link_rules.h link_rules.cpp
  probe.h probe.cpp
  plan.h plan.cpp
  graph_snapshot.h graph_snapshot.cpp
  compile_steps.h compile_steps.cpp compile_context.cpp
  graph_context.h graph_context.cpp
  compiler.h compiler.cpp
  resource_cache.h resource_cache.cpp
  compile_worker.h compile_worker.cpp
  node_status.h node_status.cpp
  probe_history.h probe_history.cpp
  json_file.h json_file.cpp
  cycle_clock.h cycle_clock.cpp
  spsc_queue.h
  triple_buffer.h
  frame_clock.h frame_clock.cpp
  transport_clock.h transport_clock.cpp
  scheduler.h scheduler.cpp
  graph_rate.h graph_rate.cpp
  live_source.h live_source.cpp
  one_euro.h
)
# In the tree, headers are found as "graph/node.h" from the source root; installed,
# as the same "graph/node.h" under include/kinegraph (the SDK below).
target_include_directories(kg_graph PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kinegraph>)
target_compile_features(kg_graph PUBLIC cxx_std_20)
# QtCore only: a node plugin links this and nothing of QtGui (tst_layering checks
# the library's NEEDED entries). kg_io privately (the one JSON reader's bounded file).
target_link_libraries(kg_graph PUBLIC Qt6::Core Eigen3::Eigen PRIVATE kg_io kg_warnings)
# The soname carries the node API version: a plugin links libkinegraph-graph.so.N.
set_target_properties(kg_graph PROPERTIES OUTPUT_NAME kinegraph-graph EXPORT_NAME graph
                      VERSION ${PROJECT_VERSION} SOVERSION ${KG_NODE_API_VERSION})
add_library(Kinegraph::graph ALIAS kg_graph)

# The edit model over the engine: the document with its undo stack, layout and
# subnetworks, graph files and fragments, file paths, the runtime that keeps a
# scheduler in step with a document and its playback, probe CSVs; and the engine's
# document entry points (document_compile.cpp). What the host links, not a plugin.
# Qt6::Gui for exactly one thing: QUndoStack/QUndoCommand, which Qt 6 moved from
# QtWidgets to QtGui; no QGuiApplication is needed (the CLI runs on QCoreApplication).
# kg_io privately: graph files are read with a fixed cap; the static libraries that
# read recordings link their own kg_io, whose recording cap main() sets.
add_library(kg_model STATIC
  graph_document.h graph_document.cpp document_replace.cpp document_gestures.cpp
  document_commands.h document_commands.cpp
  editor_layout.h document_subnetworks.cpp
  subnetwork_commands.h subnetwork_commands.cpp
  subnetwork_ports.h subnetwork_ports.cpp
  subnetwork_file.h subnetwork_file.cpp
  graph_file.h graph_file.cpp
  file_paths.h file_paths.cpp
  graph_fragment.h graph_fragment.cpp
  playback.h playback.cpp
  graph_runtime.h graph_runtime.cpp
  probe_csv.h probe_csv.cpp
  document_compile.cpp
)
target_link_libraries(kg_model PUBLIC kg_graph Qt6::Core Qt6::Gui PRIVATE kg_io kg_warnings)

# ---- The SDK: `cmake --install BUILD --component sdk --prefix P` -------------------
# The headers a node plugin may include (the node API and its declaration helpers, the
# value types and parameters, the registry and the library interface, the real-time
# helpers), libkinegraph-graph, and the CMake package (find_package(Kinegraph) gives
# Kinegraph::graph). Nothing else of the tree is public: tst_plugin_sdk builds
# examples/plugins against exactly this.
set(KG_SDK_HEADERS
  node.h node_spec.h spec_node.h param_binding.h params.h value_types.h
  node_registry.h node_library.h graph_context.h
  one_euro.h spsc_queue.h triple_buffer.h
)
install(FILES ${KG_SDK_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinegraph/graph COMPONENT sdk)
install(TARGETS kg_graph EXPORT KinegraphTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk NAMELINK_COMPONENT sdk)
install(EXPORT KinegraphTargets NAMESPACE Kinegraph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Kinegraph COMPONENT sdk)
set(KG_QT_MIN ${Qt6_VERSION_MAJOR}.${Qt6_VERSION_MINOR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/KinegraphConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/KinegraphConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Kinegraph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/KinegraphConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/KinegraphConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/KinegraphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Kinegraph COMPONENT sdk)
