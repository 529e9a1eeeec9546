// R2R receiver state machine (paper §3.3): servo, close, secure in SA and cue in Init; the
// giver's abort cue (Eq. 19) → Regrasp (controlled sliding while the arm slides 2.5 cm towards the
// CoG) → Init → cue again → the full load (Eq. 20) → End.
#include <gtest/gtest.h>

#include <cmath>

#include "fsm_test_support.hpp"

namespace handover::core::fsm {
namespace {

using testing::Driver;
using testing::labelIs;

// T_share: the receiver stays in SA after its grasp at least that long before it cues, however
// quiet the load (the load moves between the two grasps meanwhile).
TEST(R2rReceiverFsm, SecuringLastsAtLeastTheShareTime) {
  ControlParameters parameters;
  parameters.shareTime = 2.0;
  R2rReceiverFsm fsm(parameters);
  Driver<R2rReceiverFsm> d(fsm);
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.001;
  d.in.contacts = 2;
  d.in.gripForce = 0.5;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Securing; }, 100));
  const double securedAt = d.now();
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Cue; }, 2000));
  EXPECT_NEAR(d.now() - securedAt, 2.0, 0.01);
}

TEST(R2rReceiverFsm, InitServosClosesSecuresAndCues) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  FsmOutput out = d.tick();
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Servoing);
  EXPECT_EQ(out.grip.mode, GripMode::Open);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Servo);
  EXPECT_TRUE(out.servoEnabled);

  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.001;
  out = d.tick();
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Closing);
  EXPECT_EQ(out.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, 0.5);
  EXPECT_TRUE(out.servoEnabled);

  d.in.contacts = 2;
  d.in.gripForce = 0.5;
  out = d.tick();  // one sample is not yet a contact (contactConfirmTime)
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Closing);
  for (int i = 0; i < 30 && fsm.initPhase() == R2rReceiverInitPhase::Closing; ++i) out = d.tick();
  // Unloading first: with no load along y_pull it is over after T_settle.
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Unloading);
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_FALSE(out.servoEnabled);
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Securing; }, 60));
  out = d.last;
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_FALSE(out.servoEnabled);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Stop);

  d.in.slipVelocity = 0.2;  // not secure yet
  d.tickFor(0.3);
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Securing);
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Cue; }, 10100));
  out = d.tick();
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Cue);
  EXPECT_TRUE(out.arm.returnToStart);
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(-0.002, 0.0, 0.0)));  // backward
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  // The own cue pushes/pulls: neither Eq. 19 nor Eq. 20 is armed in Init.
  d.in.pullForce = -2.0;
  d.in.slipVelocity = 0.3;
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2rReceiverState::Init);
  EXPECT_TRUE(d.events.empty());
  d.in.pullForce = 0.0;
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rReceiverState::Wait; }, 200));
  EXPECT_TRUE(labelIs(d.events.back(), "Init", "Wait", "cue sent"));
  EXPECT_STREQ(d.events.back().machine, "R2R receiver");
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
}

TEST(R2rReceiverFsm, SuccessPathEndsOnTheFullLoad) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveReceiver(d, fsm, R2rReceiverState::Wait));
  // Small pulls and pushes without slip: wait.
  d.in.pullForce = -0.5;
  d.in.slipVelocity = 0.04;
  d.tickFor(0.3);
  EXPECT_EQ(fsm.state(), R2rReceiverState::Wait);
  // The giver's grip goes: the load slides into the receiver's fingers.
  d.in.pullForce = -0.2;
  d.in.slipVelocity = -0.08;
  const FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Wait", "End", "Eq. 20"));
  // −0.2 N measured from the baseline, which the −0.5 N push held 0.3 s moved to ≈ −0.23 N.
  EXPECT_NEAR(out.transition->value("f_pull,r"), -0.2 + 0.5 * (1.0 - std::exp(-0.3 / 0.5)), 0.01);
  EXPECT_DOUBLE_EQ(out.transition->value("omega_r"), -0.08);
  EXPECT_DOUBLE_EQ(out.transition->value("psi_omega"), 0.05);
  EXPECT_TRUE(fsm.finished());
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_EQ(fsm.regrasps(), 0);
}

TEST(R2rReceiverFsm, RegraspPathThenSuccess) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveReceiver(d, fsm, R2rReceiverState::Wait));
  // The giver's forward-and-back cue: a push with slip is Eq. 19, not Eq. 20.
  d.in.pullForce = -0.8;
  d.in.slipVelocity = 0.3;
  FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Wait", "Regrasp", "Eq. 19"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_pull,r"), -0.8);
  EXPECT_DOUBLE_EQ(out.transition->value("psi_p"), 0.6);
  EXPECT_EQ(fsm.regrasps(), 1);

  // Controlled sliding at the sliding force while the arm slides 2.5 cm towards the CoG.
  EXPECT_EQ(out.grip.mode, GripMode::ControlledSliding);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Regrasp);
  EXPECT_FALSE(out.arm.returnToStart);
  EXPECT_DOUBLE_EQ(out.arm.duration, 4.0);  // T_regrasp: the paper's 2.5 cm in ≈ 4 s
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(0.0, 0.0, 0.025)));
  d.in.pullForce = 0.0;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2rReceiverState::Regrasp);
  EXPECT_EQ(d.last.grip.mode, GripMode::ControlledSliding);
  EXPECT_EQ(d.last.arm.motionId, out.arm.motionId);

  // Motion done → Init (Securing: SA), then the cue again and Wait.
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rReceiverState::Init; }, 1800));
  EXPECT_TRUE(labelIs(d.events.back(), "Regrasp", "Init", "regrasp done"));
  EXPECT_DOUBLE_EQ(d.events.back().value("distance"), 0.025);
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Unloading);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_FALSE(d.last.servoEnabled);
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rReceiverState::Wait; }, 11000));
  EXPECT_EQ(d.arm.started(), 3);  // cue, regrasp, cue

  d.in.slipVelocity = 0.1;
  d.tick();
  EXPECT_EQ(fsm.state(), R2rReceiverState::End);
  std::vector<std::string> guards;
  for (const TransitionEvent& e : d.events) guards.emplace_back(e.guard);
  EXPECT_EQ(guards,
            (std::vector<std::string>{"cue sent", "Eq. 19", "regrasp done", "cue sent", "Eq. 20"}));
}

