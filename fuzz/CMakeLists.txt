# Fuzz targets, one per file loader and per device protocol parser (fuzz_target.h
# says what each checks; fuzz_fastrak, fuzz_liberty and fuzz_session say theirs). With
# KG_SANITIZE=fuzz (the `fuzz` preset: clang, libFuzzer, ASan + UBSan) each is a
# libFuzzer binary kinegraph-fuzz-FORMAT that ctest runs for a fixed number of runs
# from the committed corpus; in every other build each is linked with
# replay_main.cpp (the corpus and 2000 fixed-seed mutations) as ctest fuzz_replay_FORMAT.
set(KG_FUZZ_FORMATS take bvh asf amc graph regression body csv fastrak liberty session osc)
set(KG_FUZZ_RUNS 200000 CACHE STRING "libFuzzer runs per target in ctest")
add_custom_target(kg_fuzzers)
foreach(format ${KG_FUZZ_FORMATS})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${format})
  if(KG_SANITIZE STREQUAL "fuzz")
    set(exe kinegraph-fuzz-${format})
    add_executable(${exe} fuzz_${format}.cpp fuzz_target.h)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch folder in the build, never into the committed corpus.
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/found/${format})
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME fuzz_${format} COMMAND ${exe} -runs=${KG_FUZZ_RUNS} -seed=1 -max_len=65536 -rss_limit_mb=2048
             -timeout=10 ${scratch} ${corpus})
  else()
    set(exe fuzz-replay-${format})
    add_executable(${exe} fuzz_${format}.cpp fuzz_target.h replay_main.cpp)
    add_test(NAME fuzz_replay_${format} COMMAND ${exe} ${corpus} 2000)
  endif()
  target_compile_definitions(${exe} PRIVATE KG_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
  target_link_libraries(${exe} PRIVATE kg_model kg_nodes kg_net kg_mocap kg_take kg_body kg_fitting kg_io kg_polhemus kg_warnings)
  add_dependencies(kg_fuzzers ${exe})
endforeach()
