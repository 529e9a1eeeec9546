// For the "the tick allocates nothing" tests: linking handover_allocation_counter replaces the
// global operator new/delete of the test executable by counting versions.
#pragma once

namespace handover::testing {

// Number of calls to operator new (any form) since the program started.
long allocationCount();
// The same, counting only the calling thread's (beside driver threads that may allocate).
long allocationCountOnThisThread();

}  // namespace handover::testing
