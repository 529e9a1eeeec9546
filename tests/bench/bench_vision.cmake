# Vision benchmarks (docs/method.md §4): matching, Eq. 6/7 fit, KLT step, servo step at 640×480.
add_executable(bench_vision ${CMAKE_CURRENT_SOURCE_DIR}/bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE handover_sim_camera handover_vision
  benchmark::benchmark handover_warnings)
handover_use_precompiled_headers(bench_vision)
handover_add_test(NAME bench_vision_smoke
  COMMAND bench_vision --benchmark_min_time=0.001 --benchmark_repetitions=1)
