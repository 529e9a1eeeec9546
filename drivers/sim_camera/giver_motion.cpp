// Smooth giver motion segments composed into the object pose.
#include "drivers/sim_camera/giver_motion.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handover::drivers {

GiverMotion::GiverMotion(const vpHomogeneousMatrix& initialPose) : initial_(initialPose) {}

vpHomogeneousMatrix GiverMotion::objectPose(double time) const {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  for (unsigned int i = 0; i < 3; ++i) {
    p[i] = initial_[i][3];
    for (unsigned int j = 0; j < 3; ++j) R(i, j) = initial_[i][j];
  }
  for (const GiverMotionSegment& s : segments_) {
    const double tau = std::clamp((time - s.start) / s.duration, 0.0, 1.0);
    const double a = 0.5 * (1.0 - std::cos(std::numbers::pi * tau));  // 0 → 1, zero end speeds
    R = Eigen::AngleAxisd(a * s.angle, s.axis.normalized()).toRotationMatrix() * R;
    p += a * s.translation;
  }
  vpHomogeneousMatrix M;
  for (unsigned int i = 0; i < 3; ++i) {
    M[i][3] = p[i];
    for (unsigned int j = 0; j < 3; ++j) M[i][j] = R(i, j);
  }
  return M;
}

GiverMotion GiverMotion::paperScenario(const vpHomogeneousMatrix& initialPose, double rotateAt,
                                       double moveAt) {
  GiverMotion m(initialPose);
  m.add({rotateAt, 1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 1.0, 0.3), 0.25});
  m.add({moveAt, 0.5, Eigen::Vector3d(0.02, -0.015, 0.01), Eigen::Vector3d::UnitZ(), 0.0});
  return m;
}

}  // namespace handover::drivers
