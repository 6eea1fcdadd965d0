# Benchmarks (KG_BUILD_BENCH). kinegraph-bench-engine measures the engine's
# per-node and per-frame overhead against the same node code called directly.
#
# The bench's own code is always compiled with -O2, even in a Debug configure, so
# the direct baseline is optimised code; the engine it links (kg_graph) keeps the
# build type's flags, which the bench prints: configure Release for real numbers.
add_executable(kinegraph-bench-engine engine_bench.cpp bench_kernels.cpp bench_kernels.h)
target_link_libraries(kinegraph-bench-engine PRIVATE kg_model kg_nodes kg_warnings)
target_compile_options(kinegraph-bench-engine PRIVATE -O2)
target_compile_definitions(kinegraph-bench-engine PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# kinegraph-bench-pipeline: the golf graph per frame and a 1-hour take offline.
add_executable(kinegraph-bench-pipeline pipeline_bench.cpp)
target_link_libraries(kinegraph-bench-pipeline PRIVATE kg_model kg_nodes kg_warnings)
target_compile_definitions(kinegraph-bench-pipeline PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  KG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# kinegraph-bench-edit: one edit on a 1000-node graph, from the edit to the new plan running.
add_executable(kinegraph-bench-edit edit_bench.cpp)
target_link_libraries(kinegraph-bench-edit PRIVATE kg_model kg_nodes kg_warnings)
target_compile_definitions(kinegraph-bench-edit PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# kinegraph-bench-editor: the canvas on a generated 500-node graph (offscreen platform).
add_executable(kinegraph-bench-editor editor_bench.cpp)
target_link_libraries(kinegraph-bench-editor PRIVATE kg_ui kg_warnings)
target_compile_definitions(kinegraph-bench-editor PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# kinegraph-bench-viewport: CPU time of one viewport frame of the sword example (GL
# offscreen under xvfb-run, else the Null backend).
add_executable(kinegraph-bench-viewport viewport_bench.cpp)
target_link_libraries(kinegraph-bench-viewport PRIVATE kg_viewport kg_cli kg_warnings)
target_compile_definitions(kinegraph-bench-viewport PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  KG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# kinegraph-bench-scopes: a scope's redraw with 8 x 2400 points, and the sword pipeline's
# throughput with 8 probes drained by scopes against none (offscreen platform).
add_executable(kinegraph-bench-scopes scope_bench.cpp)
target_link_libraries(kinegraph-bench-scopes PRIVATE kg_ui kg_warnings)
target_compile_definitions(kinegraph-bench-scopes PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  KG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# kinegraph-bench-fit: one `fit --mocap 02_07_iclone.bvh --sport sword` in process,
# its wall time and the process's peak RSS.
add_executable(kinegraph-bench-fit fit_bench.cpp)
target_link_libraries(kinegraph-bench-fit PRIVATE kg_cli kg_warnings)
target_compile_definitions(kinegraph-bench-fit PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  KG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# kinegraph-bench-device: a tracker record's last byte to its pose (p50/p99).
add_executable(kinegraph-bench-device device_bench.cpp)
target_link_libraries(kinegraph-bench-device PRIVATE kg_devices kg_warnings)
target_compile_options(kinegraph-bench-device PRIVATE -O2)

# kinegraph-bench-live: the live outputs' cost on the frame thread, frame to wire,
# and device (the FASTRAK emulator over a pty) to wire.
add_executable(kinegraph-bench-live live_bench.cpp)
target_link_libraries(kinegraph-bench-live PRIVATE kg_cli kg_model kg_nodes kg_warnings)
target_compile_definitions(kinegraph-bench-live PRIVATE KG_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  KG_SOURCE_DIR="${CMAKE_SOURCE_DIR}" KG_EMU_PATH="$<TARGET_FILE:kinegraph-fastrak-emu>")
add_dependencies(kinegraph-bench-live kinegraph-fastrak-emu)
