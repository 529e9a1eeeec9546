// R2H state machine (paper §3.2): pivot then weigh in Init, disturbances and pulls in Wait that
// must not release, sharing (Eq. 14) and withdrawal (Eq. 15), release on either part of Eq. 16
// (checked only in Sharing), and End once the grip is released.
#include <gtest/gtest.h>

#include "fsm_test_support.hpp"

namespace handover::core::fsm {
namespace {

using testing::Driver;
using testing::labelIs;

// The paper's Eq. 16 on its own: no onset time for the partner's taking action (ours).
ControlParameters paperEq16() {
  ControlParameters parameters;
  parameters.releaseOnsetTime = 0.0;
  return parameters;
}

TEST(R2hFsm, InitPivotsThenWeighsInDynamicSaAndCapturesTheWeight) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  d.in.contacts = 2;
  d.in.gripForce = 4.0;
  d.in.verticalForce = -1.9;
  d.in.slipVelocity = 0.4;  // the object rotates to vertical

  FsmOutput out = d.tick();
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Pivoting);
  EXPECT_EQ(out.grip.mode, GripMode::Pivoting);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Stop);
  EXPECT_TRUE(std::isnan(fsm.initialVerticalForce()));
  d.tickFor(1.5);  // still rotating: keep pivoting past the minimum duration
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Pivoting);

  d.in.slipVelocity = 0.0;  // vertical now
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2hInitPhase::Weighing; }, 100));
  EXPECT_EQ(fsm.state(), R2hState::Init);
  // Weighing: the mean of a noisy f_z^w over the settle window.
  int k = 0;
  ASSERT_TRUE(d.tickUntil(
      [&] {
        d.in.verticalForce = (++k % 2 == 0) ? -1.9 : -2.1;
        return fsm.state() == R2hState::Wait;
      },
      200));
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_NEAR(fsm.initialVerticalForce(), -2.0, 0.01);
  ASSERT_EQ(d.events.size(), 1u);
  EXPECT_TRUE(labelIs(d.events[0], "Init", "Wait", "weight acquired"));
  EXPECT_DOUBLE_EQ(d.events[0].value("f_z,i^w"), fsm.initialVerticalForce());
}

TEST(R2hFsm, PivotingLastsAtLeastItsMinimumDuration) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  d.in.contacts = 2;
  d.in.verticalForce = -2.0;
  d.tickFor(0.9);
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Pivoting);
  d.tickFor(0.12);
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Weighing);
}

TEST(R2hFsm, InitWithoutAWeightAboveTheNoiseNeverWaits) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  d.in.contacts = 2;
  d.in.verticalForce = -0.15;  // below the 0.2 N force noise
  d.tickFor(3.0);
  EXPECT_EQ(fsm.state(), R2hState::Init);
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Weighing);
  d.in.contacts = 1;  // and one finger only: not even stable
  d.in.verticalForce = -2.0;
  d.tickFor(1.0);
  EXPECT_EQ(fsm.state(), R2hState::Init);
  EXPECT_TRUE(d.events.empty());
}

// What the task reports when Init never settles: the longest Init phase and which one it was,
// and how often a weighing had to start again.
TEST(R2hFsm, KeepsTheLongestInitPhaseAndTheWeighingRestarts) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  d.in.contacts = 2;
  d.in.verticalForce = -2.0;
  d.in.slipVelocity = 0.2;  // never quiet: pivoting never ends
  d.tickFor(2.0);
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Pivoting);
  EXPECT_NEAR(fsm.longestInitPhaseTime(), 2.0, 0.003);
  EXPECT_TRUE(fsm.longestInitPhaseWasPivoting());
  d.in.slipVelocity = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2hInitPhase::Weighing; }, 100));
  d.tickFor(0.05);
  d.in.slipVelocity = 0.2;  // the weighing restarts, twice
  d.tick();
  d.in.slipVelocity = 0.0;
  d.tickFor(0.05);
  d.in.slipVelocity = 0.2;
  d.tick();
  EXPECT_EQ(fsm.weighingRestarts(), 2);
  EXPECT_TRUE(fsm.longestInitPhaseWasPivoting());  // the 2 s of pivoting stay the longest
  EXPECT_GT(fsm.longestInitPhaseTime(), 2.0);
  fsm.reset();
  EXPECT_EQ(fsm.longestInitPhaseTime(), 0.0);
  EXPECT_EQ(fsm.weighingRestarts(), 0);
}

TEST(R2hFsm, DisturbancesAndPullsWithoutSharingNeverRelease) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Wait));
  const std::size_t before = d.events.size();
  // A strong pull out of the gripper while the robot still carries the weight.
  d.in.pullForce = 5.0;
  d.tickFor(1.0);
  // Pushes, a heavier object (pressed down), a partial lift below ν_s.
  d.in.pullForce = -3.0;
  d.in.verticalForce = -3.5;
  d.tickFor(0.5);
  d.in.pullForce = 4.0;
  d.in.verticalForce = -1.05;  // 47 % shared: under ν_s = 0.5
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2hState::Wait);
  EXPECT_EQ(d.transitionsSince(before), 0);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
}

