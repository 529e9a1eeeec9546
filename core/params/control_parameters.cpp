// Key bindings and component views of ControlParameters.
#include "core/params/control_parameters.hpp"

#include <array>
#include <cmath>

namespace handover::core {
namespace {

constexpr std::array kBindings{
    ParameterBinding{"contact.pressure_exponent", &ControlParameters::pressureExponent},
    ParameterBinding{"contact.radius_exponent", &ControlParameters::radiusExponent},
    ParameterBinding{"contact.static_margin", &ControlParameters::staticMargin},
    ParameterBinding{"contact.threshold", &ControlParameters::contactThreshold},
    ParameterBinding{"observer.gain", &ControlParameters::observerGain},
    ParameterBinding{"observer.bristle_stiffness", &ControlParameters::bristleStiffness},
    ParameterBinding{"observer.virtual_friction_scale", &ControlParameters::virtualFrictionScale},
    ParameterBinding{"grip.proportional_gain", &ControlParameters::proportionalGain},
    ParameterBinding{"grip.integral_gain", &ControlParameters::integralGain},
    ParameterBinding{"grip.integrator_dc_gain", &ControlParameters::integratorDcGain},
    ParameterBinding{"grip.min_force", &ControlParameters::closingGripForce},
    ParameterBinding{"grip.max_force", &ControlParameters::maxGripForce},
    ParameterBinding{"grip.pivot_filter", &ControlParameters::pivotFilter},
    ParameterBinding{"grip.release_rate", &ControlParameters::releaseRate},
    ParameterBinding{"grip.sliding_force", &ControlParameters::slidingForce},
    ParameterBinding{"grip.cue_load_factor", &ControlParameters::cueLoadFactor},
    ParameterBinding{"grip.cue_hand_off_load", &ControlParameters::cueHandOffLoad},
    ParameterBinding{"grip.cue_hold_time", &ControlParameters::cueHoldTime},
    ParameterBinding{"grip.cue_wait_time", &ControlParameters::cueWaitTime},
    ParameterBinding{"grip.relax_time", &ControlParameters::gripRelaxTime},
    ParameterBinding{"loop.rate", &ControlParameters::loopRate},
    ParameterBinding{"servo.gain", &ControlParameters::servoGain},
    ParameterBinding{"servo.tolerance", &ControlParameters::servoTolerance},
    ParameterBinding{"servo.trajectory_time", &ControlParameters::servoTrajectoryTime},
    ParameterBinding{"fsm.share_ratio", &ControlParameters::shareRatio},
    ParameterBinding{"fsm.withdraw_ratio", &ControlParameters::withdrawRatio},
    ParameterBinding{"fsm.lift_threshold", &ControlParameters::liftThreshold},
    ParameterBinding{"fsm.pull_threshold", &ControlParameters::pullThreshold},
    ParameterBinding{"fsm.virtual_angle_threshold", &ControlParameters::virtualAngleThreshold},
    ParameterBinding{"fsm.slip_velocity_threshold", &ControlParameters::slipVelocityThreshold},
    ParameterBinding{"fsm.regrasp_distance", &ControlParameters::regraspDistance},
    ParameterBinding{"fsm.cue_baseline_time", &ControlParameters::cueBaselineTime},
    ParameterBinding{"fsm.giver_load_abort_time", &ControlParameters::giverLoadAbortTime},
    ParameterBinding{"motion.cue_distance", &ControlParameters::cueDistance},
    ParameterBinding{"motion.cue_duration", &ControlParameters::cueDuration},
    ParameterBinding{"motion.move_back_distance", &ControlParameters::moveBackDistance},
    ParameterBinding{"motion.move_back_duration", &ControlParameters::moveBackDuration},
    ParameterBinding{"motion.regrasp_duration", &ControlParameters::regraspDuration},
    ParameterBinding{"motion.present_duration", &ControlParameters::presentDuration},
    ParameterBinding{"motion.settle_time", &ControlParameters::settleTime},
    ParameterBinding{"motion.share_time", &ControlParameters::shareTime},
    ParameterBinding{"motion.unload_gain", &ControlParameters::unloadGain},
    ParameterBinding{"motion.unload_time", &ControlParameters::unloadTime},
    ParameterBinding{"motion.contact_confirm_time", &ControlParameters::contactConfirmTime},
    ParameterBinding{"motion.contact_force_ratio", &ControlParameters::contactForceRatio},
    ParameterBinding{"fsm.state_overdue_time", &ControlParameters::stateOverdueTime},
    ParameterBinding{"motion.pivot_min_duration", &ControlParameters::pivotMinDuration},
    ParameterBinding{"fsm.release_arm_time", &ControlParameters::releaseArmTime},
    ParameterBinding{"fsm.release_cue_time", &ControlParameters::releaseCueTime},
    ParameterBinding{"fsm.release_onset_time", &ControlParameters::releaseOnsetTime},
    ParameterBinding{"sensor.force_noise", &ControlParameters::forceNoise},
    ParameterBinding{"sensor.guard_filter_time", &ControlParameters::guardFilterTime},
    ParameterBinding{"sensor.noise_window", &ControlParameters::noiseWindow},
    ParameterBinding{"sensor.noise_margin", &ControlParameters::noiseMargin},
};

}  // namespace

std::span<const ParameterBinding> parameterBindings() {
  return kBindings;
}

const ParameterBinding* findParameterBinding(std::string_view key) {
  for (const ParameterBinding& binding : kBindings) {
    if (binding.key == key) return &binding;
  }
  return nullptr;
}

GripControllerParameters gripControllerParameters(const ControlParameters& p) {
  GripControllerParameters g;
  g.proportionalGain = p.proportionalGain;
  g.integralGain = p.integralGain;
  g.integratorDcGain = p.integratorDcGain;
  g.minForce = p.closingGripForce;
  g.maxForce = p.maxGripForce;
  g.pivotFilterAt500Hz = p.pivotFilter;
  g.releaseRate = p.releaseRate;
  g.relaxTime = p.gripRelaxTime;
  g.slidingForce = p.slidingForce;
  return g;
}

SlipObserverParameters slipObserverParameters(const ControlParameters& p) {
  return {p.observerGain, p.bristleStiffness};
}

GraspEstimatorParameters graspEstimatorParameters(const ControlParameters& p, double mu,
                                                  double delta, double viscousPerArea,
                                                  double sigma1, double fingerOffset) {
  GraspEstimatorParameters e;
  e.friction.mu = mu;
  e.friction.delta = delta;
  e.friction.gamma = p.radiusExponent;
  e.friction.viscousPerArea = viscousPerArea;
  e.friction.viscousCoefficient = sigma1;
  e.friction.contactThreshold = p.contactThreshold;
  e.staticMargin = p.staticMargin;
  e.virtualFrictionScale = p.virtualFrictionScale;
  e.fingerOffset = fingerOffset;
  e.guardFilterTime = p.guardFilterTime;
  e.observer = slipObserverParameters(p);
  return e;
}

double sharingHysteresis(const ControlParameters& p, double objectWeight) {
  return (p.withdrawRatio - p.shareRatio) * std::abs(objectWeight);
}

}  // namespace handover::core
