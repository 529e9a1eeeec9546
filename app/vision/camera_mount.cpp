// The eye-in-hand camera's mount (gMc) and the twist conversions of the servo.
#include "app/vision/camera_mount.hpp"

#include <cmath>

namespace handover::app {

Eigen::Isometry3d gripperFromCamera(const EyeInHandMount& mount) {
  const Eigen::Vector3d position(-mount.up, -mount.back, 0.0);  // p_c in the grasp frame
  const Eigen::Vector3d z = (-position).normalized();           // optical axis → grasp origin
  Eigen::Vector3d y = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(z) * z;
  y.normalize();                         // image down ≈ x_g
  const Eigen::Vector3d x = y.cross(z);  // image right ≈ z_g
  Eigen::Isometry3d gMc = Eigen::Isometry3d::Identity();
  gMc.linear().col(0) = x;
  gMc.linear().col(1) = y;
  gMc.linear().col(2) = z;
  gMc.translation() = position;
  return gMc;
}

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& pose) {
  vpHomogeneousMatrix m;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 3; ++j) m[i][j] = pose.linear()(i, j);
    m[i][3] = pose.translation()(i);
  }
  return m;
}

core::PlanarTwist gripperTwistFromCamera(const std::array<double, 6>& cameraTwist,
                                         double gripperAngle,
                                         const Eigen::Isometry3d& gripperFromCamera) {
  // Plane coordinates (x, y in the plane, z its normal): R_pg = Rz(θ), R_pc = R_pg·R_gc.
  const Eigen::Matrix3d planeFromGripper =
      Eigen::AngleAxisd(gripperAngle, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Matrix3d planeFromCamera = planeFromGripper * gripperFromCamera.linear();
  const Eigen::Vector3d v =
      planeFromCamera * Eigen::Vector3d(cameraTwist[0], cameraTwist[1], cameraTwist[2]);
  const Eigen::Vector3d w =
      planeFromCamera * Eigen::Vector3d(cameraTwist[3], cameraTwist[4], cameraTwist[5]);
  const Eigen::Vector3d cameraToGripper = -(planeFromGripper * gripperFromCamera.translation());
  const Eigen::Vector3d gripperVelocity = v + w.cross(cameraToGripper);  // lever arm
  core::PlanarTwist twist;
  twist.linear = core::Vector2(gripperVelocity.x(), gripperVelocity.y());  // v_z dropped
  twist.angular = w.z();                                                   // ω_x, ω_y dropped
  return twist;
}

Eigen::Matrix<double, 6, 3> planarCameraTwistBasis(const Eigen::Isometry3d& gripperFromCamera) {
  const Eigen::Matrix3d cameraFromGripper = gripperFromCamera.linear().transpose();
  const Eigen::Vector3d cameraInGripper = gripperFromCamera.translation();  // t_gc
  Eigen::Matrix<double, 6, 3> basis = Eigen::Matrix<double, 6, 3>::Zero();
  basis.block<3, 1>(0, 0) = cameraFromGripper * Eigen::Vector3d::UnitX();
  basis.block<3, 1>(0, 1) = cameraFromGripper * Eigen::Vector3d::UnitY();
  basis.block<3, 1>(0, 2) = cameraFromGripper * Eigen::Vector3d::UnitZ().cross(cameraInGripper);
  basis.block<3, 1>(3, 2) = cameraFromGripper * Eigen::Vector3d::UnitZ();
  return basis;
}

}  // namespace handover::app
