# handover_runtime: the realtime worker loop (fixed rate or lockstep), its statistics, and the
# lock-free exchanges between the worker and the GUI / headless runner.
find_package(Threads REQUIRED)
add_library(handover_runtime STATIC
  loop_statistics.cpp
  worker.cpp
)
target_link_libraries(handover_runtime PUBLIC handover_controller Threads::Threads
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_runtime)
