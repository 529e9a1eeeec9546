// Independent runs shared out over worker threads: the pool behind seed batches and studies.
#pragma once

#include <functional>

namespace handover::app {

// Calls run(i) once for each i in [0, count), on `jobs` threads (the calling thread alone for
// jobs ≤ 1), indices started in increasing order. No new index starts once stop() (may be empty)
// returns true or a call of run threw; the calls in progress finish. The first exception thrown
// is rethrown after every thread has been joined.
void runIndicesInParallel(int count, int jobs, const std::function<void(int index)>& run,
                          const std::function<bool()>& stop = {});

}  // namespace handover::app