TEST(R2rReceiverFsm, RegraspWaitsForAUsableDirection) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  d.in.regraspDirection = Eigen::Vector3d(testing::kNaN, 0.0, 0.0);
  ASSERT_TRUE(testing::driveReceiver(d, fsm, R2rReceiverState::Regrasp));
  d.tickFor(2.0);
  EXPECT_EQ(fsm.state(), R2rReceiverState::Regrasp);
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);
  EXPECT_EQ(d.last.grip.mode, GripMode::ControlledSliding);
}

TEST(R2rReceiverFsm, RegraspDistanceComesFromTheParameters) {
  ControlParameters p;
  p.regraspDistance = 0.04;
  R2rReceiverFsm fsm(p);
  Driver<R2rReceiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveReceiver(d, fsm, R2rReceiverState::Regrasp));
  EXPECT_TRUE(d.last.arm.displacement.isApprox(Eigen::Vector3d(0.0, 0.0, 0.04)));
}

// After a regrasp the slide leaves a push of about μ·f_n between the grasps: the receiver follows
// it with its arm (velocity −k_u·f_pull along the retreat direction, at most 5 mm/s) until it is
// under ψ_p/2 for T_settle, then secures; a preload that does not go away ends at T_unload.
TEST(R2rReceiverFsm, UnloadingFollowsThePreloadUntilItIsGone) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  d.in.retreatDirection = Eigen::Vector3d(-1.0, 0.0, 0.0);
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.001;
  d.in.contacts = 2;
  d.in.gripForce = 0.6;
  d.in.pullForce = -1.1;  // pushed into the gripper
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Unloading; }, 50));
  FsmOutput out = d.tick();
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Comply);
  // Pushed in → away from the partner (along the retreat direction) at k_u·1.1 N.
  EXPECT_TRUE(out.arm.velocity.isApprox(Eigen::Vector3d(-3e-4 * 1.1, 0.0, 0.0)));
  d.in.pullForce = 0.8;  // pulled out → towards the partner
  out = d.tick();
  EXPECT_TRUE(out.arm.velocity.isApprox(Eigen::Vector3d(3e-4 * 0.8, 0.0, 0.0)));
  d.in.pullForce = 0.25;  // under ψ_p/2 …
  d.tickFor(0.05);
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Unloading);  // … not yet for T_settle
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Securing; }, 40));
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);

  // A preload that stays: Securing after T_unload (5 s) all the same.
  R2rReceiverFsm stuck;
  Driver<R2rReceiverFsm> e(stuck);
  e.in = d.in;
  e.in.pullForce = -2.0;
  ASSERT_TRUE(
      e.tickUntil([&] { return stuck.initPhase() == R2rReceiverInitPhase::Unloading; }, 50));
  const double start = e.now();
  ASSERT_TRUE(
      e.tickUntil([&] { return stuck.initPhase() == R2rReceiverInitPhase::Securing; }, 3000));
  EXPECT_NEAR(e.now() - start, 5.0, 0.01);
}

// Eqs. 19 and 20 compare f_pull,r measured from a baseline (T_b = 0.5 s) that starts at the load
// when Wait is entered: a preload left by the cue is not the giver's abort cue, a push on top of
// it is; with T_b = 0 the guard is the paper's absolute one.
TEST(R2rReceiverFsm, AbortCueIsAPushOnTopOfThePreload) {
  R2rReceiverFsm fsm;
  Driver<R2rReceiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveReceiver(d, fsm, R2rReceiverState::Init));
  d.in.servoTrajectoryEnded = true;
  d.in.servoErrorNorm = 0.001;
  d.in.contacts = 2;
  d.in.gripForce = 0.6;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Cue; }, 11000));
  d.in.pullForce = -1.0;  // the cue's return leaves a push
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rReceiverState::Wait; }, 300));
  d.tickFor(1.0);
  EXPECT_EQ(fsm.state(), R2rReceiverState::Wait);
  // The giver's forward-and-back cue: 0.7 N more push.
  d.in.pullForce = -1.7;
  const FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Wait", "Regrasp", "Eq. 19"));
  EXPECT_NEAR(out.transition->value("f_pull,r"), -0.7, 1e-6);

  ControlParameters absolute;
  absolute.cueBaselineTime = 0.0;
  R2rReceiverFsm paper(absolute);
  Driver<R2rReceiverFsm> e(paper);
  ASSERT_TRUE(testing::driveReceiver(e, paper, R2rReceiverState::Wait));
  e.in.pullForce = -1.0;  // the same preload is the abort cue for the absolute guard
  e.tick();
  EXPECT_EQ(paper.state(), R2rReceiverState::Regrasp);
}

}  // namespace
}  // namespace handover::core::fsm
