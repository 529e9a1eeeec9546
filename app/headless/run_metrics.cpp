// The docs/method.md §8 score of a run, accumulated tick by tick from telemetry records and events.
#include "app/headless/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/task/sim_handover_task.hpp"
#include "core/control/grip_controller.hpp"
#include "core/fsm/handover_fsm.hpp"
#include "drivers/sim/human_partner.hpp"

namespace handover::app {
namespace {

using core::GripMode;
using core::fsm::H2rState;
using core::fsm::R2rGiverState;
using core::fsm::R2rReceiverState;
using ReceiverPhase = drivers::sim::HumanReceiver::Phase;

template <typename Enum>
constexpr std::uint8_t raw(Enum value) {
  return static_cast<std::uint8_t>(value);
}

RobotScore robotScore(int robot) {
  RobotScore score;
  score.robot = robot;
  score.peakGripForce = kNaN;
  score.finalGripForce = kNaN;
  score.minGripMargin = kNaN;
  score.timeBelowMinGrip = 0.0;
  score.peakSlipAngle = kNaN;
  score.peakSlipDistance = kNaN;
  score.observerRmsError = kNaN;
  score.observerSamples = 0.0;
  score.turnAfterRelease = kNaN;
  score.slideAfterRelease = kNaN;
  return score;
}

double maxOrFirst(double current, double value) {
  return std::isnan(current) ? value : std::max(current, value);
}

double minOrFirst(double current, double value) {
  return std::isnan(current) ? value : std::min(current, value);
}

}  // namespace

const char* failureKindName(FailureKind kind) {
  switch (kind) {
    case FailureKind::None:
      return nullptr;
    case FailureKind::Drop:
      return "drop";
    case FailureKind::Timeout:
      return "timeout";
    case FailureKind::PrematureRelease:
      return "premature_release";
    case FailureKind::Fault:
      return "fault";
    case FailureKind::TurnedInReceiver:
      return "turned_in_receiver";
    case FailureKind::SlidInReceiver:
      return "slid_in_receiver";
    case FailureKind::Stopped:
      return "stopped";
  }
  return nullptr;
}

const char* handoverPhaseName(HandoverPhase phase) {
  switch (phase) {
    case HandoverPhase::H2R:
      return "h2r";
    case HandoverPhase::R2H:
      return "r2h";
    case HandoverPhase::R2R:
      return "r2r";
  }
  return "unknown";
}

ScoreThresholds scoreThresholdsFor(const drivers::sim::ScenarioSpec& scenario,
                                   const core::ControlParameters& parameters) {
  ScoreThresholds thresholds;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kMaxRobots); ++i) {
    thresholds.gripLimit[i] = parameters.maxGripForce;
    if (i < scenario.robots.size()) {
      thresholds.gripLimit[i] =
          std::min(parameters.maxGripForce, scenario.robots[i].gripper.maxForce);
    }
  }
  return thresholds;
}

RunMetrics::RunMetrics(drivers::sim::TaskKind task, ScoreThresholds thresholds)
    : task_(task), thresholds_(thresholds) {
  transitions_.reserve(kMaxTransitions);
  reset();
}

void RunMetrics::reset() {
  auto setUp = [this](int index, HandoverPhase kind, Party giver, Party receiver) {
    PhaseAccumulator& phase = phases_[index];
    phase = PhaseAccumulator{};
    phase.score.phase = kind;
    phase.giver = giver;
    phase.receiver = receiver;
    PhaseScore& s = phase.score;
    s.successTime = kNaN;
    s.totalTime = kNaN;
    s.transferTime = kNaN;
    s.releaseLatency = kNaN;
    s.cueTime = kNaN;
    s.releaseTime = kNaN;
    s.supportAtRelease = kNaN;
    s.receiver = robotScore(receiver == Party::Robot0 ? 0 : -1);
    s.giver = robotScore(giver == Party::Robot0 ? 0 : giver == Party::Robot1 ? 1 : -1);
    phase.contactStart = kNaN;
    phase.heldSince = kNaN;
  };
  using drivers::sim::TaskKind;
  switch (task_) {
    case TaskKind::H2R:
      phaseCount_ = 1;
      setUp(0, HandoverPhase::H2R, Party::HumanGiver, Party::Robot0);
      break;
    case TaskKind::R2H:
      phaseCount_ = 1;
      setUp(0, HandoverPhase::R2H, Party::Robot0, Party::HumanReceiver);
      break;
    case TaskKind::H2RThenR2H:
      phaseCount_ = 2;
      setUp(0, HandoverPhase::H2R, Party::HumanGiver, Party::Robot0);
      setUp(1, HandoverPhase::R2H, Party::Robot0, Party::HumanReceiver);
      break;
    case TaskKind::R2R:
      phaseCount_ = 1;
      setUp(0, HandoverPhase::R2R, Party::Robot1, Party::Robot0);
      break;
  }
  transitions_.clear();
  droppedTransitions_ = 0;
  haveRecord_ = false;
  lastTime_ = 0.0;
  finished_ = false;
  stoppedByOperator_ = false;
}

