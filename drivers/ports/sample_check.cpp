// The plausibility checks of device samples and their one-line descriptions.
#include "drivers/ports/sample_check.hpp"

#include <cmath>
#include <cstdio>

namespace handover::drivers {
namespace {

constexpr const char* kForceAxes[3] = {"f_x", "f_y", "f_z"};
constexpr const char* kTorqueAxes[3] = {"tau_x", "tau_y", "tau_z"};
constexpr const char* kPositionAxes[3] = {"x", "y", "z"};

SampleFault fault(SampleFaultKind kind, int device, const char* quantity, const char* unit,
                  double value, double low, double high) {
  SampleFault f;
  f.kind = kind;
  f.device = device;
  f.quantity = quantity;
  f.unit = unit;
  f.value = value;
  f.low = low;
  f.high = high;
  return f;
}

// A finite value outside [low, high]; a non-finite one is left to the non-finite check.
bool outside(double value, double low, double high) {
  return std::isfinite(value) && (value < low || value > high);
}

// A stamp that went back beyond the slack (the first sample has none to compare with).
bool wentBack(double stamp, double lastStamp, double slack) {
  return std::isfinite(stamp) && std::isfinite(lastStamp) && stamp < lastStamp - slack;
}

}  // namespace

SampleLimits sampleLimitsForGripper(double gripperMaxForce) {
  SampleLimits limits;
  if (std::isfinite(gripperMaxForce) && gripperMaxForce > 0.0) {
    limits.fingertipForce = 2.5 * gripperMaxForce;
    limits.fingertipTorque = 0.02 * limits.fingertipForce;
  }
  return limits;
}

const char* sampleFaultKindName(SampleFaultKind kind) {
  switch (kind) {
    case SampleFaultKind::None:
      return "none";
    case SampleFaultKind::FingertipForce:
      return "fingertip force";
    case SampleFaultKind::FingertipTorque:
      return "fingertip torque";
    case SampleFaultKind::FingertipClock:
      return "fingertip clock";
    case SampleFaultKind::GripperWidth:
      return "gripper width";
    case SampleFaultKind::GripperForce:
      return "gripper force";
    case SampleFaultKind::GripperClock:
      return "gripper clock";
    case SampleFaultKind::ArmPosition:
      return "arm position";
    case SampleFaultKind::ArmRotation:
      return "arm rotation";
    case SampleFaultKind::ArmClock:
      return "arm clock";
  }
  return "unknown";
}

SampleFault checkFingertipSample(const FingertipSample& sample, const SampleLimits& limits,
                                 double lastStamp) noexcept {
  for (int finger = 0; finger < 2; ++finger) {
    const core::Wrench& w = sample.fingers[static_cast<std::size_t>(finger)];
    for (int axis = 0; axis < 3; ++axis) {
      if (outside(w.force[axis], -limits.fingertipForce, limits.fingertipForce)) {
        return fault(SampleFaultKind::FingertipForce, finger, kForceAxes[axis], "N", w.force[axis],
                     -limits.fingertipForce, limits.fingertipForce);
      }
      if (outside(w.torque[axis], -limits.fingertipTorque, limits.fingertipTorque)) {
        return fault(SampleFaultKind::FingertipTorque, finger, kTorqueAxes[axis], "N*m",
                     w.torque[axis], -limits.fingertipTorque, limits.fingertipTorque);
      }
    }
  }
  if (wentBack(sample.stamp, lastStamp, limits.clockSlack)) {
    return fault(SampleFaultKind::FingertipClock, -1, "stamp", "s", sample.stamp, lastStamp,
                 lastStamp);
  }
  return {};
}

SampleFault checkGripperState(const GripperState& state, const SampleLimits& limits,
                              double lastStamp) noexcept {
  const double widthLow = -limits.gripperWidthSlack;
  const double widthHigh = state.maxWidth + limits.gripperWidthSlack;
  if (!std::isfinite(state.width) || outside(state.width, widthLow, widthHigh)) {
    return fault(SampleFaultKind::GripperWidth, -1, "width", "m", state.width, widthLow, widthHigh);
  }
  const double forceLimit = limits.gripperForceFactor * state.maxForce;
  if (!std::isfinite(state.measuredForce) ||
      outside(state.measuredForce, -forceLimit, forceLimit)) {
    return fault(SampleFaultKind::GripperForce, -1, "force", "N", state.measuredForce, -forceLimit,
                 forceLimit);
  }
  if (wentBack(state.stamp, lastStamp, limits.clockSlack)) {
    return fault(SampleFaultKind::GripperClock, -1, "stamp", "s", state.stamp, lastStamp,
                 lastStamp);
  }
  return {};
}

SampleFault checkArmState(const ArmState& state, const SampleLimits& limits,
                          double lastStamp) noexcept {
  const Eigen::Vector3d p = state.pose.translation();
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(p[axis]) ||
        outside(p[axis], limits.workspaceMin[axis], limits.workspaceMax[axis])) {
      return fault(SampleFaultKind::ArmPosition, -1, kPositionAxes[axis], "m", p[axis],
                   limits.workspaceMin[axis], limits.workspaceMax[axis]);
    }
  }
  // A rotation: finite, orthonormal and right-handed (within the rounding of a transmitted
  // quaternion or matrix).
  const Eigen::Matrix3d r = state.pose.linear();
  const double orthogonality =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double determinant = r.determinant();
  if (!r.allFinite() || !(orthogonality < 1e-3) || !(determinant > 0.0)) {
    return fault(SampleFaultKind::ArmRotation, -1, "|R^T R - I|", "1",
                 r.allFinite() ? orthogonality : r.sum(), 0.0, 1e-3);
  }
  if (wentBack(state.stamp, lastStamp, limits.clockSlack)) {
    return fault(SampleFaultKind::ArmClock, -1, "stamp", "s", state.stamp, lastStamp, lastStamp);
  }
  return {};
}

void formatSampleFault(const SampleFault& f, char* text, std::size_t size) noexcept {
  if (size == 0) return;
  const char* device = "";
  char named[32];
  switch (f.kind) {
    case SampleFaultKind::FingertipForce:
    case SampleFaultKind::FingertipTorque:
      std::snprintf(named, sizeof named, "fingertip %d", f.device);
      device = named;
      break;
    case SampleFaultKind::FingertipClock:
      device = "fingertips";
      break;
    case SampleFaultKind::GripperWidth:
    case SampleFaultKind::GripperForce:
    case SampleFaultKind::GripperClock:
      device = "gripper";
      break;
    case SampleFaultKind::ArmPosition:
    case SampleFaultKind::ArmRotation:
    case SampleFaultKind::ArmClock:
      device = "arm";
      break;
    case SampleFaultKind::None:
      std::snprintf(text, size, "no fault");
      return;
  }
  const bool clock = f.kind == SampleFaultKind::FingertipClock ||
                     f.kind == SampleFaultKind::GripperClock || f.kind == SampleFaultKind::ArmClock;
  if (clock) {
    std::snprintf(text, size, "%s: stamp %.6g s went back from %.6g s", device, f.value, f.low);
  } else if (f.low == -f.high) {
    std::snprintf(text, size, "%s: %s %.4g %s outside ±%.4g %s", device, f.quantity, f.value,
                  f.unit, f.high, f.unit);
  } else {
    std::snprintf(text, size, "%s: %s %.4g %s outside [%.4g, %.4g] %s", device, f.quantity, f.value,
                  f.unit, f.low, f.high, f.unit);
  }
}

}  // namespace handover::drivers
