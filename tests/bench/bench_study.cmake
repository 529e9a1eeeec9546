# Study throughput: runs per minute of the shipped 60 s H2R → R2H of object A on one and two
# threads (runStudy). The smoke test runs two 1 s runs.
add_executable(bench_study ${CMAKE_CURRENT_SOURCE_DIR}/bench_study.cpp)
target_link_libraries(bench_study PRIVATE handover_study benchmark::benchmark handover_build_paths
  handover_warnings)
add_dependencies(bench_study handover_object_targets)
handover_use_precompiled_headers(bench_study)
handover_add_test(NAME bench_study_smoke COMMAND bench_study --benchmark_min_time=0.001
  --benchmark_repetitions=1)
set_property(TEST bench_study_smoke APPEND PROPERTY ENVIRONMENT
  HANDOVER_BENCH_STUDY_RUNS=2 HANDOVER_BENCH_STUDY_SECONDS=1)
