# Replay re-run time: a 60 s recorded H2R → R2H run of object A (HANDOVER_BENCH_REPLAY_SECONDS)
# read once, then replayed with ψ_z changed each iteration (median and p99). The smoke test
# records two simulated seconds and replays them twice.
add_executable(bench_replay ${CMAKE_CURRENT_SOURCE_DIR}/bench_replay.cpp)
target_link_libraries(bench_replay PRIVATE handover_headless handover_recording
  benchmark::benchmark handover_build_paths handover_warnings)
add_dependencies(bench_replay handover_object_targets)
handover_use_precompiled_headers(bench_replay)
handover_add_test(NAME bench_replay_smoke COMMAND bench_replay --benchmark_min_time=0.001
  --benchmark_repetitions=1)
set_property(TEST bench_replay_smoke APPEND PROPERTY ENVIRONMENT
  HANDOVER_BENCH_REPLAY_SECONDS=2 HANDOVER_BENCH_REPLAY_ITERATIONS=2)
