# The window: frame time with every plot live, the worker's period with the window open vs
# headless, resident memory over a long run. The smoke test runs the frame benchmark briefly.
add_executable(bench_ui ${CMAKE_CURRENT_SOURCE_DIR}/bench_ui.cpp)
target_link_libraries(bench_ui PRIVATE handover_ui benchmark::benchmark handover_build_paths
  handover_warnings)
add_dependencies(bench_ui handover_object_targets)
target_include_directories(bench_ui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration)
handover_add_test(NAME bench_ui_smoke COMMAND bench_ui --benchmark_min_time=0.001
  --benchmark_repetitions=1 --benchmark_filter=BM_GuiFrame)
