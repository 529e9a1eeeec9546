// The time-varying reference of Eq. 5: p*_i(t) = T(t)·p_i(0), with T(0) = I, T(t_f) the Eq. 6
// fit, translation interpolated linearly and rotation by slerp on the shortest arc.
#pragma once

#include <Eigen/Core>

#include <span>

#include "core/vision/rigid_fit.hpp"

namespace handover::core {

class ServoReference {
 public:
  // Starts a trajectory at `startTime` towards `finalTransform` = T(t_f) over `duration` = t_f
  // (> 0, else std::invalid_argument).
  void start(const RigidTransform& finalTransform, double duration, double startTime);
  void reset() { started_ = false; }

  bool started() const { return started_; }
  double startTime() const { return startTime_; }
  double duration() const { return duration_; }
  // τ = (t − t0)/t_f clamped to [0, 1].
  double phase(double time) const;
  // The trajectory has ended: t ≥ t0 + t_f.
  bool ended(double time) const { return started_ && phase(time) >= 1.0; }

  // T(t) of Eq. 5; identity before start.
  RigidTransform at(double time) const;
  // p*_i(t) = T(t)·p_i(0) for every initial point; out.size() must equal initial.size().
  void desiredPoints(std::span<const Eigen::Vector3d> initial, double time,
                     std::span<Eigen::Vector3d> out) const;

 private:
  RigidTransform final_;
  double duration_ = 1.0;
  double startTime_ = 0.0;
  bool started_ = false;
};

}  // namespace handover::core
