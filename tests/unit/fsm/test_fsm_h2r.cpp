// H2R state machine (paper §3.1): the full sequence Init → Grasp → MoveBack → Holding with the
// directives of each state, the guard labels and values of each transition, and the move-back
// motion's id handling.
#include <gtest/gtest.h>

#include <limits>

#include "fsm_test_support.hpp"

namespace handover::core::fsm {
namespace {

using testing::Driver;
using testing::labelIs;

TEST(H2rFsm, FullSequenceWithDirectivesAndEvents) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);

  // Init: gripper open, arm follows the servo.
  d.in.servoErrorNorm = 0.01;
  FsmOutput out = d.tick();
  EXPECT_EQ(fsm.state(), H2rState::Init);
  EXPECT_EQ(out.grip.mode, GripMode::Open);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Servo);
  EXPECT_TRUE(out.servoEnabled);
  EXPECT_FALSE(out.transition);

  // Small error but the Eq. 5 trajectory still running: stay.
  d.in.servoErrorNorm = 0.001;
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), H2rState::Init);
  // Trajectory ended but ‖e‖ ≥ ε_v: stay.
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.0025;
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), H2rState::Init);
  EXPECT_TRUE(d.events.empty());

  // Grasp reached.
  d.in.servoErrorNorm = 0.0015;
  out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Init", "Grasp", "grasp reached"));
  EXPECT_STREQ(out.transition->machine, "H2R");
  EXPECT_DOUBLE_EQ(out.transition->value("|e|"), 0.0015);
  EXPECT_DOUBLE_EQ(out.transition->value("eps_v"), 0.002);
  EXPECT_NEAR(out.transition->time, d.now() - testing::kPeriod, 1e-12);
  EXPECT_EQ(out.transition->fromState, static_cast<std::uint8_t>(H2rState::Init));
  EXPECT_EQ(out.transition->toState, static_cast<std::uint8_t>(H2rState::Grasp));
  // The new state's directive applies on the transition tick: close at the minimum force with the
  // servo still on.
  EXPECT_EQ(out.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, 0.5);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Servo);
  EXPECT_TRUE(out.servoEnabled);

  // One finger, or both below the contact force r_c·f_n,min = 0.4 N: keep closing.
  d.in.contacts = 1;
  d.in.gripForce = 0.8;
  d.tickFor(0.05);
  d.in.contacts = 2;
  d.in.gripForce = 0.38;
  d.tickFor(0.05);
  EXPECT_EQ(fsm.state(), H2rState::Grasp);

  // Contact at the contact force, held for contactConfirmTime (a single noisy sample over it is no
  // contact): servo off, SA dynamic, move back. A grip settled under the commanded f_n,min (0.5 N)
  // fires it: the guard never compares the measurement with the very value the state commands.
  d.in.gripForce = 0.47;
  d.in.slipVelocity = 0.3;  // the human still moves the object
  int confirming = 0;
  do {
    out = d.tick();
    ++confirming;
  } while (!out.transition && confirming < 100);
  ASSERT_TRUE(out.transition);
  EXPECT_NEAR(confirming * 0.002, 0.03, 0.0021);
  EXPECT_TRUE(labelIs(*out.transition, "Grasp", "MoveBack", "contact at min grip force"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_n"), 0.47);
  EXPECT_DOUBLE_EQ(out.transition->value("r_c*f_n,min"), 0.4);
  EXPECT_DOUBLE_EQ(out.transition->value("contacts"), 2.0);
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_FALSE(out.servoEnabled);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::MoveBack);
  EXPECT_NE(out.arm.motionId, 0u);
  EXPECT_FALSE(out.arm.returnToStart);
  EXPECT_DOUBLE_EQ(out.arm.duration, 0.1);
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(-0.005, 0.0, 0.0)));  // 5 mm
  const std::uint32_t moveId = out.arm.motionId;

  // The same motion is repeated until the arm reports it done; the load is still moving.
  const double moveBackStart = d.now();
  for (int i = 0; i < 40; ++i) {
    out = d.tick();
    ASSERT_EQ(fsm.state(), H2rState::MoveBack);
    EXPECT_EQ(out.arm.motionId, moveId);
  }
  EXPECT_EQ(d.arm.started(), 1);
  // Past the motion's end (0.1 s) the load still slips: not stable yet.
  d.tickFor(0.15);
  EXPECT_EQ(fsm.state(), H2rState::MoveBack);
  EXPECT_EQ(d.arm.completed(), moveId);
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);  // done: the arm rests

  // The giver lets go, the load settles: Holding after settleTime of |ω| < ψ_ω.
  d.in.slipVelocity = 0.01;
  const double quietFrom = d.now();
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == H2rState::Holding; }, 200));
  const TransitionEvent& holding = d.events.back();
  EXPECT_TRUE(labelIs(holding, "MoveBack", "Holding", "move back done, load stable"));
  EXPECT_NEAR(holding.time - quietFrom, 0.1 - testing::kPeriod, 1e-9);
  EXPECT_GT(holding.time - moveBackStart, 0.1);
  EXPECT_DOUBLE_EQ(holding.value("omega"), 0.01);
  EXPECT_TRUE(fsm.finished());
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);

  // Holding is the end: nothing leaves it.
  d.in.slipVelocity = 1.0;
  d.in.pullForce = 5.0;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), H2rState::Holding);
  EXPECT_EQ(d.events.size(), 3u);
}

