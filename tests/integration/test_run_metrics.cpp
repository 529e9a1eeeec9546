// RunMetrics on synthetic record streams: each docs/method.md §8 figure and each failure kind
// computed from hand-made ticks whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "app/headless/headless_runner.hpp"
#include "app/headless/run_metrics.hpp"
#include "app/task/sim_handover_task.hpp"
#include "core/control/grip_controller.hpp"
#include "core/fsm/handover_fsm.hpp"
#include "drivers/sim/human_partner.hpp"

namespace handover::app {
namespace {

using drivers::sim::TaskKind;
using ReceiverPhase = drivers::sim::HumanReceiver::Phase;

constexpr double kPeriod = 0.002;
constexpr double kWeight = 2.845;  // N (object A)

template <typename Enum>
std::uint8_t raw(Enum value) {
  return static_cast<std::uint8_t>(value);
}

// Feeds ticks 0, h, 2h … until `end`; `shape` fills each record (already reset to defaults).
void feed(RunMetrics& metrics, double end, int robots,
          const std::function<void(double, TelemetryRecord&)>& shape,
          const std::function<void(double, RunMetrics&)>& events = {}) {
  const int ticks = static_cast<int>(std::lround(end / kPeriod));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * kPeriod;
    if (events) events(t, metrics);
    TelemetryRecord r;
    r.tick = static_cast<std::uint64_t>(k);
    r.time = t;
    r.robotCount = static_cast<std::uint8_t>(robots);
    r.objectWeight = kWeight;
    shape(t, r);
    metrics.onRecord(r);
  }
  metrics.finish();
}

bool near(double t, double at) {
  return std::abs(t - at) < 0.5 * kPeriod;
}

RuntimeEvent transition(double t, int robot, const char* machine, std::uint8_t from,
                        std::uint8_t to, const char* guard) {
  RuntimeEvent e;
  e.kind = RuntimeEvent::Kind::Transition;
  e.time = t;
  e.robot = static_cast<std::uint8_t>(robot);
  e.transition.time = t;
  e.transition.machine = machine;
  e.transition.from = "from";
  e.transition.to = "to";
  e.transition.fromState = from;
  e.transition.toState = to;
  e.transition.guard = guard;
  return e;
}

double metric(const RunMetrics& m, const std::string& key) {
  for (const MetricValue& v : m.metrics()) {
    if (v.key == key) return v.value;
  }
  ADD_FAILURE() << "no metric " << key;
  return std::nan("");
}

// H2R: the robot touches at 1.0 s, moves back (cue) at 1.2 s; the giver's hand is open at 1.6 s.
void h2rShape(double t, TelemetryRecord& r, double supportAfter = kWeight) {
  RobotTelemetry& robot = r.robots[0];
  robot.machine = raw(MachineKind::H2R);
  robot.gripMode = raw(core::GripMode::SlippingAvoidanceDynamic);
  robot.estimateValid = true;
  const bool contact = t >= 1.0 - 1e-9;
  const bool released = t >= 1.6 - 1e-9;
  robot.trueContact = contact;
  robot.gripForce = contact ? (t < 3.0 ? 5.0 : 4.5) : 0.0;
  if (near(t, 2.0)) robot.gripForce = 6.0;  // the peak
  robot.trueGripForce = contact ? 5.0 : 0.0;
  robot.trueSupport = released ? supportAfter : (contact ? 0.4 * kWeight : 0.0);
  // The plant's minimum: 4 N once the robot holds alone, 4.9 N while shared (not scored), and
  // an occasional 0 (not evaluated yet: ignored).
  robot.trueMinGripForce = !contact ? 0.0 : (released ? 4.0 : 4.9);
  if (near(t, 2.5)) robot.trueMinGripForce = 0.0;
  // 0.1 rad/s and 0.01 m/s of true slip during [2, 2.5): 0.05 rad and 5 mm.
  const bool slipping = contact && t >= 2.0 - 1e-9 && t < 2.5 - 1e-9;
  robot.trueSlipRate = slipping ? 0.1 : 0.0;
  robot.trueSlipSpeed = slipping ? 0.01 : 0.0;
  robot.slipVelocity = robot.trueSlipRate + 0.02;  // a constant observer error
  r.giverHandForce = released ? 0.0 : (contact ? 0.6 * kWeight : kWeight);
  r.giverPhase = raw(released ? drivers::sim::HumanGiver::Phase::Gone
                              : drivers::sim::HumanGiver::Phase::Sharing);
}

void h2rCue(double t, RunMetrics& m) {
  if (near(t, 1.2)) {
    m.onEvent(transition(t, 0, "H2R", raw(core::fsm::H2rState::Grasp),
                         raw(core::fsm::H2rState::MoveBack), "contact at min grip force"));
  }
}

TEST(RunMetrics, H2rSuccessWithKnownTransferTimeAndLatency) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 5.0, 1, [](double t, TelemetryRecord& r) { h2rShape(t, r); }, h2rCue);
  ASSERT_EQ(m.phaseCount(), 1);
  const PhaseScore& s = m.phase(0);
  EXPECT_TRUE(s.success);
  EXPECT_EQ(s.failure, FailureKind::None);
  EXPECT_TRUE(m.success());
  EXPECT_EQ(m.failure(), FailureKind::None);
  EXPECT_NEAR(s.transferTime, 0.6, 1e-9);
  EXPECT_NEAR(s.releaseLatency, 0.4, 1e-9);
  EXPECT_NEAR(s.successTime, 1.6, 1e-9);
  EXPECT_NEAR(s.totalTime, 1.6, 1e-9);
  EXPECT_EQ(s.prematureReleases, 0);
  EXPECT_NEAR(s.supportAtRelease, 1.0, 1e-9);
  EXPECT_NEAR(s.receiver.peakGripForce, 6.0, 1e-12);
  EXPECT_NEAR(s.receiver.finalGripForce, 4.5, 1e-12);
  EXPECT_NEAR(s.receiver.minGripMargin, 0.2, 1e-12);  // (5 − 4)/5, not (5 − 4.9)/5
  EXPECT_EQ(s.receiver.timeBelowMinGrip, 0.0);
  EXPECT_NEAR(s.receiver.peakSlipAngle, 0.05, 1e-6);
  EXPECT_NEAR(s.receiver.peakSlipDistance, 0.005, 1e-7);
  EXPECT_NEAR(s.receiver.observerRmsError, 0.02, 1e-9);
  EXPECT_EQ(s.giver.robot, -1);  // the human gives
  EXPECT_NEAR(metric(m, "h2r.transfer_time_s"), 0.6, 1e-9);
  EXPECT_NEAR(metric(m, "h2r.release_latency_s"), 0.4, 1e-9);
  EXPECT_EQ(metric(m, "h2r.success"), 1.0);
  EXPECT_NEAR(metric(m, "h2r.receiver.min_grip_margin"), 0.2, 1e-12);
  ASSERT_EQ(m.transitions().size(), 1u);
  EXPECT_STREQ(m.transitions()[0].machine, "H2R");
  EXPECT_STREQ(m.transitions()[0].guard, "contact at min grip force");
  EXPECT_NEAR(m.transitions()[0].time, 1.2, 1e-9);
}

