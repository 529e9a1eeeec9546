// R2R receiver state machine (paper §3.3): servo, close, secure in SA and cue in Init; the
// giver's abort cue (Eq. 19) → Regrasp (controlled sliding while the arm slides 2.5 cm towards the
// CoG) → Init → cue again → the full load (Eq. 20) → End.
#include <gtest/gtest.h>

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
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Securing);
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_FALSE(out.servoEnabled);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Stop);

  d.in.slipVelocity = 0.2;  // not secure yet
  d.tickFor(0.3);
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Securing);
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rReceiverInitPhase::Cue; }, 100));
  out = d.tick();
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Cue);
  EXPECT_TRUE(out.arm.returnToStart);
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(-0.01, 0.0, 0.0)));  // backward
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
  EXPECT_DOUBLE_EQ(out.transition->value("f_pull,r"), -0.2);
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
  EXPECT_EQ(fsm.initPhase(), R2rReceiverInitPhase::Securing);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_FALSE(d.last.servoEnabled);
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rReceiverState::Wait; }, 600));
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

}  // namespace
}  // namespace handover::core::fsm