RunMetrics::PhaseAccumulator* RunMetrics::phaseOfMachine(MachineKind machine) noexcept {
  HandoverPhase wanted = HandoverPhase::H2R;
  switch (machine) {
    case MachineKind::H2R:
      wanted = HandoverPhase::H2R;
      break;
    case MachineKind::R2H:
      wanted = HandoverPhase::R2H;
      break;
    case MachineKind::R2RGiver:
    case MachineKind::R2RReceiver:
      wanted = HandoverPhase::R2R;
      break;
    case MachineKind::None:
      return nullptr;
  }
  for (int i = 0; i < phaseCount_; ++i) {
    if (phases_[i].score.phase == wanted && !phases_[i].closed) return &phases_[i];
  }
  return nullptr;
}

void RunMetrics::onEvent(const RuntimeEvent& event) noexcept {
  if (event.kind != RuntimeEvent::Kind::Transition || finished_) return;
  const core::fsm::TransitionEvent& t = event.transition;
  if (transitions_.size() < kMaxTransitions) {
    transitions_.push_back({event.time, event.robot, t.machine, t.from, t.to, t.guard});
  } else {
    ++droppedTransitions_;
  }
  PhaseAccumulator* phase = phaseOfMachine(machineKindOf(t.machine));
  if (phase == nullptr) return;
  PhaseScore& s = phase->score;
  switch (s.phase) {
    case HandoverPhase::H2R:
      // The cue of H2R: the robot's move-back (the giver feels it and lets go).
      if (t.toState == raw(H2rState::MoveBack) && std::isnan(s.cueTime)) s.cueTime = event.time;
      break;
    case HandoverPhase::R2H:
      break;  // its cue is the human's pull, seen in the records
    case HandoverPhase::R2R:
      if (machineKindOf(t.machine) == MachineKind::R2RGiver) {
        if (t.fromState == raw(R2rGiverState::Wait) && t.toState == raw(R2rGiverState::Release) &&
            !phase->released) {
          s.cueTime = event.time;  // Eq. 17: the release that succeeds is the last one
        }
        if (t.fromState == raw(R2rGiverState::Release) && t.toState == raw(R2rGiverState::Wait)) {
          ++s.aborts;  // Eq. 18
        }
      } else if (t.toState == raw(R2rReceiverState::Regrasp)) {
        ++s.regrasps;  // Eq. 19
      }
      break;
  }
}

bool RunMetrics::phaseRunsNow(const PhaseAccumulator& phase,
                              const TelemetryRecord& record) const noexcept {
  switch (phase.score.phase) {
    case HandoverPhase::H2R:
      return record.robots[0].machine == raw(MachineKind::H2R);
    case HandoverPhase::R2H:
      return record.robots[0].machine == raw(MachineKind::R2H);
    case HandoverPhase::R2R:
      return true;
  }
  return false;
}

void RunMetrics::onRecord(const TelemetryRecord& record) noexcept {
  if (finished_) return;
  double dt = haveRecord_ ? record.time - lastTime_ : 0.0;
  if (!std::isfinite(dt) || dt < 0.0) dt = 0.0;
  for (int i = 0; i < phaseCount_; ++i) {
    PhaseAccumulator& phase = phases_[i];
    if (phase.closed) continue;
    const bool runs = phaseRunsNow(phase, record);
    if (!phase.active && runs) {
      startPhase(phase, record);
    } else if (phase.active && !runs) {
      closePhase(phase);  // it ended with the previous record
      continue;
    }
    if (phase.active) updatePhase(phase, record, dt);
  }
  lastTime_ = record.time;
  haveRecord_ = true;
}

void RunMetrics::startPhase(PhaseAccumulator& phase, const TelemetryRecord& record) noexcept {
  phase.active = true;
  phase.score.started = true;
  phase.score.startTime = record.time;
  phase.score.endTime = record.time;
}

