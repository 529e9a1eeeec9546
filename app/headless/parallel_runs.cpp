// The pool of parallel_runs.hpp: an atomic next index, a stop check before each start, the first
// error kept and rethrown after the join.
#include "headless/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace handover::app {

void runIndicesInParallel(int count, int jobs, const std::function<void(int index)>& run,
                          const std::function<bool()>& stop) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex errorLock;
  std::exception_ptr firstError;
  auto worker = [&] {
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
  const int threads = std::clamp(jobs, 1, std::max(count, 1));
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int j = 0; j < threads; ++j) pool.emplace_back(worker);
    for (std::thread& thread : pool) thread.join();
  }
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace handover::app