TEST(R2hFsm, SharingThenWithdrawalReturnsToWait) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Wait));
  const double fzi = fsm.initialVerticalForce();

  d.in.verticalForce = -0.9;
  FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Wait", "Sharing", "Eq. 14"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_z^w"), -0.9);
  EXPECT_DOUBLE_EQ(out.transition->value("f_z,i^w"), fzi);
  EXPECT_DOUBLE_EQ(out.transition->value("nu_s*f_z,i^w"), 0.5 * fzi);
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceStatic);  // no vibration for the human

  // Inside the hysteresis band: stay in Sharing.
  d.in.verticalForce = -1.5;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceStatic);

  // The human lets the weight back: Eq. 15.
  d.in.verticalForce = -1.98;
  out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Sharing", "Wait", "Eq. 15"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_z^w"), -1.98);
  EXPECT_DOUBLE_EQ(out.transition->value("nu_w*f_z,i^w"), 0.98 * fzi);
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);

  // A pull now does not release; sharing again does.
  d.in.pullForce = 2.0;
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2hState::Wait);
  d.in.pullForce = 0.0;
  d.in.verticalForce = -0.5;
  d.tick();
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
}

TEST(R2hFsm, ReleaseOnThePullPartOfEq16ThenEnd) {
  R2hFsm fsm(paperEq16());
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.tickFor(0.5);        // T_arm: Eq. 16 is armed
  d.in.pullForce = 0.6;  // at ψ_p: not yet
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.pullForce = 0.65;
  FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Sharing", "Release", "Eq. 16"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_pull"), 0.65);
  EXPECT_DOUBLE_EQ(out.transition->value("f_z^w"), -0.8);
  EXPECT_EQ(out.grip.mode, GripMode::Open);

  // Still gripping: Release until the grip is gone.
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), R2hState::Release);
  EXPECT_EQ(d.last.grip.mode, GripMode::Open);
  d.in.gripForceReference = 0.0;
  d.in.gripForce = 0.4;  // the fingers still open
  out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Release", "End", "grip released"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_n,ref"), 0.0);
  EXPECT_TRUE(fsm.finished());
  EXPECT_EQ(out.grip.mode, GripMode::Open);
}

TEST(R2hFsm, ReleaseOnTheLiftPartOfEq16) {
  R2hFsm fsm(paperEq16());
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.tickFor(0.5);            // T_arm: Eq. 16 is armed
  d.in.verticalForce = 0.9;  // the human carries all and a bit: not over ψ_z
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.verticalForce = 1.2;
  const FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Sharing", "Release", "Eq. 16"));
  EXPECT_DOUBLE_EQ(out.transition->value("f_z^w"), 1.2);
  EXPECT_DOUBLE_EQ(out.transition->value("f_pull"), 0.0);
  // End once the measured force is below the contact threshold.
  d.in.gripForce = 0.01;
  d.tick();
  EXPECT_EQ(fsm.state(), R2hState::End);
}

TEST(R2hFsm, LiftFromWaitGoesThroughSharingFirst) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Wait));
  const std::size_t before = d.events.size();
  d.in.verticalForce = 1.5;  // fires Eq. 14, and Eq. 16 once it is armed in Sharing
  d.tick();
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  const double shared = d.now();
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2hState::Release; }, 300));
  EXPECT_NEAR(d.now() - shared, 0.5, 0.003);  // T_arm
  ASSERT_EQ(d.transitionsSince(before), 2);
  EXPECT_STREQ(d.events[before].guard, "Eq. 14");
  EXPECT_STREQ(d.events[before + 1].guard, "Eq. 16");
}

// Issue 12: a bump that lifts the object for up to 0.3 s (twice its weight) enters Sharing by
// Eq. 14 but is over before Eq. 16 is armed (T_arm = 0.5 s): back to Wait by Eq. 15, no release.
TEST(R2hFsm, ABriefLiftFromWaitNeverReleases) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Wait));
  d.in.verticalForce = -2.0 + 2.0 * 2.0;  // +2 N: twice the weight upwards
  d.in.pullForce = 1.5;
  d.tickFor(0.3);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.verticalForce = -2.0;
  d.in.pullForce = 0.0;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2hState::Wait);
  EXPECT_STREQ(d.events.back().guard, "Eq. 15");
}

// With T_cue,16 > 0 Eq. 16 must hold that long once armed: a 0.3 s bump while the partner shares
// does not release, a lift that lasts does, T_cue,16 after it began.
TEST(R2hFsm, ReleaseCueTimeRejectsABumpWhileSharing) {
  ControlParameters parameters = paperEq16();
  parameters.releaseCueTime = 0.35;
  R2hFsm fsm(parameters);
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.tickFor(1.0);
  d.in.verticalForce = 1.5;
  d.tickFor(0.3);
  d.in.verticalForce = -0.8;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.verticalForce = 1.5;
  const double lift = d.now();
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2hState::Release; }, 300));
  EXPECT_NEAR(d.now() - lift, 0.35, 0.003);
}