void RunMetrics::updatePhase(PhaseAccumulator& phase, const TelemetryRecord& r,
                             double dt) noexcept {
  PhaseScore& s = phase.score;
  s.endTime = r.time;
  if (r.dropped) s.dropped = true;

  double giverGrip = 0.0;
  switch (phase.giver) {
    case Party::HumanGiver:
      giverGrip = r.giverHandForce;
      break;
    case Party::Robot0:
      giverGrip = r.robots[0].trueGripForce;
      break;
    case Party::Robot1:
      giverGrip = r.robots[1].trueGripForce;
      break;
    case Party::HumanReceiver:
      break;
  }
  bool receiverContact = false;
  double receiverSupport = 0.0;
  if (phase.receiver == Party::HumanReceiver) {
    const auto hand = static_cast<ReceiverPhase>(r.receiverPhase);
    receiverContact = r.receiverHandForce >= thresholds_.contactForce ||
                      hand == ReceiverPhase::Sharing || hand == ReceiverPhase::Pulling ||
                      hand == ReceiverPhase::Holding;
    receiverSupport = r.receiverHandSupport;
  } else {
    const RobotTelemetry& robot = r.robots[phase.receiver == Party::Robot1 ? 1 : 0];
    receiverContact = robot.trueContact;
    receiverSupport = robot.trueSupport;
  }

  // The receiver's contact that carries through the release (a contact that was lost before
  // the release does not count: its time starts again at the next contact).
  if (!phase.released) {
    if (receiverContact) {
      if (std::isnan(phase.contactStart)) phase.contactStart = r.time;
    } else {
      phase.contactStart = kNaN;
    }
  }
  // The R2H cue: the human's pull.
  if (s.phase == HandoverPhase::R2H && std::isnan(s.cueTime) &&
      r.receiverPhase == raw(ReceiverPhase::Pulling)) {
    s.cueTime = r.time;
  }

  // A release: the giver's grip falls below the contact threshold.
  const bool gripping = giverGrip >= thresholds_.contactForce;
  if (phase.haveGiverGrip && phase.giverGripping && !gripping) {
    const double weight = r.objectWeight;
    s.supportAtRelease = weight > 0.0 ? receiverSupport / weight : kNaN;
    if (!(receiverSupport >= thresholds_.carriedFraction * weight)) ++s.prematureReleases;
    if (!phase.released && receiverContact) {
      phase.released = true;
      s.releaseTime = r.time;
      s.transferTime = r.time - phase.contactStart;
      if (std::isfinite(s.cueTime) && s.cueTime <= r.time) s.releaseLatency = r.time - s.cueTime;
    }
  }
  phase.giverGripping = gripping;
  phase.haveGiverGrip = true;

  // Success: after the full release the receiver holds on for the hold time.
  if (phase.released && !phase.confirmed) {
    if (receiverContact && !r.dropped) {
      if (std::isnan(phase.heldSince)) phase.heldSince = r.time;
      if (r.time - phase.heldSince >= thresholds_.holdTime - 1e-9) {
        phase.confirmed = true;
        s.successTime = s.releaseTime;
      }
    } else {
      phase.heldSince = kNaN;
    }
  }

  // Safe holds of the phase's robots.
  for (const RobotScore* robot : {&s.receiver, &s.giver}) {
    if (robot->robot < 0 || robot->robot >= r.robotCount) continue;
    const std::uint8_t reason = r.robots[robot->robot].holdReason;
    if (reason != 0 && phase.holdReason[robot->robot] == 0) ++s.faultHolds;
    if (r.robots[robot->robot].rejectedSample != 0) ++s.rejectedSamples;
    phase.holdReason[robot->robot] = reason;
  }

  if (s.receiver.robot >= 0) updateRobot(phase, s.receiver, r, gripping, phase.released, dt);
  if (s.giver.robot >= 0) updateRobot(phase, s.giver, r, receiverContact, false, dt);
}

