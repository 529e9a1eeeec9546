# Unit tests of the realtime worker (app/runtime) with a scripted test-double task. The allocation
# test replaces global operator new, so it is an executable of its own.
# The worker on its own thread and the exchanges between threads run on the wall clock
# (label realtime: scripts/with-cpu-hogs proves them on a loaded machine).
handover_add_gtest(test_worker SOURCES test_worker.cpp LIBS handover_runtime LABELS realtime)
handover_add_gtest(test_runtime_exchange SOURCES test_runtime_exchange.cpp LIBS handover_runtime
  LABELS realtime)
handover_add_gtest(test_runtime_allocation SOURCES test_runtime_allocation.cpp LIBS handover_runtime handover_allocation_counter)
