// controller-stream-fuzz RUNS [TICKS] [FIRST_SEED] [JOBS]: the stream fuzz of the controller at
// scale (tests/fuzz/controller_stream_fuzz.hpp), for the figures of a note; prints the counts and
// the first violation, exit status 1 when there is one.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "controller_stream_fuzz.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: controller-stream-fuzz RUNS [TICKS=100] [FIRST_SEED=1] [JOBS=2]\n");
    return 2;
  }
  const unsigned long long runs = std::strtoull(argv[1], nullptr, 10);
  const int ticks = argc > 2 ? std::atoi(argv[2]) : 100;
  const unsigned long long first = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const int jobs = argc > 4 ? std::max(1, std::atoi(argv[4])) : 2;
  std::vector<handover::testing::StreamFuzzResult> parts(static_cast<std::size_t>(jobs));
  std::vector<std::thread> threads;
  const unsigned long long share = (runs + jobs - 1) / jobs;
  for (int j = 0; j < jobs; ++j) {
    const unsigned long long begin = first + j * share;
    const unsigned long long count = j * share >= runs ? 0 : std::min(share, runs - j * share);
    threads.emplace_back([&, j, begin, count] {
      parts[static_cast<std::size_t>(j)] =
          handover::testing::fuzzControllerStreams(begin, count, ticks);
    });
  }
  for (std::thread& t : threads) t.join();
  handover::testing::StreamFuzzResult all;
  for (const auto& p : parts) {
    all.runs += p.runs;
    all.ticks += p.ticks;
    all.corruptedTicks += p.corruptedTicks;
    all.rejectedSamples += p.rejectedSamples;
    all.holdTicks += p.holdTicks;
    all.allocations += p.allocations;
    all.violations += p.violations;
    if (all.firstViolation.empty()) all.firstViolation = p.firstViolation;
  }
  std::printf(
      "runs %llu, ticks %llu (%d each), corrupted ticks %llu, rejected samples %llu, "
      "hold ticks %llu, allocations in the tick %llu, violations %llu%s%s\n",
      static_cast<unsigned long long>(all.runs), static_cast<unsigned long long>(all.ticks), ticks,
      static_cast<unsigned long long>(all.corruptedTicks),
      static_cast<unsigned long long>(all.rejectedSamples),
      static_cast<unsigned long long>(all.holdTicks),
      static_cast<unsigned long long>(all.allocations),
      static_cast<unsigned long long>(all.violations),
      all.firstViolation.empty() ? "" : "; first: ", all.firstViolation.c_str());
  return all.violations == 0 ? 0 : 1;
}
