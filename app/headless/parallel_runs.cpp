// The pool of parallel_runs.hpp: an atomic next index, a stop check before each start, the first
// error kept and rethrown after the join.
#include "app/headless/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <omp.h>

namespace handover::app {

void runIndicesInParallel(int count, int jobs, const std::function<void(int index)>& run,
                          const std::function<bool()>& stop) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex errorLock;
  std::exception_ptr firstError;
  const int threads = std::clamp(jobs, 1, std::max(count, 1));
  auto worker = [&] {
    // Each run keeps to its thread, one job or several: the OpenMP threads the vision libraries
    // start inside a run only spin — against the other runs with several jobs (a third of a
    // run's CPU time on 2 cores, bench_study), and even alone (one job, 8 runs of the 60 s
    // H2R → R2H: 7.7 s wall / 12.9 s CPU with them, 7.3 s / 8.3 s without). The results do not
    // depend on it. The setting is this thread's own (the window's live run keeps its threads).
    omp_set_num_threads(1);
    while (!failed.load() && !(stop && stop())) {
      const int i = next++;
      if (i >= count) return;
      try {
        run(i);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(errorLock);
        if (!firstError) firstError = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  if (threads == 1) {
    const int callersThreads = omp_get_max_threads();  // worker() runs on the caller's thread
    worker();
    omp_set_num_threads(callersThreads);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int j = 0; j < threads; ++j) pool.emplace_back(worker);
    for (std::thread& thread : pool) thread.join();
  }
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace handover::app
