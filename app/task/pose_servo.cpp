// Time-varying-reference pose servo (the simulated stand-in for Eqs. 4–5).
#include "task/pose_servo.hpp"

#include <algorithm>
#include <cmath>

namespace handover::app {

void PoseServo::start(double time, const PlanarPose& current, const PlanarPose& target,
                      double duration) {
  active_ = true;
  startTime_ = time;
  duration_ = std::max(duration, 1e-3);
  initialOffset_.position = current.position - target.position;
  initialOffset_.angle = std::remainder(current.angle - target.angle, 2.0 * M_PI);
}

PoseServo::Output PoseServo::step(double time, const PlanarPose& current, const PlanarPose& target,
                                  double gain) {
  Output out;
  const double s = std::clamp((time - startTime_) / duration_, 0.0, 1.0);  // Eq. 5 interpolation
  const double rate = (s < 1.0) ? -1.0 / duration_ : 0.0;                  // d(1 − s)/dt
  // p*(t) = target + (1 − s)·offset₀, ṗ* = −offset₀/t_f (target velocity not known: servoed).
  const drivers::sim::Vector2 reference = target.position + (1.0 - s) * initialOffset_.position;
  const double referenceAngle = target.angle + (1.0 - s) * initialOffset_.angle;
  const drivers::sim::Vector2 error = reference - current.position;
  const double angleError = std::remainder(referenceAngle - current.angle, 2.0 * M_PI);
  out.twist.linear = rate * initialOffset_.position + gain * error;
  out.twist.angular = rate * initialOffset_.angle + gain * angleError;
  out.errorNorm = error.norm();
  out.trajectoryEnded = s >= 1.0;
  return out;
}

}  // namespace handover::app
