// Sampling and corruption of the simulated fingertip sensor signals.
#include "drivers/sim/fingertip_sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace handover::drivers::sim {

FingertipSensorModel::FingertipSensorModel(const FingertipSensorParameters& parameters,
                                           double historyStep, std::uint64_t seed,
                                           std::uint64_t stream)
    : parameters_(parameters), random_(seed, stream) {
  delaySteps_ =
      static_cast<std::size_t>(std::lround(std::max(parameters.delay, 0.0) / historyStep));
  history_.resize(delaySteps_ + 1);
  for (auto& finger : bias_) {
    for (int axis = 0; axis < 3; ++axis) {
      finger.force[axis] = random_.gaussian(0.0, parameters.forceBias);
      finger.torque[axis] = random_.gaussian(0.0, parameters.torqueBias);
    }
  }
  latest_.status = DeviceStatus::Stale;  // nothing measured yet
}

double FingertipSensorModel::quantise(double value, double step) const {
  return step > 0.0 ? step * std::round(value / step) : value;
}

core::Wrench FingertipSensorModel::corrupt(const core::Wrench& truth, int finger) {
  core::Wrench sample;
  for (int axis = 0; axis < 3; ++axis) {
    sample.force[axis] = quantise(truth.force[axis] + bias_[finger].force[axis] +
                                      random_.gaussian(0.0, parameters_.forceNoise),
                                  parameters_.forceResolution);
    sample.torque[axis] = quantise(truth.torque[axis] + bias_[finger].torque[axis] +
                                       random_.gaussian(0.0, parameters_.torqueNoise),
                                   parameters_.torqueResolution);
  }
  if (random_.chance(parameters_.spikeProbability)) {
    const int axis = static_cast<int>(random_.uniform(0.0, 2.999));
    const double sign = random_.chance(0.5) ? 1.0 : -1.0;
    sample.force[axis] += sign * parameters_.spikeMagnitude;
    sample.torque[2] += sign * parameters_.spikeMagnitude * 1e-2;
  }
  return sample;
}

void FingertipSensorModel::record(double t, const std::array<core::Wrench, 2>& truth) {
  head_ = (head_ + 1) % history_.size();
  history_[head_] = truth;
  ++recorded_;
  if (t + 1e-9 < nextSample_) return;
  nextSample_ += 1.0 / parameters_.rate;
  if (recorded_ <= delaySteps_) return;  // the first sample needs the full delay
  const std::size_t delayed = (head_ + history_.size() - delaySteps_) % history_.size();
  if (status_ != DeviceStatus::Ok) {
    latest_.status = status_;  // a disconnected sensor sends nothing new
    return;
  }
  if (random_.chance(parameters_.dropoutProbability)) {
    ++dropped_;
    return;
  }
  latest_.stamp = t - parameters_.delay;
  ++latest_.sequence;
  latest_.status = DeviceStatus::Ok;
  for (int finger = 0; finger < 2; ++finger) {
    latest_.fingers[finger] = corrupt(history_[delayed][finger], finger);
  }
  ++taken_;
}

}  // namespace handover::drivers::sim
