// The eye-in-hand camera's mount and the geometry the servo needs of it, on a rig as in the
// simulated world: the fixed camera-in-gripper pose (extrinsic gMc), and the camera twist of
// Eq. 4 turned into the gripper's planar twist and back (no rendering: app/vision/eye_in_hand).
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

#include <array>

#include "core/geometry/planar.hpp"

namespace handover::app {

// gMc: the camera sits `back` behind the grasp origin (along −y_g, the side the gripper comes
// from) and `up` along −x_g, looking at the grasp origin, image x along z_g (the grasp axis).
// At the grasp pose it sees the object's face toward the robot, as the paper's wrist camera does.
struct EyeInHandMount {
  double back = 0.20;  // m
  double up = 0.05;    // m
};
Eigen::Isometry3d gripperFromCamera(const EyeInHandMount& mount = {});

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& pose);

// The gripper twist that moves the camera with v_c (Eq. 4, camera frame: vx vy vz ωx ωy ωz):
// ω is the same rigid-body rotation; the gripper origin's velocity adds the lever arm,
// v_g = v_c + ω × (p_g − p_c). Projected on the plane of the planar world: the out-of-plane
// components (v along the plane normal, ω about the in-plane axes) are dropped — the arm cannot
// follow them; with camera and object in the plane they are only noise. Allocation-free.
core::PlanarTwist gripperTwistFromCamera(const std::array<double, 6>& cameraTwist,
                                         double gripperAngle,
                                         const Eigen::Isometry3d& gripperFromCamera);

// The camera twists the planar arm can produce, per unit of each of its motions in the gripper
// frame (v_x, v_y in the plane, ω about the plane normal z_g): B (6×3) for
// VisionPipelineConfig::twistBasis, so that Eq. 4 solves for these three motions only
// (v_c = R_cg·(v_g + ω_g × t_gc), ω_c = R_cg·ω_g).
Eigen::Matrix<double, 6, 3> planarCameraTwistBasis(const Eigen::Isometry3d& gripperFromCamera);

}  // namespace handover::app
