// The fingertips' force bias and noise over a run's first samples, and the noise of the guards'
// signals (docs/method.md §6).
#include "core/estimation/sensor_noise.hpp"

#include <algorithm>
#include <cmath>

namespace handover::core {

void SensorNoiseEstimator::reset(int windowSamples) {
  window_ = std::max(windowSamples, 2);
  for (int f = 0; f < 2; ++f) {
    sum_[f].setZero();
    differenceSquares_[f].setZero();
    previous_[f].setZero();
  }
  estimate_ = SensorNoiseEstimate{};
}

void SensorNoiseEstimator::add(const Wrench& finger0, const Wrench& finger1) noexcept {
  if (estimate_.ready) return;
  // A non-finite sample is no sample; a finite one is clamped to what a force can be, so that no
  // sum or square here can overflow (the ports reject implausible samples before; this holds
  // without them).
  if (!finger0.force.allFinite() || !finger1.force.allFinite()) return;
  const std::array<Eigen::Vector3d, 2> forces{
      finger0.force.cwiseMax(-kLargestForce).cwiseMin(kLargestForce),
      finger1.force.cwiseMax(-kLargestForce).cwiseMin(kLargestForce)};
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d& x = forces[static_cast<std::size_t>(f)];
    if (estimate_.samples > 0) differenceSquares_[f] += (x - previous_[f]).cwiseAbs2();
    sum_[f] += x;
    previous_[f] = x;
  }
  const int n = ++estimate_.samples;
  double largest = 0.0;
  for (int f = 0; f < 2; ++f) {
    estimate_.forceBias[f] = sum_[f] / n;
    estimate_.forceSigma[f] = Eigen::Vector3d::Zero();
    if (n > 1) estimate_.forceSigma[f] = (differenceSquares_[f] / (2.0 * (n - 1))).cwiseSqrt();
    largest = std::max(largest, estimate_.forceSigma[f].maxCoeff());
  }
  estimate_.largestForceSigma = largest;
  estimate_.ready = n >= window_;
}

double guardSignalNoise(double forceSigma, double filterTime, double period) {
  const double summed = std::sqrt(2.0) * forceSigma;
  if (!(filterTime > 0.0) || !(period > 0.0)) return summed;
  const double alpha = 1.0 - std::exp(-period / filterTime);
  return summed * std::sqrt(alpha / (2.0 - alpha));
}

const char* noiseRefusalName(NoiseRefusal refusal) {
  switch (refusal) {
    case NoiseRefusal::None:
      return "none";
    case NoiseRefusal::PullThreshold:
      return "psi_p";
    case NoiseRefusal::SharingBand:
      return "(nu_w - nu_s)*|f_z,i^w|";
  }
  return "unknown";
}

void ForceNoiseCheck::reset(const ControlParameters& p) {
  estimator_.reset(static_cast<int>(std::lround(p.noiseWindow * p.loopRate)));
  guardNoise_ = 0.0;
  refusal_ = NoiseRefusal::None;
  hiddenForce_ = 0.0;
  limit_ = 0.0;
  bandChecked_ = false;
}

void ForceNoiseCheck::refuse(NoiseRefusal refusal, double force, double limit) noexcept {
  if (refusal_ != NoiseRefusal::None) return;
  refusal_ = refusal;
  hiddenForce_ = force;
  limit_ = limit;
}

void ForceNoiseCheck::step(const Wrench* finger0, const Wrench* finger1, const ControlParameters& p,
                           double period) noexcept {
  if (finger0 != nullptr && finger1 != nullptr) estimator_.add(*finger0, *finger1);
  const SensorNoiseEstimate& noise = estimator_.estimate();
  if (!noise.ready) return;
  guardNoise_ = guardSignalNoise(noise.largestForceSigma, p.guardFilterTime, period);
  if (p.noiseMargin <= 0.0) return;  // measured and shown, not checked
  const double limit = p.noiseMargin * guardNoise_;
  if (!(p.pullThreshold > limit)) refuse(NoiseRefusal::PullThreshold, p.pullThreshold, limit);
}

void ForceNoiseCheck::checkSharingBand(double initialVerticalForce,
                                       const ControlParameters& p) noexcept {
  if (bandChecked_ || !estimator_.estimate().ready) return;
  bandChecked_ = true;
  if (p.noiseMargin <= 0.0) return;
  const double band = (p.withdrawRatio - p.shareRatio) * std::abs(initialVerticalForce);
  const double limit = p.noiseMargin * guardNoise_;
  if (!(band > limit)) refuse(NoiseRefusal::SharingBand, band, limit);
}

}  // namespace handover::core
