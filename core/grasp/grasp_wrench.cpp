// Finger-to-grasp-to-world wrench transformations (docs/method.md §1 two fingers, §5 world
// signals).
#include "core/grasp/grasp_wrench.hpp"

#include <cmath>

namespace handover::core {

ContactLoad contactLoadFromWrench(const Wrench& fingertip) {
  ContactLoad load;
  load.normalForce = fingertip.force.z();
  load.tangentialForce = std::hypot(fingertip.force.x(), fingertip.force.y());
  load.torsion = fingertip.torque.z();
  return load;
}

Wrench fingerWrenchInGraspFrame(const Wrench& fingertip, int finger, double fingerOffset) {
  // R = I for finger 0, diag(−1, 1, −1) for finger 1; p = (0, 0, ±offset/2).
  const double sign = (finger == 0) ? 1.0 : -1.0;
  const Eigen::Vector3d force(sign * fingertip.force.x(), fingertip.force.y(),
                              sign * fingertip.force.z());
  const Eigen::Vector3d torque(sign * fingertip.torque.x(), fingertip.torque.y(),
                               sign * fingertip.torque.z());
  const Eigen::Vector3d position(0.0, 0.0, sign * 0.5 * fingerOffset);
  return {force, torque + position.cross(force)};
}

Wrench objectLoadInGraspFrame(const Wrench& finger0, const Wrench& finger1, double fingerOffset) {
  const Wrench w0 = fingerWrenchInGraspFrame(finger0, 0, fingerOffset);
  const Wrench w1 = fingerWrenchInGraspFrame(finger1, 1, fingerOffset);
  return {w0.force + w1.force, w0.torque + w1.torque};
}

WorldLoad worldLoad(const Wrench& graspLoad, const Eigen::Matrix3d& worldFromGrasp) {
  WorldLoad load;
  load.force = worldFromGrasp * graspLoad.force;
  load.verticalForce = load.force.z();
  // y_pull: the grasp y axis projected on the world xy plane, normalised.
  const Eigen::Vector3d graspY = worldFromGrasp.col(1);
  const double horizontal = std::hypot(graspY.x(), graspY.y());
  if (horizontal > 1e-6) {
    load.pullForce = (load.force.x() * graspY.x() + load.force.y() * graspY.y()) / horizontal;
    load.pullDefined = true;
  }
  return load;
}

}  // namespace handover::core
