// The objects' target images (docs/method.md §4, the offline grasp views): the grasps they are
// rendered at by handover_make_object_targets, their file names, and finding the target of a
// robot's grasp in a target folder (with the message that names the grasps there when none
// matches).
#pragma once

#include <string>
#include <vector>

#include "drivers/sim/planar.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

// The grasp angle of the objects' default target images (the scenarios' grasp angle).
inline constexpr double kTargetGraspAngle = -1.5707963267948966;  // rad

// A grasp configuration in the object frame (RobotSpec::graspPoint, graspAngle).
struct TargetGrasp {
  drivers::sim::Vector2 point{0.0, 0.0};  // m
  double angle = kTargetGraspAngle;       // rad
};

// Same grasp within the tolerance a target image is used with (1 mm, 1 mrad).
bool sameGrasp(const TargetGrasp& a, const TargetGrasp& b);

// "object_<id>.hvt": the view from the object's default grasp (−grasp_to_cog, kTargetGraspAngle).
std::string objectTargetFileName(const std::string& id);
// "object_<id>_grasp_x<x>_y<y>_a<angle>.hvt": the view from another grasp, x and y in mm with one
// decimal, the angle in degrees with two (e.g. object_C_grasp_x-45.0_y0.0_a-90.00.hvt).
std::string objectTargetFileName(const std::string& id, const TargetGrasp& grasp);

// The grasps whose target images the build renders for `object` (default grasp −grasp_to_cog
// first): its default grasp, and robots[0]'s grasp of every scenario in `scenarios` of that
// object whose robots[0] servos through the eye-in-hand camera (H2R, H2R+R2H, R2R receiver).
std::vector<TargetGrasp> renderedTargetGrasps(
    const drivers::sim::Vector2& defaultGraspPoint, const std::string& object,
    const std::vector<drivers::sim::ScenarioSpec>& scenarios);

// The robot that servos through the eye-in-hand camera in a task: robots[0] in H2R (and H2R+R2H)
// and as the R2R receiver; none (false) in R2H, where the robot starts holding.
bool taskServosThroughCamera(drivers::sim::TaskKind task);

// The target image file of `scenario`'s robots[0] grasp in `directory`: the default one when the
// grasp is the object's default grasp, otherwise the grasp's own file when it is there. Throws
// std::invalid_argument naming the scenario, the grasp, the folder and the grasps whose target
// images are there (what is allowed).
std::string targetImagePathFor(const drivers::sim::ScenarioSpec& scenario,
                               const std::string& directory);

}  // namespace handover::app
