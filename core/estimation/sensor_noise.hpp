// docs/method.md §6's constraint checked live: the fingertips' force noise, estimated from a run's
// first samples (while the bias is taken), the noise it leaves on the signals the guards compare
// with ψ_p and (ν_w − ν_s)·|f_z,i^w|, and the check of those two forces against it.
#pragma once

#include <array>
#include <cstdint>

#include "core/grasp/grasp_wrench.hpp"
#include "core/params/control_parameters.hpp"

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
  // N: a force component beyond this counts as this (no statistic here can overflow).
  static constexpr double kLargestForce = 1e6;

  explicit SensorNoiseEstimator(int windowSamples = 100) { reset(windowSamples); }

  void reset(int windowSamples);
  // One fresh sample of both fingertips; ignored once the window is full, and when not finite.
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

// Which force the measured noise hides: ψ_p (Eqs. 16, 17, 19), or R2H's band
// (ν_w − ν_s)·|f_z,i^w| between Eqs. 14 and 15.
enum class NoiseRefusal : std::uint8_t { None, PullThreshold, SharingBand };
const char* noiseRefusalName(NoiseRefusal refusal);

// docs/method.md §6's constraint checked on the measured noise: over the window (T_n of fresh
// samples) the noise, then ψ_p — and, once R2H's Init has acquired f_z,i^w, its band — against
// k_n·σ_g. The first force found hidden stays the verdict (the noise measured stays what it was).
// k_n ≤ 0: σ_g measured, nothing refused. Fixed storage: every call is allocation-free.
class ForceNoiseCheck {
 public:
  void reset(const ControlParameters& p);  // the window: T_n at the loop rate
  // One tick: a fresh, finite sample (or none), the tick period.
  void step(const Wrench* finger0, const Wrench* finger1, const ControlParameters& p,
            double period) noexcept;
  // R2H: f_z,i^w has been acquired (checked once, after the window).
  void checkSharingBand(double initialVerticalForce, const ControlParameters& p) noexcept;

  const SensorNoiseEstimate& noise() const noexcept { return estimator_.estimate(); }
  double guardNoise() const noexcept { return guardNoise_; }  // σ_g (N), 0 until the window ends
  NoiseRefusal refusal() const noexcept { return refusal_; }
  double hiddenForce() const noexcept { return hiddenForce_; }  // N, the force σ_g hides
  double limit() const noexcept { return limit_; }              // N, k_n·σ_g at the refusal
  bool sharingBandChecked() const noexcept { return bandChecked_; }

 private:
  void refuse(NoiseRefusal refusal, double force, double limit) noexcept;

  SensorNoiseEstimator estimator_;
  double guardNoise_ = 0.0;
  NoiseRefusal refusal_ = NoiseRefusal::None;
  double hiddenForce_ = 0.0;
  double limit_ = 0.0;
  bool bandChecked_ = false;
};

}  // namespace handover::core