TEST(H2rFsm, HoldingNeedsTheMoveBackDoneEvenWithAStableLoad) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::MoveBack));
  d.in.slipVelocity = 0.0;
  d.tickFor(0.08);  // stable all along, motion (0.1 s) not over
  EXPECT_EQ(fsm.state(), H2rState::MoveBack);
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == H2rState::Holding; }, 50));
}

// k_cue (ours): the MoveBack's SA keeps at least k_cue·f_nLS of the load felt when the cue
// began; a later f_nLS does not move it; it outlives Holding until the carried load −f_z^w has
// risen by Δ_h (0.3 N) over the most it was while the MoveBack moved, for the contact confirm
// time (30 ms) — one noisy sample over it is not the hand-off — and T_h (0.5 s) more have passed.
// k_cue = 0 is the paper's SA.
TEST(H2rFsm, TheCueFloorLastsThroughTheGiversHandOff) {
  ControlParameters parameters;
  parameters.cueLoadFactor = 2.5;
  parameters.moveBackDuration = 0.3;  // a move long enough to change the load during it
  parameters.cueWaitTime = 3.0;       // the time-out is the next test's
  H2rFsm fsm(parameters);
  Driver<H2rFsm> d(fsm);
  d.in.minGripForce = 1.6;    // f_nLS of the shared load when the MoveBack begins
  d.in.verticalForce = -0.2;  // the robot carries 0.2 N of it
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::MoveBack));
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 2.5 * 1.6);
  d.in.minGripForce = 5.0;    // the load grows, the floor stays
  d.in.verticalForce = -0.6;  // the move's own couple: not the hand-off, and the new base
  d.tickFor(0.1);
  ASSERT_EQ(fsm.state(), H2rState::MoveBack);
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 4.0);
  d.in.verticalForce = -0.4;

  // "Load stable" (|ω| < ψ_ω) while the giver still holds: Holding, and the floor stays.
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == H2rState::Holding; }, 1000));
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 4.0);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);

  // Noise: 20 ms over Δ_h (10 ticks < 15) is not the hand-off — nor is a rise of 0.29 N.
  d.in.verticalForce = -1.0;
  d.tickFor(0.02);
  d.in.verticalForce = -0.89;
  d.tickFor(0.6);
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 4.0);

  // The giver lets go: −f_z^w rises by 2 N. Felt after 30 ms, the floor lasts 0.5 s more.
  d.in.verticalForce = -2.2;
  d.tickFor(0.03 + 0.49);
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 4.0);
  d.tickFor(0.02);
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 0.0);
  d.in.verticalForce = -0.2;  // once over, it stays over
  d.tickFor(0.1);
  d.in.verticalForce = -2.2;
  d.tickFor(0.1);
  EXPECT_DOUBLE_EQ(d.last.grip.floor, 0.0);

  H2rFsm paper;  // k_cue = 0
  Driver<H2rFsm> p(paper);
  p.in.minGripForce = 1.6;
  ASSERT_TRUE(testing::driveH2r(p, paper, H2rState::MoveBack));
  EXPECT_DOUBLE_EQ(p.last.grip.floor, 0.0);
}

// A giver who handed everything over before the cue (or never lets go): no rise, so the floor
// ends T_w after the cue; a floor that would not be finite is never set.
TEST(H2rFsm, TheCueFloorEndsAtTheWaitTimeWithoutAHandOff) {
  ControlParameters parameters;
  parameters.cueLoadFactor = 4.0;
  parameters.cueWaitTime = 0.8;
  H2rFsm fsm(parameters);
  Driver<H2rFsm> d(fsm);
  d.in.minGripForce = 1.0;
  d.in.verticalForce = -2.5;  // the robot already carries the whole weight
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::MoveBack));
  const double cue = d.now() - testing::kPeriod;
  ASSERT_TRUE(d.tickUntil([&] { return d.last.grip.floor == 0.0; }, 1000));
  EXPECT_NEAR(d.now() - testing::kPeriod - cue, 0.8, 2.5 * testing::kPeriod);
  EXPECT_EQ(fsm.state(), H2rState::Holding);

  H2rFsm unknown(parameters);
  Driver<H2rFsm> u(unknown);
  u.in.minGripForce = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(testing::driveH2r(u, unknown, H2rState::MoveBack));
  EXPECT_DOUBLE_EQ(u.last.grip.floor, 0.0);
}