TEST(RunMetrics, GripBelowTheTrueMinimumGivesANegativeMarginAndItsDuration) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 5.0, 1,
      [](double t, TelemetryRecord& r) {
        h2rShape(t, r);
        if (t >= 3.0 - 1e-9 && t < 3.2 - 1e-9) r.robots[0].trueMinGripForce = 6.0;
      },
      h2rCue);
  const PhaseScore& s = m.phase(0);
  EXPECT_NEAR(s.receiver.minGripMargin, -0.2, 1e-12);  // (5 − 6)/5
  EXPECT_NEAR(s.receiver.timeBelowMinGrip, 0.2, 1e-9);
  EXPECT_NEAR(metric(m, "h2r.receiver.time_below_min_grip_s"), 0.2, 1e-9);
  EXPECT_TRUE(s.success);  // the score of the grip does not decide success
}

// A received object stays put (docs/method.md §8, §9.4): after the giver's full release (1.6 s)
// the object turns less than 0.087 rad and slides less than 1 cm in the robot's fingers.
TEST(RunMetrics, AnObjectThatTurnsInTheReceiversFingersAfterTheReleaseFails) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 4.0, 1,
      [](double t, TelemetryRecord& r) {
        h2rShape(t, r);
        if (t >= 3.0 - 1e-9 && t < 3.5 - 1e-9) r.robots[0].trueSlipRate = -0.3;  // 0.15 rad
      },
      h2rCue);
  const PhaseScore& s = m.phase(0);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, FailureKind::TurnedInReceiver);
  EXPECT_STREQ(failureKindName(s.failure), "turned_in_receiver");
  // The shape's own 0.05 rad at [2, 2.5) and then −0.15 rad: the net turn's largest magnitude.
  EXPECT_NEAR(s.receiver.turnAfterRelease, 0.1, 1e-6);
  EXPECT_NEAR(metric(m, "h2r.receiver.turn_after_release_rad"), 0.1, 1e-6);
  EXPECT_NEAR(s.transferTime, 0.6, 1e-9);  // the transfer itself happened
}

