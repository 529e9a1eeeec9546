# Google Benchmark suite: figures for the closing notes, never pass/fail on speed. ctest runs each
# once for a few milliseconds only to prove it still builds and runs (label `bench`).
set(HANDOVER_TEST_KIND bench)
add_executable(bench_control_tick bench_control_tick.cpp)
target_link_libraries(bench_control_tick PRIVATE handover_core benchmark::benchmark handover_warnings)
handover_use_precompiled_headers(bench_control_tick)
handover_add_test(NAME bench_control_tick_smoke
  COMMAND bench_control_tick --benchmark_min_time=0.001 --benchmark_repetitions=1)

# Each area's benchmarks in its own fragment (bench_<area>.cmake).
foreach(area sim fsm vision runtime ui replay study)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench_${area}.cmake OPTIONAL)
endforeach()
