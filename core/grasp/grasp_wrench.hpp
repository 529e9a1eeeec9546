// From the two fingertip 6-D wrenches to the object load in the grasp frame and to the world-frame
// signals of the state machines (docs/method.md §1 "Two fingers", §5: f_z^w and f_pull).
//
// Conventions (the drivers follow them):
// - Each fingertip measures the wrench that the object applies to it, in its own frame, whose
//   origin is the contact centre and whose z axis points from the object into the fingertip; so
//   the normal force f_n = f_z ≥ 0 in contact, (f_x, f_y) is the tangential load, τ_z the torsion.
// - Finger 0's frame is the grasp frame moved by +offset/2 along z; finger 1's frame is rotated by
//   diag(−1, 1, −1) and moved by −offset/2 along z (offset = distance between the contact centres).
// - The object load is the sum of the finger wrenches in the grasp frame: the load the object
//   applies to the gripper. Holding the weight, its world z component is negative.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/contact/limit_surface.hpp"

namespace handover::core {

struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N·m
};

// The contact-plane reduction of one fingertip wrench.
ContactLoad contactLoadFromWrench(const Wrench& fingertip);

// Finger wrench i ∈ {0, 1} expressed in the grasp frame, moments about the grasp origin.
Wrench fingerWrenchInGraspFrame(const Wrench& fingertip, int finger, double fingerOffset);

// Sum of both finger wrenches in the grasp frame (the object load on the gripper).
Wrench objectLoadInGraspFrame(const Wrench& finger0, const Wrench& finger1, double fingerOffset);

// World-frame signals of the state machines, from the grasp-frame load and the grasp frame's
// orientation in the world (z up).
struct WorldLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // object load in the world frame
  double verticalForce = 0.0;  // f_z^w: negative while the gripper holds the weight
  double pullForce = 0.0;      // f_pull: along y_pull, positive when the object is pulled out
  bool pullDefined = false;    // false when the grasp y axis is (nearly) vertical
};
WorldLoad worldLoad(const Wrench& graspLoad, const Eigen::Matrix3d& worldFromGrasp);

}  // namespace handover::core