void RunMetrics::updateRobot(PhaseAccumulator& phase, RobotScore& score, const TelemetryRecord& r,
                             bool partnerHolds, bool received, double dt) noexcept {
  if (score.robot >= r.robotCount) return;
  const RobotTelemetry& t = r.robots[score.robot];
  RobotAccumulator& a = phase.robots[score.robot];
  if (std::isfinite(t.gripForce)) {
    score.peakGripForce = maxOrFirst(score.peakGripForce, t.gripForce);
    score.finalGripForce = t.gripForce;
  }
  const auto mode = static_cast<GripMode>(t.gripMode);
  // Motions of the object in the fingers that the controller makes on purpose.
  const bool deliberate = mode == GripMode::Pivoting || mode == GripMode::ControlledSliding;
  // What the grip is doing, through holds: a hold keeps the mode it holds.
  if (mode != GripMode::Hold) a.lastActiveMode = t.gripMode;
  const auto active = static_cast<GripMode>(a.lastActiveMode);
  const bool lettingGo = core::gripModeReleases(active) || core::gripModeSlipsOnPurpose(active) ||
                         core::gripModeReleases(mode) || core::gripModeSlipsOnPurpose(mode);

  // The grip invariant from the controller's own signals.
  const double deficit =
      std::min(t.minGripForce, thresholds_.gripLimit[score.robot]) - t.gripReference;
  if (t.grasping && !lettingGo && std::isfinite(deficit) && deficit > 1e-9) {
    a.deficitFor += dt;
    if (a.deficitFor > kGripLag + 1e-9) {
      score.gripDeficitTime += dt;
      score.worstGripDeficit = std::max(score.worstGripDeficit, deficit);
    }
  } else {
    a.deficitFor = 0.0;
  }
  if (t.trueContact) {
    if (!a.inContact) {  // a new grasp: its slip starts from zero
      a.slipAngle = 0.0;
      a.slipDistance = 0.0;
    }
    if (!deliberate && std::isfinite(t.trueSlipRate) && std::isfinite(t.trueSlipSpeed)) {
      a.slipAngle += t.trueSlipRate * dt;
      a.slipDistance += std::abs(t.trueSlipSpeed) * dt;
    }
    score.peakSlipAngle = maxOrFirst(score.peakSlipAngle, std::abs(a.slipAngle));
    score.peakSlipDistance = maxOrFirst(score.peakSlipDistance, a.slipDistance);
    if (t.estimateValid && std::isfinite(t.slipVelocity) && std::isfinite(t.trueSlipRate)) {
      const double error = std::clamp(t.slipVelocity - t.trueSlipRate, -1e6, 1e6);
      a.observerSquares += error * error;
      score.observerSamples += 1.0;
    }
    // The object's place in the fingers (truth), outside what the robot does on purpose.
    if (!a.inContact) a.heldAngle = 0.0;
    if (!lettingGo && std::isfinite(t.trueSlipRate) && std::isfinite(t.trueSlipSpeed)) {
      a.heldAngle += t.trueSlipRate * dt;
      score.slideOutsideRelease += std::abs(t.trueSlipSpeed) * dt;
      score.turnOutsideRelease = std::max(score.turnOutsideRelease, std::abs(a.heldAngle));
    }
    // A received object stays put: from the giver's full release on.
    if (received && std::isnan(score.turnAfterRelease)) {
      score.turnAfterRelease = 0.0;
      score.slideAfterRelease = 0.0;
      a.receivedAngle = 0.0;
    }
    if (received && !deliberate && std::isfinite(t.trueSlipRate) &&
        std::isfinite(t.trueSlipSpeed)) {
      a.receivedAngle += t.trueSlipRate * dt;
      score.slideAfterRelease += std::abs(t.trueSlipSpeed) * dt;
      score.turnAfterRelease = std::max(score.turnAfterRelease, std::abs(a.receivedAngle));
    }
    const bool alone =
        !partnerHolds && !deliberate && mode != GripMode::ReleaseRamp && mode != GripMode::Open;
    if (alone && t.trueMinGripForce > 0.0 && t.trueGripForce > 0.0 &&
        std::isfinite(t.trueMinGripForce) && std::isfinite(t.trueGripForce)) {
      score.minGripMargin =
          minOrFirst(score.minGripMargin, (t.trueGripForce - t.trueMinGripForce) / t.trueGripForce);
      if (t.trueGripForce < t.trueMinGripForce) score.timeBelowMinGrip += dt;
    }
  }
  a.inContact = t.trueContact;
}

