// What a device can physically report, and the check of every sample against it before the
// controller sees it: fingertip forces and torques within their sensor's range, a gripper's width
// and force within its model's, an arm pose that is finite, a rotation and inside the workspace,
// time stamps that never go back. A sample outside is a fault of that device (a value, never an
// exception): the controller rejects it before any filter or statistic, and holds (docs/safety.md).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "drivers/ports/arm_port.hpp"
#include "drivers/ports/fingertip_sensor_port.hpp"
#include "drivers/ports/gripper_port.hpp"

namespace handover::drivers {

// The ranges of one robot's devices.
struct SampleLimits {
  double fingertipForce = 200.0;     // N, |f_x|, |f_y|, |f_z| of one fingertip
  double fingertipTorque = 4.0;      // N·m, |τ_x|, |τ_y|, |τ_z|
  double gripperWidthSlack = 0.005;  // m beyond [0, the gripper's maxWidth]
  double gripperForceFactor = 2.5;   // |measured force| ≤ this × the gripper's maxForce
  Eigen::Vector3d workspaceMin{-3.0, -3.0, -3.0};  // m, world frame
  Eigen::Vector3d workspaceMax{3.0, 3.0, 3.0};
  double clockSlack = 1e-6;  // s a stamp may go back (rounding) before it counts
};

// The fingertip force limit for a gripper of `gripperMaxForce`: a few times what the gripper can
// squeeze (every force a fingertip sees comes through a grasp, an impact or a hand), and the
// torque that force makes at a 2 cm lever.
SampleLimits sampleLimitsForGripper(double gripperMaxForce);

// Which check failed, for the log and the recording (values recorded: new ones at the end).
enum class SampleFaultKind : std::uint8_t {
  None,
  FingertipForce,   // a fingertip force component out of range
  FingertipTorque,  // a fingertip torque component out of range
  FingertipClock,   // the fingertip stamp went back
  GripperWidth,
  GripperForce,
  GripperClock,
  ArmPosition,  // not finite, or outside the workspace
  ArmRotation,  // not finite or not a rotation
  ArmClock,
};
const char* sampleFaultKindName(SampleFaultKind kind);  // "fingertip force" …

// One failed check: what, where and by how much (string literals; no allocation).
struct SampleFault {
  SampleFaultKind kind = SampleFaultKind::None;
  int device = -1;            // the finger (0, 1) for fingertips, else −1
  const char* quantity = "";  // "f_z", "tau_x", "stamp", "width", "x" …
  const char* unit = "";      // "N", "N*m", "s", "m"
  double value = 0.0;         // what came
  double low = 0.0;           // the allowed range (for a clock: low = the last stamp)
  double high = 0.0;
  bool ok() const { return kind == SampleFaultKind::None; }
};

// The checks (finite values only: a NaN or ±∞ is a non-finite input, handled by its own hold).
// `lastStamp`: the stamp of the last sample accepted (−∞ for none).
SampleFault checkFingertipSample(const FingertipSample& sample, const SampleLimits& limits,
                                 double lastStamp) noexcept;
SampleFault checkGripperState(const GripperState& state, const SampleLimits& limits,
                              double lastStamp) noexcept;
SampleFault checkArmState(const ArmState& state, const SampleLimits& limits,
                          double lastStamp) noexcept;

// "fingertip 0: f_z 1e+300 N outside ±200 N" (writes at most `size` bytes, always terminated).
void formatSampleFault(const SampleFault& fault, char* text, std::size_t size) noexcept;

}  // namespace handover::drivers