TEST(RunMetrics, AnObjectThatSlidesACentimetreInTheReceiversFingersAfterTheReleaseFails) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 4.0, 1,
      [](double t, TelemetryRecord& r) {
        h2rShape(t, r);
        if (t >= 3.0 - 1e-9 && t < 3.5 - 1e-9) r.robots[0].trueSlipSpeed = 0.012;  // 6 mm
      },
      h2rCue);
  const PhaseScore& s = m.phase(0);
  EXPECT_EQ(s.failure, FailureKind::SlidInReceiver);
  EXPECT_STREQ(failureKindName(s.failure), "slid_in_receiver");
  EXPECT_NEAR(metric(m, "h2r.receiver.slide_after_release_m"), 0.011, 1e-6);  // 5 + 6 mm
}

TEST(RunMetrics, ATurnBeforeTheReleaseOrOnPurposeIsNotCountedAgainstTheReceiver) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 4.0, 1,
      [](double t, TelemetryRecord& r) {
        h2rShape(t, r);
        RobotTelemetry& robot = r.robots[0];
        if (t >= 1.0 - 1e-9 && t < 1.5 - 1e-9) robot.trueSlipRate = 0.4;  // shared: 0.2 rad
        if (t >= 3.0 - 1e-9 && t < 3.5 - 1e-9) {  // pivoting on purpose: 0.5 rad
          robot.gripMode = raw(core::GripMode::Pivoting);
          robot.trueSlipRate = 1.0;
          robot.trueSlipSpeed = 0.05;
        }
      },
      h2rCue);
  const PhaseScore& s = m.phase(0);
  EXPECT_TRUE(s.success) << failureKindName(s.failure);
  EXPECT_NEAR(s.receiver.turnAfterRelease, 0.05, 1e-6);  // the shape's own slip only
  EXPECT_NEAR(s.receiver.slideAfterRelease, 0.005, 1e-7);
}

TEST(RunMetrics, H2rDropAfterTheReleaseIsADrop) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 3.0, 1,
      [](double t, TelemetryRecord& r) {
        h2rShape(t, r);
        if (t >= 2.0 - 1e-9) {  // the object slides out of the fingers and falls
          r.robots[0].trueContact = false;
          r.robots[0].trueSupport = 0.0;
          r.dropped = t >= 2.2 - 1e-9;
        }
      },
      h2rCue);
  const PhaseScore& s = m.phase(0);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, FailureKind::Drop);
  EXPECT_EQ(m.failure(), FailureKind::Drop);
  EXPECT_STREQ(failureKindName(m.failure()), "drop");
  EXPECT_EQ(s.prematureReleases, 0);
  EXPECT_NEAR(s.transferTime, 0.6, 1e-9);  // the transfer itself happened
  EXPECT_NEAR(s.totalTime, 3.0, 1e-9);     // no success: to the end
}

TEST(RunMetrics, H2rGiverLettingGoBeforeTheRobotCarriesIsPremature) {
  RunMetrics m(TaskKind::H2R);
  feed(
      m, 3.0, 1, [](double t, TelemetryRecord& r) { h2rShape(t, r, 0.5 * kWeight); }, h2rCue);
  const PhaseScore& s = m.phase(0);
  EXPECT_EQ(s.prematureReleases, 1);
  EXPECT_NEAR(s.supportAtRelease, 0.5, 1e-9);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, FailureKind::PrematureRelease);
  EXPECT_STREQ(failureKindName(s.failure), "premature_release");
}

