// Deterministic random numbers for the simulated world: one generator per source, seeded from the
// scenario seed and a stream id, so adding noise somewhere does not shift it elsewhere.
#pragma once

#include <cstdint>
#include <random>

namespace handover::drivers::sim {

class SimRandom {
 public:
  SimRandom(std::uint64_t seed, std::uint64_t stream)
      : engine_(seed * 0x9E3779B97F4A7C15ull + stream * 0xBF58476D1CE4E5B9ull + 1) {}
  double gaussian(double mean, double deviation) {
    return deviation > 0.0 ? mean + deviation * normal_(engine_) : mean;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform_(engine_); }
  bool chance(double probability) { return probability > 0.0 && uniform_(engine_) < probability; }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace handover::drivers::sim
