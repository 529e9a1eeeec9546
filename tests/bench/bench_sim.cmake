# Simulated-world throughput: simulated seconds per wall second (plant alone, 500 Hz ticks).
add_executable(bench_sim ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE handover_app handover_sim benchmark::benchmark handover_warnings)
target_compile_definitions(bench_sim PRIVATE HANDOVER_RESOURCE_DIR="${HANDOVER_RESOURCE_DIR}")
add_test(NAME bench_sim_smoke COMMAND bench_sim --benchmark_min_time=0.001 --benchmark_repetitions=1
  --benchmark_filter=BM_H2RObjectA)
