// Geometry of the simulated eye-in-hand camera (gMc, cMo, the grasp view, twist conversion).
#include "app/vision/eye_in_hand.hpp"

namespace handover::app {

namespace sim = drivers::sim;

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

drivers::SimCameraConfig eyeInHandCameraConfig() {
  drivers::SimCameraConfig config;
  config.width = 640;
  config.height = 480;
  return config;
}

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& pose) {
  vpHomogeneousMatrix m;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 3; ++j) m[i][j] = pose.linear()(i, j);
    m[i][3] = pose.translation()(i);
  }
  return m;
}

vpHomogeneousMatrix cameraFromObject(const sim::PlanarPose& gripper, const sim::PlanarPose& object,
                                     const Eigen::Isometry3d& gripperFromCamera) {
  const Eigen::Isometry3d wMc = sim::worldPose(gripper) * gripperFromCamera;
  return toVisp(wMc.inverse() * sim::worldPose(object));
}

vpHomogeneousMatrix graspCameraFromObject(const sim::Vector2& graspPoint, double graspAngle,
                                          const Eigen::Isometry3d& gripperFromCamera) {
  // The object frame embeds like the plane (z = plane normal), so oMg is a planar pose too.
  Eigen::Isometry3d oMg = Eigen::Isometry3d::Identity();
  oMg.linear() = Eigen::AngleAxisd(graspAngle, Eigen::Vector3d::UnitZ()).matrix();
  oMg.translation() = Eigen::Vector3d(graspPoint.x(), graspPoint.y(), 0.0);
  return toVisp((oMg * gripperFromCamera).inverse());
}

sim::PlanarTwist gripperTwistFromCamera(const std::array<double, 6>& cameraTwist,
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
  sim::PlanarTwist twist;
  twist.linear = sim::Vector2(gripperVelocity.x(), gripperVelocity.y());  // v_z dropped
  twist.angular = w.z();                                                  // ω_x, ω_y dropped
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

drivers::TexturedObject simulatedObject(const std::string& id, const Eigen::Vector3d& size) {
  std::uint32_t seed = 2166136261u;  // FNV-1a of the id: a fixed texture per object
  for (const char c : id) seed = (seed ^ static_cast<unsigned char>(c)) * 16777619u;
  return drivers::makeTexturedBox("object_" + id, size, seed % 100000u);
}

}  // namespace handover::app
