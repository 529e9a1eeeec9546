// Grip-force control laws: Eq. 12 (SA), Eq. 13 (pivoting), release ramp and controlled sliding.
#include "core/control/grip_controller.hpp"

#include <algorithm>
#include <cmath>

namespace handover::core {

const char* gripModeName(GripMode mode) {
  switch (mode) {
    case GripMode::Hold:
      return "hold";
    case GripMode::SlippingAvoidanceStatic:
      return "sa_static";
    case GripMode::SlippingAvoidanceDynamic:
      return "sa_dynamic";
    case GripMode::Pivoting:
      return "pivoting";
    case GripMode::ReleaseRamp:
      return "release_ramp";
    case GripMode::ControlledSliding:
      return "controlled_sliding";
    case GripMode::FixedForce:
      return "fixed_force";
    case GripMode::Open:
      return "open";
  }
  return "unknown";
}

bool gripModeReleases(GripMode mode) {
  return mode == GripMode::Open || mode == GripMode::ReleaseRamp;
}

bool gripModeSlipsOnPurpose(GripMode mode) {
  return mode == GripMode::Pivoting || mode == GripMode::ControlledSliding;
}

double pivotFilterCoefficient(double alphaAt500Hz, double period) {
  constexpr double kReferencePeriod = 1.0 / 500.0;
  return 1.0 - std::pow(1.0 - alphaAt500Hz, period / kReferencePeriod);
}

void GripController::reset(double initialForce) {
  reference_ = std::isfinite(initialForce) ? std::max(initialForce, 0.0) : 0.0;
  integrator_ = 0.0;
  previousMode_ = GripMode::Hold;
  holding_ = false;
  heldReference_ = reference_;
}

double GripController::clampActive(double force, bool& saturated) const {
  saturated = force > parameters_.maxForce;
  return std::clamp(force, parameters_.minForce, parameters_.maxForce);
}

double GripController::slipAvoidanceTarget(const GripControlInput& input, double period,
                                           GripCommand& command) {
  // I(s) = K_i/(s + K_i/K_dc) on ω, discretised exactly for a held input (zero-order hold).
  const double leak = parameters_.integralGain / parameters_.integratorDcGain;
  const double decay = std::exp(-leak * period);
  const double candidate =
      decay * integrator_ + (1.0 - decay) * parameters_.integratorDcGain * input.slipVelocity;
  const double unsaturated =
      input.minGripForce + std::abs(parameters_.proportionalGain * input.slipVelocity + candidate);
  // Anti-windup: at the upper bound the integrator may only unwind, and never past f_max.
  if (unsaturated <= parameters_.maxForce || std::abs(candidate) < std::abs(integrator_)) {
    integrator_ = std::clamp(candidate, -parameters_.maxForce, parameters_.maxForce);
  }
  command.dynamicForce =
      std::abs(parameters_.proportionalGain * input.slipVelocity + integrator_);  // f_nd
  return input.minGripForce + command.dynamicForce;
}

GripCommand GripController::step(const GripDirective& directive, const GripControlInput& input,
                                 double period) {
  GripCommand command;
  command.mode = directive.mode;
  const bool inputFinite = std::isfinite(input.minGripForce) && std::isfinite(input.slipVelocity) &&
                           std::isfinite(input.freePivotForce);
  const bool needsEstimates = directive.mode == GripMode::SlippingAvoidanceStatic ||
                              directive.mode == GripMode::SlippingAvoidanceDynamic ||
                              directive.mode == GripMode::Pivoting;
  const bool periodUsable = std::isfinite(period) && period > 0.0;
  if (!periodUsable || (needsEstimates && !(input.valid && inputFinite))) {
    command.mode = GripMode::Hold;  // a stale or non-finite estimate never lowers the grip
  }
  // The load floors the grip while a trusted estimate sees a grasp (docs/safety.md).
  const bool loadKnown = periodUsable && input.valid && inputFinite && input.grasping;

  switch (command.mode) {
    case GripMode::Hold:
      if (!holding_) heldReference_ = reference_;
      // Slip avoidance stays on: never below the held reference, up with what Eq. 12 asks. A
      // hold of no grip (the gripper open, or stopped before it touched) keeps it so.
      if (loadKnown && heldReference_ > 0.0 && !gripModeReleases(previousMode_)) {
        bool saturated = false;
        const double demand = clampActive(slipAvoidanceTarget(input, period, command), saturated);
        reference_ = std::max(heldReference_, demand);
        command.saturated = saturated && demand >= heldReference_;
      }
      break;
    case GripMode::SlippingAvoidanceStatic:
      reference_ = clampActive(input.minGripForce, command.saturated);
      break;
    case GripMode::SlippingAvoidanceDynamic: {
      double target = std::max(slipAvoidanceTarget(input, period, command),
                               std::isfinite(directive.floor) ? directive.floor : 0.0);
      // τ_relax (ours, 0 = the paper's Eq. 12): the reference follows a rise at once and a fall
      // with this time constant, so a load that swings faster than the gripper follows is held
      // at its peaks.
      if (parameters_.relaxTime > 0.0 && previousMode_ == GripMode::SlippingAvoidanceDynamic &&
          target < reference_) {
        target += (reference_ - target) * std::exp(-period / parameters_.relaxTime);
      }
      reference_ = clampActive(target, command.saturated);
      break;
    }
    case GripMode::Pivoting: {
      const double alpha = pivotFilterCoefficient(parameters_.pivotFilterAt500Hz, period);
      reference_ = (1.0 - alpha) * reference_ + alpha * input.freePivotForce;  // Eq. 13
      reference_ = clampActive(reference_, command.saturated);
      break;
    }
    case GripMode::ReleaseRamp:
      if (std::isfinite(directive.fixedForce) && directive.fixedForce > 0.0) {
        reference_ = std::min(reference_, directive.fixedForce);
      }
      reference_ = std::max(0.0, reference_ - parameters_.releaseRate * period);
      break;
    case GripMode::ControlledSliding:
      reference_ = std::min(parameters_.slidingForce, parameters_.maxForce);
      break;
    case GripMode::FixedForce:
      if (std::isfinite(directive.fixedForce)) {
        reference_ = std::clamp(directive.fixedForce, 0.0, parameters_.maxForce);
      }
      // A closing or a return to f_n,i never lags the load (f_nLS, Eq. 12); a FixedForce of 0
      // (stop where it is) grips nothing.
      if (loadKnown && reference_ > 0.0) {
        bool saturated = false;
        reference_ = std::max(reference_, clampActive(input.minGripForce, saturated));
        command.saturated = saturated;
      }
      break;
    case GripMode::Open:
      reference_ = 0.0;
      command.open = true;
      break;
  }
  // The dynamic action restarts from zero after any other mode; a Hold keeps it.
  if (command.mode != GripMode::SlippingAvoidanceDynamic && command.mode != GripMode::Hold) {
    integrator_ = 0.0;
  }
  if (command.mode != GripMode::Hold) previousMode_ = command.mode;  // a Hold keeps it too
  holding_ = command.mode == GripMode::Hold;
  command.forceReference = reference_;
  return command;
}

}  // namespace handover::core
