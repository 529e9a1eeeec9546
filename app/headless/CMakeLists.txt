# handover_headless: the docs/method.md §8 score of a run (RunMetrics), seed batches (seed_batch: the
# headless command's and the window's), the headless runner behind `handover-studio --headless`
# and its recording observer (--record, via handover_recording), and the `--replay` command.
add_library(handover_headless STATIC
  headless_runner.cpp
  recording_observer.cpp
  replay_command.cpp
  run_metrics.cpp
  parallel_runs.cpp
  seed_batch.cpp
)
target_include_directories(handover_headless PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(handover_headless PRIVATE HANDOVER_VERSION="${PROJECT_VERSION}")
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(handover_headless PUBLIC handover_app handover_cli handover_recording Qt6::Core
  PRIVATE handover_warnings OpenMP::OpenMP_CXX)
handover_use_precompiled_headers(handover_headless)
