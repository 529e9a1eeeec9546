// The virtual arm: kinematics with limits, lag and relative motions.
#include "drivers/virtual_arm/virtual_arm.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handover::drivers {
namespace {

// Projection of a world-frame twist on the plane (plane x = world x, plane y = world z).
core::PlanarTwist planarPart(const Vector6d& twist) {
  const Eigen::Matrix3d r = core::worldFromPlane();
  const Eigen::Vector3d linear = r.transpose() * twist.head<3>();
  const Eigen::Vector3d angular = r.transpose() * twist.tail<3>();
  return {core::Vector2(linear.x(), linear.y()), angular.z()};
}

core::Vector2 limitRate(const core::Vector2& current, const core::Vector2& target, double maxRate,
                        double h) {
  const core::Vector2 change = target - current;
  const double limit = maxRate * h;
  return change.norm() > limit ? current + change * (limit / change.norm()) : target;
}

}  // namespace

VirtualArm::VirtualArm(VirtualArmParameters parameters, const core::PlanarPose& initialPose)
    : parameters_(parameters), pose_(initialPose) {
  state_.pose = core::worldPose(pose_);
}

void VirtualArm::command(const ArmCommand& command) {
  // A relative motion starts once per id: repeating the same command does not restart it.
  if (command.kind == ArmCommand::Kind::RelativeMotion) {
    if (command.motionId == lastMotionId_) return;
    lastMotionId_ = command.motionId;
    motionPending_ = true;
  }
  active_ = command;
}

core::PlanarTwist VirtualArm::commandedTwist(double t) const {
  switch (active_.kind) {
    case ArmCommand::Kind::Twist:
      return planarPart(active_.twist);
    case ArmCommand::Kind::Stop:
      return {};
    case ArmCommand::Kind::RelativeMotion: {
      if (motionStart_ < 0.0 || active_.duration <= 0.0) return {};
      // Out (and back) with a half-sine speed profile: ∫ = displacement per leg.
      const double leg = active_.duration;
      const double elapsed = t - motionStart_;
      const int legs = active_.returnToStart ? 2 : 1;
      if (elapsed >= legs * leg) return {};
      const Eigen::Vector3d d = core::worldFromPlane().transpose() * active_.displacement;
      const double phase = std::fmod(elapsed, leg) / leg;
      const double sign = elapsed < leg ? 1.0 : -1.0;
      const double speed = std::numbers::pi / (2.0 * leg) * std::sin(std::numbers::pi * phase);
      return {sign * speed * core::Vector2(d.x(), d.y()), 0.0};
    }
  }
  return {};
}

void VirtualArm::setMeasured(const core::PlanarPose& pose, const core::PlanarTwist& twist) {
  state_.pose = core::worldPose(pose);
  const Eigen::Matrix3d r = core::worldFromPlane();
  state_.twist.head<3>() = r * Eigen::Vector3d(twist.linear.x(), twist.linear.y(), 0.0);
  state_.twist.tail<3>() = r * Eigen::Vector3d(0.0, 0.0, twist.angular);
}

void VirtualArm::step(double t, double h) {
  if (motionPending_) {
    motionStart_ = t - h;
    motionPending_ = false;
  }
  core::PlanarTwist target =
      state_.status == DeviceStatus::Ok ? commandedTwist(t) : core::PlanarTwist{};
  // Velocity limits, then the first-order lag, then the acceleration limits.
  if (target.linear.norm() > parameters_.maxLinearSpeed) {
    target.linear *= parameters_.maxLinearSpeed / target.linear.norm();
  }
  target.angular =
      std::clamp(target.angular, -parameters_.maxAngularSpeed, parameters_.maxAngularSpeed);
  const double blend = 1.0 - std::exp(-h / parameters_.lagTimeConstant);
  const core::Vector2 lagged = twist_.linear + blend * (target.linear - twist_.linear);
  const double laggedAngular = twist_.angular + blend * (target.angular - twist_.angular);
  twist_.linear = limitRate(twist_.linear, lagged, parameters_.maxLinearAcceleration, h);
  twist_.angular = twist_.angular + std::clamp(laggedAngular - twist_.angular,
                                               -parameters_.maxAngularAcceleration * h,
                                               parameters_.maxAngularAcceleration * h);
  pose_.position += h * twist_.linear;
  pose_.angle += h * twist_.angular;

  if (active_.kind == ArmCommand::Kind::RelativeMotion && motionStart_ >= 0.0) {
    const int legs = active_.returnToStart ? 2 : 1;
    if (t - motionStart_ >= legs * active_.duration && twist_.linear.norm() < 1e-4) {
      state_.completedMotionId = active_.motionId;
      motionStart_ = -1.0;
      active_.kind = ArmCommand::Kind::Stop;
    }
  }
  state_.stamp = t;
  state_.pose = core::worldPose(pose_);
  const Eigen::Matrix3d r = core::worldFromPlane();
  state_.twist.head<3>() = r * Eigen::Vector3d(twist_.linear.x(), twist_.linear.y(), 0.0);
  state_.twist.tail<3>() = r * Eigen::Vector3d(0.0, 0.0, twist_.angular);
}

}  // namespace handover::drivers
