# QtTest suites, one per unit: every tests/tst_<unit>.cpp is its own executable and
# ctest test. GUI-less suites run with QT_QPA_PLATFORM=offscreen.
add_library(kg_test_support STATIC support/test_nodes.h support/test_nodes.cpp support/node_harness.h
  support/mocap_data.h support/nist_data.h support/cli_process.h support/type_builders.h support/example_copy.h)
target_link_libraries(kg_test_support PUBLIC kg_model kg_nodes Qt6::Test PRIVATE kg_warnings)

add_subdirectory(plugins)

file(GLOB KG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tst_*.cpp)
foreach(src ${KG_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kg_test_support kg_cli kg_ui kg_mocap kg_take kg_synthetic kg_capture kg_warnings)
  target_compile_definitions(${name} PRIVATE
    KG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    KG_BINARY_DIR="${CMAKE_BINARY_DIR}"
    KG_PLUGIN_DIR="${KG_PLUGIN_DIR}"
    KG_CLI_PATH="$<TARGET_FILE:kinegraph-cli>"
    KG_EMU_PATH="$<TARGET_FILE:kinegraph-fastrak-emu>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KINEGRAPH_PLUGIN_PATH="
    TIMEOUT 300)
endforeach()
foreach(emu_suite tst_fastrak_live tst_ui_journeys_live)
  if(TARGET ${emu_suite})
    add_dependencies(${emu_suite} kinegraph-fastrak-emu)
  endif()
endforeach()
if(TARGET tst_take_recorder)
  add_dependencies(tst_take_recorder kinegraph-fastrak-emu)
endif()
if(TARGET tst_plugin)
  add_dependencies(tst_plugin kg_test_plugins)
endif()
# The SDK test installs this build's SDK and builds examples/plugins against it with
# the same CMake, generator and compiler.
if(TARGET tst_plugin_sdk)
  add_dependencies(tst_plugin_sdk kg_test_plugins kinegraph-cli)
  target_compile_definitions(tst_plugin_sdk PRIVATE
    KG_CMAKE_COMMAND="${CMAKE_COMMAND}"
    KG_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
    KG_MAKE_PROGRAM="${CMAKE_MAKE_PROGRAM}"
    KG_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    KG_NODE_API_VERSION=${KG_NODE_API_VERSION})
  set_tests_properties(tst_plugin_sdk PROPERTIES TIMEOUT 600)
endif()
# Suites that run kinegraph-cli as a process.
foreach(cli_suite tst_cli tst_cli_eval tst_cli_fit tst_bounded_file tst_input_json tst_ui_viewport tst_fastrak_live
    tst_examples tst_anthropometry tst_calibration tst_take_recorder tst_live_receivers tst_ui_journeys_files
    tst_output_files tst_run_validity)
  if(TARGET ${cli_suite})
    add_dependencies(${cli_suite} kinegraph-cli)
  endif()
endforeach()
# The editor's real-time drag test measures late frames: give it the machine alone.
if(TARGET tst_ui_shell)
  set_tests_properties(tst_ui_shell PROPERTIES RUN_SERIAL TRUE)
endif()
# The VMC-in check compares poses frame by frame: a frame reads each serial's newest
# sample, so a scheduler starved by a parallel suite would mix in the next datagram's.
if(TARGET tst_live_receivers)
  set_tests_properties(tst_live_receivers PROPERTIES RUN_SERIAL TRUE)
endif()
