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
  graph_document.h graph_document.cpp document_replace.cpp document_gestures.cpp
  document_commands.h document_commands.cpp
  editor_layout.h document_subnetworks.cpp
  subnetwork_commands.h subnetwork_commands.cpp
  subnetwork_ports.h subnetwork_ports.cpp
  subnetwork_file.h subnetwork_file.cpp
  graph_file.h graph_file.cpp
  file_paths.h file_paths.cpp
  graph_fragment.h graph_fragment.cpp
  probe.h probe.cpp
  plan.h plan.cpp
  graph_snapshot.h graph_snapshot.cpp
  compile_steps.h compile_steps.cpp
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
  playback.h playback.cpp
  graph_runtime.h graph_runtime.cpp
  probe_csv.h probe_csv.cpp
)
target_include_directories(kg_graph PUBLIC ${CMAKE_SOURCE_DIR})
# Qt6::Gui for exactly one thing: QUndoStack/QUndoCommand, which Qt 6 moved from
# QtWidgets to QtGui. Nothing else of QtGui is used here and no QGuiApplication is
# needed (the CLI runs on QCoreApplication).
# kg_io privately: the shared engine reads graph files only (fixed cap); the static
# libraries that read recordings link their own kg_io, whose recording cap main() sets.
target_link_libraries(kg_graph PUBLIC Qt6::Core Qt6::Gui Eigen3::Eigen PRIVATE kg_io kg_warnings)
set_target_properties(kg_graph PROPERTIES OUTPUT_NAME kinegraph-graph)