TEST(RunMetrics, H2rSafeHoldWithoutTransferIsAFault) {
  RunMetrics m(TaskKind::H2R);
  feed(m, 3.0, 1, [](double t, TelemetryRecord& r) {
    h2rShape(t, r);
    if (t >= 1.1 - 1e-9) {  // the sensor falls silent: the robot holds, the giver keeps it
      r.robots[0].holdReason = raw(HoldReason::SensorSilent);
      r.giverHandForce = 0.6 * kWeight;
      r.robots[0].trueSupport = 0.4 * kWeight;
    }
  });
  const PhaseScore& s = m.phase(0);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, FailureKind::Fault);
  EXPECT_EQ(s.faultHolds, 1);
  EXPECT_TRUE(std::isnan(s.releaseLatency));  // no cue, no release
  EXPECT_TRUE(std::isnan(s.transferTime));
}

// R2H: the robot holds 3 N; the receiver shares from 1 s, pulls at 2 s; the robot opens at 2.3 s.
void r2hShape(double t, TelemetryRecord& r, double supportAtOpen, double openAt) {
  RobotTelemetry& robot = r.robots[0];
  robot.machine = raw(MachineKind::R2H);
  robot.gripMode = raw(core::GripMode::SlippingAvoidanceDynamic);
  robot.estimateValid = true;
  const bool open = t >= openAt - 1e-9;
  robot.trueContact = !open;
  robot.trueGripForce = open ? 0.0 : 3.0;
  robot.gripForce = open ? 0.0 : 3.0;
  robot.trueMinGripForce = open ? 0.0 : 2.0;
  robot.trueSupport = open ? 0.0 : kWeight;
  if (t >= 2.0 - 1e-9) {
    r.receiverPhase = raw(ReceiverPhase::Pulling);
    r.receiverHandForce = kWeight;
    r.receiverHandSupport = supportAtOpen;
  } else if (t >= 1.0 - 1e-9) {
    r.receiverPhase = raw(ReceiverPhase::Sharing);
    r.receiverHandForce = 0.5 * kWeight;
    r.receiverHandSupport = 0.5 * kWeight;
  } else {
    r.receiverPhase = raw(ReceiverPhase::Waiting);
  }
}

TEST(RunMetrics, R2hSuccessLatencyFromThePull) {
  RunMetrics m(TaskKind::R2H);
  feed(m, 4.0, 1, [](double t, TelemetryRecord& r) { r2hShape(t, r, 1.2 * kWeight, 2.3); });
  const PhaseScore& s = m.phase(0);
  EXPECT_TRUE(s.success);
  EXPECT_NEAR(s.cueTime, 2.0, 1e-9);
  EXPECT_NEAR(s.releaseLatency, 0.3, 1e-9);
  EXPECT_NEAR(s.transferTime, 1.3, 1e-9);  // the hand's contact from 1 s
  EXPECT_EQ(s.giver.robot, 0);
  EXPECT_EQ(s.receiver.robot, -1);
  EXPECT_NEAR(s.giver.minGripMargin, 1.0 / 3.0, 1e-12);  // alone before 1 s: (3 − 2)/3
  EXPECT_NEAR(s.giver.finalGripForce, 0.0, 1e-12);
  EXPECT_NEAR(metric(m, "r2h.giver.peak_grip_force_N"), 3.0, 1e-12);
}

TEST(RunMetrics, R2hOpeningWhileTheHumanCarriesHalfIsPremature) {
  RunMetrics m(TaskKind::R2H);
  feed(m, 4.0, 1, [](double t, TelemetryRecord& r) { r2hShape(t, r, 0.5 * kWeight, 2.2); });
  const PhaseScore& s = m.phase(0);
  EXPECT_EQ(s.prematureReleases, 1);
  EXPECT_NEAR(s.supportAtRelease, 0.5, 1e-9);
  EXPECT_NEAR(s.releaseLatency, 0.2, 1e-9);
  EXPECT_EQ(s.failure, FailureKind::PrematureRelease);
  EXPECT_NEAR(metric(m, "r2h.premature_releases"), 1.0, 0.0);
}

