// The simulated eye-in-hand camera's geometry: the fixed camera-in-gripper pose (extrinsic gMc),
// the planar world's poses mapped into the 3-D camera view (cMo), the grasp view of each object
// (cMo*, the target image), and the camera twist of Eq. 4 turned into the gripper's planar twist.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>

#include "drivers/sim/planar.hpp"
#include "drivers/sim_camera/sim_rgbd_camera.hpp"
#include "drivers/sim_camera/textured_object.hpp"

namespace handover::app {

// gMc: the camera sits `back` behind the grasp origin (along −y_g, the side the gripper comes
// from) and `up` along −x_g, looking at the grasp origin, image x along z_g (the grasp axis).
// At the grasp pose it sees the object's face toward the robot, as the paper's wrist camera does.
struct EyeInHandMount {
  double back = 0.20;  // m
  double up = 0.05;    // m
};
Eigen::Isometry3d gripperFromCamera(const EyeInHandMount& mount = {});

// The camera of the target images and of the task (same size and intrinsics): 640 × 480. At
// 320 × 240 the initial Eq. 6 fit (from 15–30 cm away) is a few degrees off about the optical
// axis, an out-of-plane error the planar arm cannot servo away (‖e‖ stalls above ε_v).
drivers::SimCameraConfig eyeInHandCameraConfig();

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& pose);

// cMo for the gripper and the object at their planar poses (plane embedded by worldPose()).
vpHomogeneousMatrix cameraFromObject(const drivers::sim::PlanarPose& gripper,
                                     const drivers::sim::PlanarPose& object,
                                     const Eigen::Isometry3d& gripperFromCamera);

// cMo* at the grasp configuration: the gripper at `graspPoint` with `graspAngle` in the object
// frame (the scenario's grasp, RobotSpec), whatever the object's pose.
vpHomogeneousMatrix graspCameraFromObject(const drivers::sim::Vector2& graspPoint,
                                          double graspAngle,
                                          const Eigen::Isometry3d& gripperFromCamera);

// The gripper twist that moves the camera with v_c (Eq. 4, camera frame: vx vy vz ωx ωy ωz):
// ω is the same rigid-body rotation; the gripper origin's velocity adds the lever arm,
// v_g = v_c + ω × (p_g − p_c). Projected on the plane of the planar world: the out-of-plane
// components (v along the plane normal, ω about the in-plane axes) are dropped — the arm cannot
// follow them; with camera and object in the plane they are only noise. Allocation-free.
drivers::sim::PlanarTwist gripperTwistFromCamera(const std::array<double, 6>& cameraTwist,
                                                 double gripperAngle,
                                                 const Eigen::Isometry3d& gripperFromCamera);

// The camera twists the planar arm can produce, per unit of each of its motions in the gripper
// frame (v_x, v_y in the plane, ω about the plane normal z_g): B (6×3) for
// VisionPipelineConfig::twistBasis, so that Eq. 4 solves for these three motions only
// (v_c = R_cg·(v_g + ω_g × t_gc), ω_c = R_cg·ω_g).
Eigen::Matrix<double, 6, 3> planarCameraTwistBasis(const Eigen::Isometry3d& gripperFromCamera);

// The textured box the camera renders for an object of resources/objects.json: its size
// (x, y in the plane; z along the grasp axis), textures seeded by its id (same in the target
// generator and at run time). The bottles (cylinders) are approximated by their bounding box.
drivers::TexturedObject simulatedObject(const std::string& id, const Eigen::Vector3d& size);

// The grasps the target images are rendered at and their files: vision/object_targets.hpp.

}  // namespace handover::app
