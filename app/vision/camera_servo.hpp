// The servo's inputs from the camera, for any task (the simulated world's, a hardware rig's): the
// pipeline's configuration from the parameters (t_f, λ, ε_v; Eq. 4 solved for the planar arm's
// three motions), and each tick the newest VisionOutput (docs/method.md §4) — its Eq. 4 camera
// twist turned into the gripper's world twist for the arm, a missing, stale or lost output no servo
// (the FSM stops the arm and does not close), a stale one while the servo needs it counted and
// shown.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "app/control/robot_controller.hpp"
#include "app/runtime/telemetry.hpp"
#include "core/params/control_parameters.hpp"
#include "core/vision/vision_pipeline.hpp"

namespace handover::app {

// The pipeline of an eye-in-hand camera mounted at `gripperFromCamera` on the planar arm.
core::VisionPipelineConfig cameraServoPipelineConfig(const core::ControlParameters& parameters,
                                                     const Eigen::Isometry3d& gripperFromCamera);

// The planar angle of an arm pose (the grasp frame's angle in the handover plane).
double planarAngleOf(const Eigen::Isometry3d& armPose) noexcept;

// Fills the servo inputs and the telemetry's vision fields from `vision` at time `now` (s, the
// clock the outputs are stamped in): fresh when it is at most `staleLimit` old. `servoing`: the
// controller's servo needs the camera now. `staleTicks` counts the ticks it was stale meanwhile.
void applyCameraServo(const core::VisionOutput& vision, double now, double staleLimit,
                      bool servoing, const Eigen::Isometry3d& armPose,
                      const Eigen::Isometry3d& gripperFromCamera, ControllerTickInputs& inputs,
                      RobotTelemetry& out, std::uint32_t& staleTicks) noexcept;

}  // namespace handover::app
