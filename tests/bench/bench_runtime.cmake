# Worker loop timing (real time at 500 Hz and 1 kHz, synthetic task and the simulated world;
# HANDOVER_BENCH_RUNTIME_SECONDS, default 60)
# and lockstep overhead per tick. The smoke test runs only the quick lockstep one.
add_executable(bench_runtime ${CMAKE_CURRENT_SOURCE_DIR}/bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE handover_runtime handover_app benchmark::benchmark
  handover_build_paths handover_warnings)
handover_use_precompiled_headers(bench_runtime)
handover_add_test(NAME bench_runtime_smoke COMMAND bench_runtime --benchmark_min_time=0.001
  --benchmark_repetitions=1 --benchmark_filter=BM_LockstepTickOverhead)