TEST(H2rFsm, MoveBackWaitsForAUsableRetreatDirection) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);
  d.in.retreatDirection = Eigen::Vector3d::Zero();
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::MoveBack));
  d.tickFor(1.0);
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);
  EXPECT_EQ(fsm.state(), H2rState::MoveBack);  // never "done" without a motion
  d.in.retreatDirection = Eigen::Vector3d(0.0, -3.0, 0.0);
  const FsmOutput out = d.tick();
  EXPECT_EQ(out.arm.kind, ArmMotionKind::MoveBack);
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(0.0, -0.005, 0.0)));
}

TEST(H2rFsm, StaleMotionIdOfAnEarlierRunDoesNotCompleteTheNewMoveBack) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::Holding));
  const std::uint32_t firstId = d.arm.completed();
  fsm.reset();
  EXPECT_EQ(fsm.state(), H2rState::Init);
  ASSERT_TRUE(testing::driveH2r(d, fsm, H2rState::MoveBack));
  EXPECT_NE(d.last.arm.motionId, firstId);
  EXPECT_EQ(d.in.completedMotionId, firstId);
  d.tickFor(0.08);  // within the new motion's 0.1 s
  EXPECT_EQ(fsm.state(), H2rState::MoveBack);
}

TEST(H2rFsm, ParametersSwapAtTheNextTick) {
  H2rFsm fsm;
  Driver<H2rFsm> d(fsm);
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.003;
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), H2rState::Init);
  ControlParameters looser;
  looser.servoTolerance = 0.004;
  fsm.setParameters(looser);
  d.tick();
  EXPECT_EQ(fsm.state(), H2rState::Grasp);
  ASSERT_FALSE(d.events.empty());
  EXPECT_DOUBLE_EQ(d.events.back().value("eps_v"), 0.004);
}

}  // namespace
}  // namespace handover::core::fsm

namespace handover::core::fsm::detail {
namespace {

TEST(RelativeMotionTracker, NewIdsSkipTheArmsLastReportedId) {
  RelativeMotionTracker tracker;
  const Eigen::Vector3d d(0.01, 0.0, 0.0);
  // A fresh tracker while the arm still reports id 1 from another machine.
  ArmDirective a = tracker.drive(ArmMotionKind::Cue, d, 0.2, true, 1);
  EXPECT_EQ(a.motionId, 2u);
  tracker.observe(1);
  EXPECT_FALSE(tracker.done());
  tracker.observe(2);
  EXPECT_TRUE(tracker.done());
  EXPECT_EQ(tracker.drive(ArmMotionKind::Cue, d, 0.2, true, 2).kind, ArmMotionKind::Stop);
  tracker.clear();
  a = tracker.drive(ArmMotionKind::Cue, d, 0.2, true, 2);
  EXPECT_EQ(a.motionId, 3u);
  // An interrupted motion is issued again under a new id.
  tracker.interrupt();
  a = tracker.drive(ArmMotionKind::Cue, d, 0.2, true, 2);
  EXPECT_EQ(a.motionId, 4u);
  EXPECT_TRUE(a.returnToStart);
}

TEST(RelativeMotionTracker, ZeroMotionIsDoneAtOnceAndNonFiniteIsNotIssued) {
  RelativeMotionTracker tracker;
  EXPECT_EQ(tracker.drive(ArmMotionKind::Present, Eigen::Vector3d::Zero(), 1.0, false, 0).kind,
            ArmMotionKind::Stop);
  EXPECT_TRUE(tracker.done());
  tracker.clear();
  const Eigen::Vector3d bad(testing::kNaN, 0.0, 0.0);
  EXPECT_EQ(tracker.drive(ArmMotionKind::Present, bad, 1.0, false, 0).kind, ArmMotionKind::Stop);
  EXPECT_FALSE(tracker.done());
  EXPECT_FALSE(tracker.issued());
  EXPECT_EQ(tracker.driveAlong(ArmMotionKind::Cue, bad, 0.01, 0.2, true, 0).kind,
            ArmMotionKind::Stop);
  EXPECT_FALSE(tracker.issued());
}

}  // namespace
}  // namespace handover::core::fsm::detail