TEST(RunMetrics, R2hNeverReleasedIsATimeout) {
  RunMetrics m(TaskKind::R2H);
  feed(m, 4.0, 1, [](double t, TelemetryRecord& r) { r2hShape(t, r, kWeight, 99.0); });
  const PhaseScore& s = m.phase(0);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, FailureKind::Timeout);
  EXPECT_STREQ(failureKindName(s.failure), "timeout");
  EXPECT_TRUE(std::isnan(s.releaseLatency));
  EXPECT_NEAR(s.totalTime, 4.0, 1e-9);
  EXPECT_TRUE(std::isnan(metric(m, "r2h.release_latency_s")));
}

TEST(RunMetrics, R2rAbortRegraspAndTheLatencyOfTheReleaseThatSucceeded) {
  using core::fsm::R2rGiverState;
  using core::fsm::R2rReceiverState;
  RunMetrics m(TaskKind::R2R);
  feed(
      m, 5.0, 2,
      [](double t, TelemetryRecord& r) {
        RobotTelemetry& receiver = r.robots[0];
        RobotTelemetry& giver = r.robots[1];
        receiver.machine = raw(MachineKind::R2RReceiver);
        giver.machine = raw(MachineKind::R2RGiver);
        receiver.estimateValid = giver.estimateValid = true;
        const bool released = t >= 3.5 - 1e-9;
        receiver.trueContact = t >= 0.5 - 1e-9;
        receiver.gripForce = receiver.trueContact ? 12.5 : 0.0;
        receiver.trueSupport = released ? kWeight : (receiver.trueContact ? 0.3 * kWeight : 0.0);
        giver.trueContact = !released;
        giver.gripForce = released ? 0.0 : 11.0;
        giver.trueGripForce = released ? 0.0 : 11.0;
        giver.gripMode =
            raw(t >= 3.0 ? core::GripMode::ReleaseRamp : core::GripMode::SlippingAvoidanceDynamic);
      },
      [](double t, RunMetrics& metrics) {
        const auto g = [](R2rGiverState s) { return raw(s); };
        const auto rv = [](R2rReceiverState s) { return raw(s); };
        if (near(t, 1.0))
          metrics.onEvent(transition(t, 1, "R2R giver", g(R2rGiverState::Wait),
                                     g(R2rGiverState::Release), "Eq. 17"));
        if (near(t, 1.5))
          metrics.onEvent(transition(t, 1, "R2R giver", g(R2rGiverState::Release),
                                     g(R2rGiverState::Wait), "Eq. 18"));
        if (near(t, 1.6))
          metrics.onEvent(transition(t, 0, "R2R receiver", rv(R2rReceiverState::Wait),
                                     rv(R2rReceiverState::Regrasp), "Eq. 19"));
        if (near(t, 3.0))
          metrics.onEvent(transition(t, 1, "R2R giver", g(R2rGiverState::Wait),
                                     g(R2rGiverState::Release), "Eq. 17"));
      });
  const PhaseScore& s = m.phase(0);
  EXPECT_TRUE(s.success);
  EXPECT_EQ(s.aborts, 1);
  EXPECT_EQ(s.regrasps, 1);
  EXPECT_NEAR(s.releaseLatency, 0.5, 1e-9);  // from the second Eq. 17
  EXPECT_NEAR(s.transferTime, 3.0, 1e-9);    // receiver contact from 0.5 s
  EXPECT_EQ(s.receiver.robot, 0);
  EXPECT_EQ(s.giver.robot, 1);
  EXPECT_NEAR(s.receiver.finalGripForce, 12.5, 1e-12);
  EXPECT_NEAR(s.giver.peakGripForce, 11.0, 1e-12);
  EXPECT_EQ(m.transitions().size(), 4u);
  EXPECT_EQ(metric(m, "r2r.aborts"), 1.0);
  EXPECT_EQ(metric(m, "r2r.regrasps"), 1.0);
}

