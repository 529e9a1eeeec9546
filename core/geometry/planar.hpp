// The handover plane: every body of a handover (the simulated world's, a planar arm's, the eye-in-
// hand camera's view of them) moves in one vertical plane, the plane perpendicular to all grasp
// axes: plane x = world x, plane y = world z (up), plane normal = −world y = the grasp z axis of
// every gripper. Angles are about that normal.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace handover::core {

using Vector2 = Eigen::Vector2d;

struct PlanarPose {
  Vector2 position = Vector2::Zero();  // m, in the plane
  double angle = 0.0;                  // rad
};

struct PlanarTwist {
  Vector2 linear = Vector2::Zero();  // m/s
  double angular = 0.0;              // rad/s
};

inline Eigen::Matrix2d rotation2(double angle) {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}
// ⊥a = (−a_y, a_x): velocity of point a under a unit rotation.
inline Vector2 perpendicular(const Vector2& a) {
  return {-a.y(), a.x()};
}
inline double cross2(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// World-from-plane rotation: columns are the plane's x, y and normal in the world.
inline Eigen::Matrix3d worldFromPlane() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(1, 0, 0);
  r.col(1) = Eigen::Vector3d(0, 0, 1);
  r.col(2) = Eigen::Vector3d(0, -1, 0);
  return r;
}

// A planar pose as a 3-D pose in the world (the plane passes through the world origin).
inline Eigen::Isometry3d worldPose(const PlanarPose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = worldFromPlane() * Eigen::AngleAxisd(pose.angle, Eigen::Vector3d::UnitZ()).matrix();
  t.translation() = worldFromPlane() * Eigen::Vector3d(pose.position.x(), pose.position.y(), 0.0);
  return t;
}

constexpr double kGravity = 9.81;

}  // namespace handover::core