void RunMetrics::closePhase(PhaseAccumulator& phase) noexcept {
  PhaseScore& s = phase.score;
  phase.active = false;
  phase.closed = true;
  if (!s.started) {
    s.success = false;
    s.failure = FailureKind::Timeout;
    return;
  }
  // The object stays where the receiving robot holds it (a human receiver has no such figure).
  const bool turned = s.receiver.robot >= 0 && s.receiver.turnAfterRelease >= kReceivedTurnLimit;
  const bool slid = s.receiver.robot >= 0 && s.receiver.slideAfterRelease >= kReceivedSlideLimit;
  s.success = phase.confirmed && !s.dropped && s.prematureReleases == 0 && !turned && !slid;
  if (s.success) {
    s.failure = FailureKind::None;
  } else if (s.prematureReleases > 0) {
    s.failure = FailureKind::PrematureRelease;
  } else if (s.dropped) {
    s.failure = FailureKind::Drop;
  } else if (phase.confirmed && turned) {
    s.failure = FailureKind::TurnedInReceiver;
  } else if (phase.confirmed && slid) {
    s.failure = FailureKind::SlidInReceiver;
  } else if (stoppedByOperator_) {
    s.failure = FailureKind::Stopped;
  } else if (s.faultHolds > 0) {
    s.failure = FailureKind::Fault;
  } else {
    s.failure = FailureKind::Timeout;
  }
  s.totalTime = (s.success ? s.successTime : s.endTime) - s.startTime;
  for (RobotScore* robot : {&s.receiver, &s.giver}) {
    if (robot->robot < 0) continue;
    const RobotAccumulator& a = phase.robots[robot->robot];
    if (std::isnan(robot->minGripMargin)) robot->timeBelowMinGrip = kNaN;  // never alone
    robot->observerRmsError =
        robot->observerSamples > 0.0 ? std::sqrt(a.observerSquares / robot->observerSamples) : kNaN;
  }
}

void RunMetrics::finish(bool stoppedByOperator) noexcept {
  if (finished_) return;
  stoppedByOperator_ = stoppedByOperator;
  for (int i = 0; i < phaseCount_; ++i) {
    if (!phases_[i].closed) closePhase(phases_[i]);
  }
  finished_ = true;
}

bool RunMetrics::success() const {
  for (int i = 0; i < phaseCount_; ++i) {
    if (!phases_[i].score.success) return false;
  }
  return true;
}

FailureKind RunMetrics::failure() const {
  for (int i = 0; i < phaseCount_; ++i) {
    if (!phases_[i].score.success) {
      return phases_[i].score.failure == FailureKind::None ? FailureKind::Timeout
                                                           : phases_[i].score.failure;
    }
  }
  return FailureKind::None;
}

std::vector<MetricValue> RunMetrics::metrics() const {
  std::vector<MetricValue> out;
  for (int i = 0; i < phaseCount_; ++i) {
    const PhaseScore& s = phases_[i].score;
    const std::string p = handoverPhaseName(s.phase);
    out.push_back({p + ".success", s.success ? 1.0 : 0.0});
    out.push_back({p + ".total_time_s", s.totalTime});
    out.push_back({p + ".transfer_time_s", s.transferTime});
    out.push_back({p + ".release_latency_s", s.releaseLatency});
    out.push_back({p + ".premature_releases", static_cast<double>(s.prematureReleases)});
    out.push_back({p + ".support_at_release", s.supportAtRelease});
    out.push_back({p + ".fault_holds", static_cast<double>(s.faultHolds)});
    out.push_back({p + ".rejected_samples", static_cast<double>(s.rejectedSamples)});
    if (s.phase == HandoverPhase::R2R) {
      out.push_back({p + ".aborts", static_cast<double>(s.aborts)});
      out.push_back({p + ".regrasps", static_cast<double>(s.regrasps)});
    }
    const std::pair<const char*, const RobotScore*> roles[] = {{"receiver", &s.receiver},
                                                               {"giver", &s.giver}};
    for (const auto& [role, robot] : roles) {
      if (robot->robot < 0) continue;
      const std::string r = p + "." + role + ".";
      out.push_back({r + "peak_grip_force_N", robot->peakGripForce});
      out.push_back({r + "final_grip_force_N", robot->finalGripForce});
      out.push_back({r + "min_grip_margin", robot->minGripMargin});
      out.push_back({r + "time_below_min_grip_s", robot->timeBelowMinGrip});
      out.push_back({r + "peak_slip_angle_rad", robot->peakSlipAngle});
      out.push_back({r + "peak_slip_distance_m", robot->peakSlipDistance});
      out.push_back({r + "observer_rms_error_rad_s", robot->observerRmsError});
      out.push_back({r + "grip_deficit_time_s", robot->gripDeficitTime});
      out.push_back({r + "worst_grip_deficit_N", robot->worstGripDeficit});
      out.push_back({r + "slide_outside_release_m", robot->slideOutsideRelease});
      out.push_back({r + "turn_outside_release_rad", robot->turnOutsideRelease});
      if (robot == &s.receiver) {  // a robot receiver: H2R and R2R
        out.push_back({r + "turn_after_release_rad", robot->turnAfterRelease});
        out.push_back({r + "slide_after_release_m", robot->slideAfterRelease});
      }
    }
  }
  return out;
}

}  // namespace handover::app