TEST(RunMetrics, H2rThenR2hHasTwoPhasesSplitAtTheMachineSwitch) {
  RunMetrics m(TaskKind::H2RThenR2H);
  feed(
      m, 8.0, 1,
      [](double t, TelemetryRecord& r) {
        if (t < 4.0 - 1e-9) {
          h2rShape(t, r);
        } else {
          r2hShape(t - 4.0, r, 1.2 * kWeight, 2.3);
        }
      },
      h2rCue);
  ASSERT_EQ(m.phaseCount(), 2);
  EXPECT_EQ(m.phase(0).phase, HandoverPhase::H2R);
  EXPECT_EQ(m.phase(1).phase, HandoverPhase::R2H);
  EXPECT_TRUE(m.phase(0).success);
  EXPECT_TRUE(m.phase(1).success);
  EXPECT_NEAR(m.phase(0).endTime, 4.0 - kPeriod, 1e-9);
  EXPECT_NEAR(m.phase(1).startTime, 4.0, 1e-9);
  EXPECT_NEAR(m.phase(1).releaseLatency, 0.3, 1e-9);
  EXPECT_NEAR(m.phase(1).totalTime, 2.3, 1e-9);
  EXPECT_NEAR(m.phase(0).receiver.finalGripForce, 4.5, 1e-12);
  EXPECT_TRUE(m.success());
  EXPECT_NEAR(metric(m, "r2h.release_latency_s"), 0.3, 1e-9);
  EXPECT_NEAR(metric(m, "h2r.release_latency_s"), 0.4, 1e-9);
}

TEST(RunMetrics, SecondPhaseNeverReachedFailsTheRunWithTheFirstFailure) {
  RunMetrics m(TaskKind::H2RThenR2H);
  feed(
      m, 3.0, 1, [](double t, TelemetryRecord& r) { h2rShape(t, r, 0.5 * kWeight); }, h2rCue);
  EXPECT_FALSE(m.phase(1).started);
  EXPECT_EQ(m.phase(1).failure, FailureKind::Timeout);
  EXPECT_EQ(m.failure(), FailureKind::PrematureRelease);
}

TEST(RunMetrics, TransitionsAreBoundedWithoutGrowing) {
  RunMetrics m(TaskKind::H2R);
  const std::size_t capacity = m.transitions().capacity();
  EXPECT_GE(capacity, RunMetrics::kMaxTransitions);
  for (int i = 0; i < 300; ++i) m.onEvent(transition(i * 0.01, 0, "H2R", 0, 1, "g"));
  EXPECT_EQ(m.transitions().size(), RunMetrics::kMaxTransitions);
  EXPECT_EQ(m.droppedTransitions(), 300 - static_cast<int>(RunMetrics::kMaxTransitions));
  EXPECT_EQ(m.transitions().capacity(), capacity);
  m.reset();
  EXPECT_TRUE(m.transitions().empty());
  EXPECT_EQ(m.droppedTransitions(), 0);
}

// A batch's statistics cannot overflow whatever a run reported (docs/safety.md): 1e300 and
// denormals give finite means and spreads; non-finite figures are left out.
TEST(BatchStatistics, SummariesOfHugeTinyAndNonFiniteFiguresStayFinite) {
  const auto runWith = [](double value) {
    RunResult run;
    run.metrics.push_back({"x", value});
    return run;
  };
  const std::vector<RunResult> huge{runWith(1e300), runWith(-1e300), runWith(1e300),
                                    runWith(std::numeric_limits<double>::infinity()),
                                    runWith(std::numeric_limits<double>::quiet_NaN())};
  const MetricSummary h = summarizeMetrics(huge).at(0);
  EXPECT_EQ(h.n, 3);
  EXPECT_NEAR(h.mean / 1e300, 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(std::isfinite(h.std));
  EXPECT_NEAR(h.std / 1e300, std::sqrt(4.0 / 3.0), 1e-9);
  EXPECT_TRUE(std::isfinite(h.ci95));
  const std::vector<RunResult> tiny{runWith(4.9e-324), runWith(0.0), runWith(9.9e-324)};
  const MetricSummary t = summarizeMetrics(tiny).at(0);
  EXPECT_TRUE(std::isfinite(t.mean));
  EXPECT_TRUE(std::isfinite(t.std));
  EXPECT_GE(t.mean, 0.0);
}

}  // namespace
}  // namespace handover::app