// Issue 12, bumps while sharing (defaults): Eq. 16 also needs the partner's taking action — the
// robot's load under ½·ν_s·|f_z,i^w| or f_pull over ψ_p/2 — to have lasted T_on = 0.35 s. A bump
// of another hand that lifts, pulls or does both for 0.3 s is over before; no release.
TEST(R2hFsm, OnsetTimeRejectsABumpWhileSharing) {
  struct Bump {
    double lift;  // N added to f_z^w
    double pull;  // N of f_pull
  };
  for (const Bump bump : {Bump{4.0, 0.0}, Bump{0.0, 4.0}, Bump{2.8, 2.8}}) {
    R2hFsm fsm;
    Driver<R2hFsm> d(fsm);
    ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
    d.in.verticalForce = -0.8;  // the partner carries 60 % of the 2 N
    d.tickFor(1.0);             // armed
    d.in.verticalForce = -0.8 + bump.lift;
    d.in.pullForce = bump.pull;
    d.tickFor(0.3);
    d.in.verticalForce = -0.8;
    d.in.pullForce = 0.0;
    d.tickFor(0.5);
    EXPECT_EQ(fsm.state(), R2hState::Sharing) << bump.lift << " " << bump.pull;
  }
}

// A partner who takes the weight (the robot's load under ½·ν_s·|f_z,i^w| = 0.5 N) and then pulls:
// the taking started long before Eq. 16 holds, so the release comes at the Eq. 16 crossing itself.
TEST(R2hFsm, OnsetTimeDoesNotDelayAPartnerWhoTakesTheWeightThenPulls) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.tickFor(1.0);
  d.in.verticalForce = -0.45;  // takes the weight: the action starts
  d.tickFor(0.2);
  d.in.verticalForce = -0.1;
  d.in.pullForce = 0.5;  // the pull builds, under ψ_p
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.pullForce = 0.65;
  const FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Sharing", "Release", "Eq. 16"));
}

// A sudden pull while the robot still carries 40 %: Eq. 16 holds at once, the release waits until
// the pull has lasted T_on from when it passed ψ_p/2. A dip of one sample (noise) freezes the time;
// a break longer than two guard-filter time constants (0.05 s) starts it again.
TEST(R2hFsm, OnsetTimeCountsASuddenPullFromItsStart) {
  auto releaseAfterPull = [](double breakDuration) {
    R2hFsm fsm;
    Driver<R2hFsm> d(fsm);
    EXPECT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
    d.in.verticalForce = -0.8;
    d.tickFor(1.0);
    d.in.pullForce = 0.4;  // over ψ_p/2
    d.tickFor(0.2);
    d.in.pullForce = 0.1;  // a dip or a break
    d.tickFor(breakDuration);
    d.in.pullForce = 1.0;
    const double pulled = d.now();
    EXPECT_TRUE(d.tickUntil([&] { return fsm.state() == R2hState::Release; }, 300));
    return d.now() - pulled;
  };
  EXPECT_NEAR(releaseAfterPull(0.002), 0.35 - 0.2, 0.003);  // one sample: the 0.2 s count
  EXPECT_NEAR(releaseAfterPull(0.1), 0.35, 0.003);          // a break: from the new start
}

TEST(R2hFsm, WithdrawalWinsOverAPullInSharing) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.in.verticalForce = -2.0;
  d.in.pullForce = 3.0;
  const FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_STREQ(out.transition->guard, "Eq. 15");
  EXPECT_EQ(fsm.state(), R2hState::Wait);
}

TEST(R2hFsm, UndefinedPullDirectionCountsAsNoPull) {
  R2hFsm fsm(paperEq16());
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Sharing));
  d.in.pullDefined = false;
  d.in.pullForce = 5.0;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  d.in.verticalForce = 1.1;  // the lift part still works
  d.tick();
  EXPECT_EQ(fsm.state(), R2hState::Release);
}

TEST(R2hFsm, ParameterSnapshotSwapChangesTheThreshold) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::Wait));
  d.in.verticalForce = -1.2;  // 40 % shared
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), R2hState::Wait);
  ControlParameters p;
  p.shareRatio = 0.7;
  fsm.setParameters(p);
  d.tick();
  EXPECT_EQ(fsm.state(), R2hState::Sharing);
  EXPECT_NEAR(d.events.back().value("nu_s*f_z,i^w"), 0.7 * fsm.initialVerticalForce(), 1e-12);
}

TEST(R2hFsm, ResetStartsOver) {
  R2hFsm fsm;
  Driver<R2hFsm> d(fsm);
  ASSERT_TRUE(testing::driveR2h(d, fsm, R2hState::End));
  fsm.reset();
  EXPECT_EQ(fsm.state(), R2hState::Init);
  EXPECT_EQ(fsm.initPhase(), R2hInitPhase::Pivoting);
  EXPECT_TRUE(std::isnan(fsm.initialVerticalForce()));
  d.in.gripForce = 4.0;
  d.in.gripForceReference = 4.0;
  EXPECT_EQ(d.tick().grip.mode, GripMode::Pivoting);
}

}  // namespace
}  // namespace handover::core::fsm
