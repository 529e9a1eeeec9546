// SPEC §6's constraint checked live: the fingertips' force noise, estimated from a run's first
// samples (while the bias is taken), and the noise it leaves on the signals the guards compare
// with ψ_p and (ν_w − ν_s)·|f_z,i^w|.
#pragma once

#include <array>

#include "grasp/grasp_wrench.hpp"

namespace handover::core {

struct SensorNoiseEstimate {
  std::array<Eigen::Vector3d, 2> forceBias{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> forceSigma{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double largestForceSigma = 0.0;  // σ_f: the largest of the six (N)
  int samples = 0;
  bool ready = false;  // the window is full
};

// Mean (the bias, meaningful while nothing touches the fingertips) and noise of each force
// component over a window of fresh samples. The noise from successive differences,
// σ² = Σ(x_k − x_{k−1})² / (2·(n − 1)): white noise counts fully, a load that changes slowly
// (an object already held, an arm moving) does not. Fixed storage: add() never allocates.
class SensorNoiseEstimator {
 public:
  explicit SensorNoiseEstimator(int windowSamples = 100) { reset(windowSamples); }

  void reset(int windowSamples);
  // One fresh sample of both fingertips; ignored once the window is full.
  void add(const Wrench& finger0, const Wrench& finger1) noexcept;
  const SensorNoiseEstimate& estimate() const noexcept { return estimate_; }

 private:
  int window_ = 100;
  std::array<Eigen::Vector3d, 2> sum_{};
  std::array<Eigen::Vector3d, 2> differenceSquares_{};
  std::array<Eigen::Vector3d, 2> previous_{};
  SensorNoiseEstimate estimate_;
};

// σ of a guard signal (f_z^w, f_pull) for fingertip noise σ_f: a component of the sum of both
// fingertips' forces (√2·σ_f), through the guards' first-order low-pass (time constant τ, ticks
// of period T: α = 1 − e^(−T/τ), variance gain α/(2 − α); τ ≤ 0: unfiltered).
double guardSignalNoise(double forceSigma, double filterTime, double period);

}  // namespace handover::core
