// The camera's servo inputs (camera_servo.hpp).
#include "app/vision/camera_servo.hpp"

#include <cmath>

#include "app/vision/camera_mount.hpp"
#include "core/geometry/planar.hpp"

namespace handover::app {

core::VisionPipelineConfig cameraServoPipelineConfig(const core::ControlParameters& parameters,
                                                     const Eigen::Isometry3d& gripperFromCamera) {
  core::VisionPipelineConfig config;
  config.trajectoryDuration = parameters.servoTrajectoryTime;  // t_f, Eq. 5
  config.gain = parameters.servoGain;                          // λ, Eq. 4
  config.epsilon = parameters.servoTolerance;                  // ε_v, Eq. 7
  // The planar arm moves the camera in three directions only: Eq. 4 solves for those (instead
  // of projecting a six-DoF twist, whose out-of-plane part would pull the in-plane motion off
  // the grasp), and the grasp guard reads the part of ‖e‖ those motions can reduce — the rest
  // is the fit's out-of-plane estimation error, which no planar motion removes.
  config.twistBasis = planarCameraTwistBasis(gripperFromCamera);
  config.errorNorm = core::ServoErrorNorm::ReachableRms;
  return config;
}

double planarAngleOf(const Eigen::Isometry3d& armPose) noexcept {
  const Eigen::Matrix3d r = core::worldFromPlane().transpose() * armPose.linear();
  return std::atan2(r(1, 0), r(0, 0));
}

void applyCameraServo(const core::VisionOutput& vision, double now, double staleLimit,
                      bool servoing, const Eigen::Isometry3d& armPose,
                      const Eigen::Isometry3d& gripperFromCamera, ControllerTickInputs& inputs,
                      RobotTelemetry& out, std::uint32_t& staleTicks) noexcept {
  const bool fresh = vision.frameCount > 0 && now - vision.stamp <= staleLimit;
  inputs.servoAvailable = fresh && !vision.objectLost;
  inputs.servoErrorNorm = vision.errorNorm;
  inputs.servoTrajectoryEnded = vision.trajectoryEnded;
  if (inputs.servoAvailable) {
    const core::PlanarTwist twist =
        gripperTwistFromCamera(vision.twist, planarAngleOf(armPose), gripperFromCamera);
    inputs.servoTwist << core::worldFromPlane() *
                             Eigen::Vector3d(twist.linear.x(), twist.linear.y(), 0.0),
        core::worldFromPlane() * Eigen::Vector3d(0.0, 0.0, twist.angular);
  }
  out.visionFrames = vision.frameCount;
  out.visionStamp = vision.stamp;
  out.visionGraspReached = inputs.servoAvailable && vision.graspReached;
  // While the servo needs the camera, an output too old to use — or none by the time one is
  // due — is a counted, visible condition, not a silent stop: a slow vision thread (a loaded
  // machine in real time) or a camera that stopped shows here.
  out.visionStale = servoing && !fresh && now > staleLimit;
  if (out.visionStale) ++staleTicks;
  out.visionStaleTicks = staleTicks;
}

}  // namespace handover::app
