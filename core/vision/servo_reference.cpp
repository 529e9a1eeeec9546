// Eq. 5 interpolation: linear in translation, slerp in rotation (shortest arc).
#include "core/vision/servo_reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover::core {

void ServoReference::start(const RigidTransform& finalTransform, double duration,
                           double startTime) {
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("servo reference (Eq. 5): duration t_f must be finite and > 0");
  }
  final_ = finalTransform;
  final_.rotation.normalize();
  // q and −q are the same rotation: keep w ≥ 0 so that slerp from I takes the shortest arc.
  if (final_.rotation.w() < 0.0) final_.rotation.coeffs() = -final_.rotation.coeffs();
  duration_ = duration;
  startTime_ = startTime;
  started_ = true;
}

double ServoReference::phase(double time) const {
  if (!started_) return 0.0;
  return std::clamp((time - startTime_) / duration_, 0.0, 1.0);
}

RigidTransform ServoReference::at(double time) const {
  RigidTransform T;
  if (!started_) return T;
  const double tau = phase(time);
  T.translation = tau * final_.translation;  // linear, T(0) = I
  T.rotation = Eigen::Quaterniond::Identity().slerp(tau, final_.rotation);
  return T;
}

void ServoReference::desiredPoints(std::span<const Eigen::Vector3d> initial, double time,
                                   std::span<Eigen::Vector3d> out) const {
  if (out.size() != initial.size()) {
    throw std::invalid_argument("servo reference (Eq. 5): output size differs from input size");
  }
  const RigidTransform T = at(time);
  for (std::size_t i = 0; i < initial.size(); ++i) out[i] = T.apply(initial[i]);
}

}  // namespace handover::core
