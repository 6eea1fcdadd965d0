# Executables. Thin: they parse arguments and call the libraries.
add_library(kg_cli STATIC cli_common.h cli_common.cpp cli_commands.h cli_run_options.h cli_run_options.cpp
  cli_run.cpp cli_nodes.cpp cli_convert.cpp cli_eval.cpp cli_fit.h cli_fit.cpp cli_fit_csv.cpp cli_format.cpp
  cli_devices.cpp cli_performer.cpp cli_calibrate.cpp cli_foot_pivot.cpp)
target_link_libraries(kg_cli PUBLIC kg_runs PRIVATE kg_warnings)
target_compile_definitions(kg_cli PUBLIC KINEGRAPH_VERSION="${PROJECT_VERSION}")

# render needs QtGui and the viewport renderer; the other commands are QtCore only.
add_executable(kinegraph-cli cli_main.cpp cli_render.cpp)
target_link_libraries(kinegraph-cli PRIVATE kg_cli kg_viewport kg_warnings)

# kinegraph-synth: writes the synthetic performer's takes as take files.
add_executable(kinegraph-synth synth_main.cpp)
target_link_libraries(kinegraph-synth PRIVATE kg_synthetic kg_warnings)

# kinegraph: the editor (ui/); main() only.
add_executable(kinegraph kinegraph/main.cpp)
target_link_libraries(kinegraph PRIVATE kg_ui kg_cli kg_warnings)
target_compile_definitions(kinegraph PRIVATE KG_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples/graphs")

# kinegraph-fastrak-emu: a FASTRAK on a pseudo-terminal (tests, trying live graphs).
add_executable(kinegraph-fastrak-emu fastrak_emu/main.cpp)
target_link_libraries(kinegraph-fastrak-emu PRIVATE kg_polhemus kg_capture kg_take Qt6::Core kg_warnings)
