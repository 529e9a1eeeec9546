// H2R: Init → Grasp ("grasp reached") → MoveBack ("contact at min grip force") → Holding
// ("move back done, load stable"); k_cue's floor (ours) from the cue through the hand-off.
#include "core/fsm/h2r_fsm.hpp"

#include <algorithm>
#include <cmath>

#include "core/fsm/guards.hpp"

namespace handover::core::fsm {

const char* stateName(H2rState state) {
  switch (state) {
    case H2rState::Init:
      return "Init";
    case H2rState::Grasp:
      return "Grasp";
    case H2rState::MoveBack:
      return "MoveBack";
    case H2rState::Holding:
      return "Holding";
  }
  return "unknown";
}

void CueGripFloor::start(double floor, double carriedLoad) {
  clear();
  if (floor > 0.0 && std::isfinite(floor) && std::isfinite(carriedLoad)) {
    floor_ = floor;
    baseLoad_ = carriedLoad;
  }
}

double CueGripFloor::update(double carriedLoad, bool moving, double period,
                            const ControlParameters& p) {
  if (floor_ <= 0.0) return 0.0;
  sinceCue_ += period;
  if (moving) {
    if (std::isfinite(carriedLoad)) baseLoad_ = std::max(baseLoad_, carriedLoad);
  } else if (handOffFelt_) {
    sinceHandOff_ += period;
  } else {
    const bool risen = std::isfinite(carriedLoad) && carriedLoad - baseLoad_ > p.cueHandOffLoad;
    handOffFelt_ = rise_.update(risen, period, p.contactConfirmTime);
  }
  if ((handOffFelt_ && sinceHandOff_ >= p.cueHoldTime - 1e-9) ||
      sinceCue_ >= p.cueWaitTime - 1e-9) {
    floor_ = 0.0;
  }
  return floor_;
}

H2rFsm::H2rFsm(const ControlParameters& parameters) : parameters_(parameters) {}

void H2rFsm::reset() noexcept {
  state_ = H2rState::Init;
  moveBack_.clear();
  settle_.reset();
  contact_.reset();
  cueFloor_.clear();
}

void H2rFsm::enter(H2rState next, const FsmInputs& in, FsmOutput& out, const char* guard,
                   std::initializer_list<GuardValue> values) {
  out.transition = detail::makeEvent(in.time, kMachineName, stateName(state_), stateName(next),
                                     static_cast<std::uint8_t>(state_),
                                     static_cast<std::uint8_t>(next), guard, values);
  state_ = next;
  moveBack_.clear();
  settle_.reset();
  contact_.reset();
  // k_cue (ours): the shared load's minimum extrapolated to the whole weight, held while the
  // giver lets go (into Holding; CueGripFloor says how long).
  if (next == H2rState::MoveBack) {
    cueFloor_.start(parameters_.cueLoadFactor * in.minGripForce, -in.verticalForce);
  }
}

FsmOutput H2rFsm::step(const FsmInputs& in) noexcept {
  if (!detail::tactileUsable(in)) {
    moveBack_.interrupt();
    return detail::faultHoldOutput();
  }
  const bool servoing = state_ == H2rState::Init || state_ == H2rState::Grasp;
  if (servoing && !detail::visionUsable(in)) {
    // Object lost: stop the arm and do not close. In Grasp the reference is frozen at the force
    // already measured (at most the closing force), so a force-controlled gripper stops closing.
    FsmOutput out = detail::faultHoldOutput();
    if (state_ == H2rState::Grasp) {
      out.grip = detail::gripMode(GripMode::FixedForce,
                                  std::clamp(in.gripForce, 0.0, parameters_.closingGripForce));
    }
    return out;
  }
  FsmOutput out;
  moveBack_.observe(in.completedMotionId);
  evaluate(in, out);
  command(in, out);
  return out;
}

void H2rFsm::evaluate(const FsmInputs& in, FsmOutput& out) {
  const ControlParameters& p = parameters_;
  switch (state_) {
    case H2rState::Init:
      if (graspPoseReached(in.servoTrajectoryEnded, in.servoErrorNorm, p.servoTolerance)) {
        enter(H2rState::Grasp, in, out, "grasp reached",
              {{"|e|", in.servoErrorNorm}, {"eps_v", p.servoTolerance}});
      }
      break;
    case H2rState::Grasp: {
      const double contactForce = graspContactForce(p.contactForceRatio, p.closingGripForce);
      if (contact_.update(graspContactEstablished(in.contacts, in.gripForce, contactForce),
                          in.period, parameters_.contactConfirmTime)) {
        enter(H2rState::MoveBack, in, out, "contact at min grip force",
              {{"f_n", in.gripForce},
               {"contacts", static_cast<double>(in.contacts)},
               {"r_c*f_n,min", contactForce}});
      }
      break;
    }
    case H2rState::MoveBack: {
      const bool stable = settle_.update(slipQuiet(in.slipVelocity, p.slipVelocityThreshold),
                                         in.period, parameters_.settleTime);
      if (moveBack_.done() && stable) {
        const double stableFor = settle_.elapsed();
        enter(H2rState::Holding, in, out, "move back done, load stable",
              {{"omega", in.slipVelocity}, {"t_stable", stableFor}});
      }
      break;
    }
    case H2rState::Holding:
      break;
  }
}

void H2rFsm::command(const FsmInputs& in, FsmOutput& out) {
  switch (state_) {
    case H2rState::Init:
      out.grip = detail::gripMode(GripMode::Open);
      out.arm = detail::armServo();
      out.servoEnabled = true;
      break;
    case H2rState::Grasp:  // close with the minimum grip force; the servo keeps tracking
      out.grip = detail::gripMode(GripMode::FixedForce, parameters_.closingGripForce);
      out.arm = detail::armServo();
      out.servoEnabled = true;
      break;
    case H2rState::MoveBack: {
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
      out.grip.floor =
          cueFloor_.update(-in.verticalForce, !moveBack_.done(), in.period, parameters_);
      // Away from the giver along the retreat direction (the haptic cue of §3.1).
      out.arm = moveBack_.driveAlong(ArmMotionKind::MoveBack, in.retreatDirection,
                                     parameters_.moveBackDistance, parameters_.moveBackDuration,
                                     false, in.completedMotionId);
      break;
    }
    case H2rState::Holding:
      out.grip = detail::gripMode(GripMode::SlippingAvoidanceDynamic);
      out.grip.floor = cueFloor_.update(-in.verticalForce, false, in.period, parameters_);
      out.arm = detail::armStop();
      break;
  }
}

}  // namespace handover::core::fsm
