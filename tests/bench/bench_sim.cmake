# Simulated-world throughput: simulated seconds per wall second (plant alone, 500 Hz ticks).
add_executable(bench_sim ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE handover_app handover_sim benchmark::benchmark
  handover_build_paths handover_warnings)
handover_use_precompiled_headers(bench_sim)
handover_add_test(NAME bench_sim_smoke COMMAND bench_sim --benchmark_min_time=0.001
  --benchmark_repetitions=1 --benchmark_filter=BM_H2RObjectA)
# One run of ten simulated seconds proves it runs (the figures come from scripts/bench).
set_property(TEST bench_sim_smoke APPEND PROPERTY ENVIRONMENT HANDOVER_BENCH_SIM_ITERATIONS=1)
