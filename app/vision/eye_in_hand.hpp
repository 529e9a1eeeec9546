// The simulated eye-in-hand camera: the planar world's poses mapped into the 3-D camera view
// (cMo), the grasp view of each object (cMo*, the target image), the camera and the objects it
// renders. Its mount and the servo's twist geometry: app/vision/camera_mount.hpp.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>

#include "app/vision/camera_mount.hpp"
#include "drivers/sim/planar.hpp"
#include "drivers/sim_camera/sim_rgbd_camera.hpp"
#include "drivers/sim_camera/textured_object.hpp"

namespace handover::app {

// The camera of the target images and of the task (same size and intrinsics): 640 × 480. At
// 320 × 240 the initial Eq. 6 fit (from 15–30 cm away) is a few degrees off about the optical
// axis, an out-of-plane error the planar arm cannot servo away (‖e‖ stalls above ε_v).
drivers::SimCameraConfig eyeInHandCameraConfig();

// cMo for the gripper and the object at their planar poses (plane embedded by worldPose()).
vpHomogeneousMatrix cameraFromObject(const drivers::sim::PlanarPose& gripper,
                                     const drivers::sim::PlanarPose& object,
                                     const Eigen::Isometry3d& gripperFromCamera);

// cMo* at the grasp configuration: the gripper at `graspPoint` with `graspAngle` in the object
// frame (the scenario's grasp, RobotSpec), whatever the object's pose.
vpHomogeneousMatrix graspCameraFromObject(const drivers::sim::Vector2& graspPoint,
                                          double graspAngle,
                                          const Eigen::Isometry3d& gripperFromCamera);

// The textured box the camera renders for an object of resources/objects.json: its size
// (x, y in the plane; z along the grasp axis), textures seeded by its id (same in the target
// generator and at run time). The bottles (cylinders) are approximated by their bounding box.
drivers::TexturedObject simulatedObject(const std::string& id, const Eigen::Vector3d& size);

// The grasps the target images are rendered at and their files: vision/object_targets.hpp.

}  // namespace handover::app
