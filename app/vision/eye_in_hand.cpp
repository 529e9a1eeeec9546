// Geometry of the simulated eye-in-hand camera (gMc, cMo, the grasp view, twist conversion).
#include "app/vision/eye_in_hand.hpp"

namespace handover::app {

namespace sim = drivers::sim;

drivers::SimCameraConfig eyeInHandCameraConfig() {
  drivers::SimCameraConfig config;
  config.width = 640;
  config.height = 480;
  return config;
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

drivers::TexturedObject simulatedObject(const std::string& id, const Eigen::Vector3d& size) {
  std::uint32_t seed = 2166136261u;  // FNV-1a of the id: a fixed texture per object
  for (const char c : id) seed = (seed ^ static_cast<unsigned char>(c)) * 16777619u;
  return drivers::makeTexturedBox("object_" + id, size, seed % 100000u);
}

}  // namespace handover::app
