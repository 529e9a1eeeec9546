// R2R giver state machine (paper §3.3, docs/method.md §9.3): settle and present in Init, SA in
// Wait, the pull cue (Eq. 17) records f_n,i, the release ramp with the virtual sliding angle ϑ_g
// (Eq. 18): abort, back to f_n,i with the cue, then SA again on the first attempt, a successful
// release from where SA has the grip on the second; and the precedence of "grip released".
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "fsm_test_support.hpp"

namespace handover::core::fsm {
namespace {

using testing::Driver;
using testing::labelIs;

TEST(R2rGiverFsm, InitSettlesThenPresents) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  d.idealGripper = true;
  d.minGrip = 3.0;
  d.in.contacts = 2;
  d.in.presentDisplacement = Eigen::Vector3d(0.0, 0.15, 0.05);

  FsmOutput out = d.tick();
  EXPECT_EQ(out.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_EQ(fsm.initPhase(), R2rGiverInitPhase::Settling);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Stop);
  ASSERT_TRUE(d.tickUntil([&] { return fsm.initPhase() == R2rGiverInitPhase::Presenting; }, 100));
  EXPECT_TRUE(std::isnan(fsm.initialGripForce()));  // f_n,i: only when Release is entered
  out = d.tick();
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Present);
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(0.0, 0.15, 0.05)));
  EXPECT_DOUBLE_EQ(out.arm.duration, 1.0);
  EXPECT_NE(out.arm.motionId, 0u);
  // A pull while presenting is not the cue yet.
  d.in.pullForce = 2.0;
  d.tickFor(0.5);
  EXPECT_EQ(fsm.state(), R2rGiverState::Init);
  d.in.pullForce = 0.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rGiverState::Wait; }, 600));
  EXPECT_TRUE(labelIs(d.events.back(), "Init", "Wait", "presented"));
  EXPECT_DOUBLE_EQ(d.events.back().value("f_n"), 3.0);
  EXPECT_EQ(fsm.waitPhase(), R2rGiverWaitPhase::Ready);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
}

TEST(R2rGiverFsm, AbortsOnTheVirtualAngleReturnsToTheRecordedGripThenReleases) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  d.minGrip = 3.0;
  ASSERT_TRUE(testing::driveGiver(d, fsm, R2rGiverState::Wait));
  EXPECT_EQ(d.last.grip.mode,
            GripMode::SlippingAvoidanceDynamic);  // SA in Wait (docs/method.md §9.3)

  // Small pulls are not the cue.
  d.in.pullForce = 0.6;
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2rGiverState::Wait);
  d.in.pullForce = 0.0;
  d.tickFor(3.0);  // the baseline (T_b = 0.5 s) is back at 0

  // The receiver's cue: Eq. 17 → Release, f_n,i = the grip now, held while the cue returns.
  d.in.pullForce = 0.7;
  FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_TRUE(labelIs(*out.transition, "Wait", "Release", "Eq. 17"));
  EXPECT_NEAR(out.transition->value("f_pull,g"), 0.7, 1e-3);
  const double fni = fsm.initialGripForce();
  EXPECT_DOUBLE_EQ(fni, 3.0);
  EXPECT_DOUBLE_EQ(out.transition->value("f_n,i"), fni);
  EXPECT_EQ(fsm.releasePhase(), R2rGiverReleasePhase::CueEnding);
  EXPECT_EQ(out.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, fni);
  EXPECT_DOUBLE_EQ(fsm.virtualAngle(), 0.0);
  // While the cue's pull lasts neither the ramp nor ϑ_g starts, whatever ω_g says.
  d.in.pullForce = 1.5;
  d.in.virtualSlipVelocity = 1.0;
  d.tickFor(0.3);
  EXPECT_EQ(fsm.state(), R2rGiverState::Release);
  EXPECT_EQ(fsm.releasePhase(), R2rGiverReleasePhase::CueEnding);
  EXPECT_DOUBLE_EQ(fsm.virtualAngle(), 0.0);
  EXPECT_DOUBLE_EQ(d.gripper.forceReference(), fni);
  d.in.virtualSlipVelocity = 0.0;
  // The cue is over once f_pull,g − baseline has stayed under ψ_p for T_settle; then the ramp
  // starts from f_n,i (the ramp starts from at most f_n,i).
  d.in.pullForce = 0.1;
  ASSERT_TRUE(
      d.tickUntil([&] { return fsm.releasePhase() == R2rGiverReleasePhase::Ramping; }, 100));
  out = d.tick();
  EXPECT_EQ(out.grip.mode, GripMode::ReleaseRamp);
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, fni);

  // First attempt: the receiver grasps too far from the CoG; as the grip drops below 2 N the
  // virtual (κ·μ) observer sees slip at 0.1 rad/s.
  const double releaseStart = d.now();
  ASSERT_TRUE(d.tickUntil(
      [&] {
        d.in.virtualSlipVelocity = d.gripper.forceReference() < 2.0 ? 0.1 : 0.0;
        return fsm.state() != R2rGiverState::Release;
      },
      10000));
  const TransitionEvent abort = d.events.back();
  EXPECT_TRUE(labelIs(abort, "Release", "Wait", "Eq. 18"));
  EXPECT_GT(abort.value("theta_g"), 0.087);
  EXPECT_LT(abort.value("theta_g"), 0.087 + 0.1 * 0.002 + 1e-9);
  EXPECT_GT(abort.value("f_n"), 1.5);  // aborted with grip left
  // ~3.3 s of ramp to 2 N, then 0.87 s of virtual slip.
  EXPECT_NEAR(abort.time - releaseStart, 1.0 / 0.3 + 0.087 / 0.1, 0.02);
  EXPECT_EQ(fsm.aborts(), 1);
  EXPECT_EQ(fsm.waitPhase(), R2rGiverWaitPhase::AbortCue);

  // Back to f_n,i and the forward-and-back cue towards the receiver; the pulls the cue causes
  // are not taken as Eq. 17.
  out = d.last;
  EXPECT_EQ(out.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(out.grip.fixedForce, fni);
  EXPECT_EQ(out.arm.kind, ArmMotionKind::Cue);
  EXPECT_TRUE(out.arm.returnToStart);
  EXPECT_DOUBLE_EQ(out.arm.duration, 0.2);
  EXPECT_TRUE(out.arm.displacement.isApprox(Eigen::Vector3d(0.002, 0.0, 0.0)));  // −retreat
  d.in.virtualSlipVelocity = 0.0;
  d.in.pullForce = 1.5;
  d.tickFor(0.2);
  EXPECT_EQ(fsm.state(), R2rGiverState::Wait);
  d.in.pullForce = 0.0;
  EXPECT_DOUBLE_EQ(d.gripper.forceReference(), fni);  // back at f_n,i while the cue runs
  ASSERT_TRUE(d.tickUntil([&] { return fsm.waitPhase() == R2rGiverWaitPhase::Ready; }, 200));
  EXPECT_EQ(d.arm.started(), 2);  // present + cue

  // Then SA again: the grip follows the load while the receiver regrasps (here the receiver
  // carries more of it: f_nLS 1.2 N).
  d.minGrip = 1.2;
  d.tickFor(0.5);
  EXPECT_EQ(d.last.grip.mode, GripMode::SlippingAvoidanceDynamic);
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Stop);
  EXPECT_NEAR(d.gripper.forceReference(), 1.2, 0.1);

  // The receiver regrasped and cues again: second release from where SA has the grip (f_n,i is
  // recorded anew), no virtual slip, grip reaches 0.
  d.in.pullForce = 0.9;
  d.tick();
  ASSERT_EQ(fsm.state(), R2rGiverState::Release);
  EXPECT_DOUBLE_EQ(fsm.virtualAngle(), 0.0);  // reset on entering Release
  const double secondFni = fsm.initialGripForce();
  EXPECT_NEAR(secondFni, 1.2, 0.1);
  d.in.pullForce = 0.0;
  ASSERT_TRUE(
      d.tickUntil([&] { return fsm.releasePhase() == R2rGiverReleasePhase::Ramping; }, 100));
  d.in.virtualSlipVelocity = 0.005;  // a little, far from ψ_ϑ over the ramp
  const double secondStart = d.now();
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() != R2rGiverState::Release; }, 20000));
  const TransitionEvent end = d.events.back();
  EXPECT_TRUE(labelIs(end, "Release", "End", "grip released"));
  // From f_n,i at 0.3 N/s until the measured grip has been under the contact threshold for
  // contactConfirmTime (30 ms).
  EXPECT_NEAR(end.time - secondStart, (secondFni - 0.03) / 0.3 + 0.03, 0.01);
  EXPECT_LT(std::abs(end.value("theta_g")), 0.087);
  EXPECT_TRUE(fsm.finished());
  EXPECT_EQ(fsm.aborts(), 1);
  EXPECT_EQ(d.last.grip.mode, GripMode::Open);

  std::vector<std::string> guards;
  for (const TransitionEvent& e : d.events) guards.emplace_back(e.guard);
  EXPECT_EQ(guards,
            (std::vector<std::string>{"presented", "Eq. 17", "Eq. 18", "Eq. 17", "grip released"}));
}

TEST(R2rGiverFsm, GripReleasedWinsOverEq18OnTheSameTick) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveGiver(d, fsm, R2rGiverState::Release));
  d.idealGripper = false;
  d.in.gripForce = 1.0;
  d.in.gripForceReference = 0.8;
  d.tickFor(0.1);
  ASSERT_EQ(fsm.state(), R2rGiverState::Release);
  // The measured grip is gone (for contactConfirmTime, 30 ms) …
  d.in.gripForce = 0.02;
  d.tickFor(0.03 - 0.002);
  ASSERT_EQ(fsm.state(), R2rGiverState::Release);
  d.in.virtualSlipVelocity = 100.0;  // … and ϑ_g = 0.2 rad on the tick that confirms it
  const FsmOutput out = d.tick();
  ASSERT_TRUE(out.transition);
  EXPECT_STREQ(out.transition->guard, "grip released");
  EXPECT_EQ(fsm.state(), R2rGiverState::End);
}

// One tick on which both noisy fingers read under the contact threshold while the reference is
// still 1 N is not a released grip (the object would be let go with its share of the weight).
TEST(R2rGiverFsm, ASingleNoGripSampleDoesNotEndTheRelease) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveGiver(d, fsm, R2rGiverState::Release));
  d.idealGripper = false;
  d.in.gripForceReference = 1.0;
  d.in.gripForce = 1.0;
  d.tickFor(0.1);
  d.in.gripForce = 0.0;
  d.tick();
  d.tick();
  d.in.gripForce = 1.1;
  d.tickFor(0.1);
  EXPECT_EQ(fsm.state(), R2rGiverState::Release);
  d.in.gripForce = 0.0;  // gone for good
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rGiverState::End; }, 20));
  EXPECT_NEAR(d.events.back().time - (d.now() - 0.002), 0.0, 1e-9);
  EXPECT_STREQ(d.events.back().guard, "grip released");
}

TEST(R2rGiverFsm, VirtualAngleIntegratesOnlyInReleaseAndInBothDirections) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveGiver(d, fsm, R2rGiverState::Wait));
  d.in.virtualSlipVelocity = 1.0;  // in Wait: ignored
  d.tickFor(0.5);
  EXPECT_DOUBLE_EQ(fsm.virtualAngle(), 0.0);
  d.in.virtualSlipVelocity = -0.05;
  d.in.pullForce = 1.0;
  d.tick();
  ASSERT_EQ(fsm.state(), R2rGiverState::Release);
  d.in.pullForce = 0.0;
  ASSERT_TRUE(
      d.tickUntil([&] { return fsm.releasePhase() == R2rGiverReleasePhase::Ramping; }, 100));
  d.tickFor(1.0);
  EXPECT_NEAR(fsm.virtualAngle(), -0.05, 1e-9);
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rGiverState::Wait; }, 2000));
  EXPECT_LT(d.events.back().value("theta_g"), -0.087);  // |ϑ_g| (Eq. 18)
}

TEST(R2rGiverFsm, AbortCueIsIssuedAgainAfterAFaultStopsIt) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  ASSERT_TRUE(testing::driveGiver(d, fsm, R2rGiverState::Release));
  d.in.virtualSlipVelocity = 1.0;
  ASSERT_TRUE(d.tickUntil([&] { return fsm.state() == R2rGiverState::Wait; }, 200));
  d.in.virtualSlipVelocity = 0.0;
  d.tickFor(0.1);
  const std::uint32_t first = fsm.activeMotionId();
  d.in.valid = false;
  d.tickFor(0.05);
  EXPECT_EQ(d.arm.cancelled(), 1);
  d.in.valid = true;
  d.tick();
  EXPECT_NE(fsm.activeMotionId(), first);
  EXPECT_EQ(fsm.waitPhase(), R2rGiverWaitPhase::AbortCue);
  ASSERT_TRUE(d.tickUntil([&] { return fsm.waitPhase() == R2rGiverWaitPhase::Ready; }, 250));
}

// Eq. 17 compares f_pull,g measured from a baseline that follows the load with a lag T_b: a preload
// that builds over seconds (the receiver's regrasp slide) is not the cue; the receiver's cue, a
// fast pull on top of it, is. With T_b = 0 the guard is the paper's absolute one.
TEST(R2rGiverFsm, CueIsAFastPullOnTopOfASlowPreload) {
  R2rGiverFsm fsm;
  Driver<R2rGiverFsm> d(fsm);
  d.minGrip = 3.0;
  ASSERT_TRUE(testing::driveGiver(d, fsm, R2rGiverState::Wait));
  for (int i = 0; i < 2500; ++i) {  // 0 → 1.5 N over 5 s
    d.in.pullForce = 1.5 * i / 2500.0;
    d.tick();
  }
  d.tickFor(2.0);
  EXPECT_EQ(fsm.state(), R2rGiverState::Wait);
  d.in.pullForce = 1.5 + 0.7;
  d.tick();
  ASSERT_EQ(fsm.state(), R2rGiverState::Release);
  EXPECT_NEAR(d.events.back().value("f_pull,g"), 0.7, 0.01);

  ControlParameters absolute;
  absolute.cueBaselineTime = 0.0;
  R2rGiverFsm paper(absolute);
  Driver<R2rGiverFsm> e(paper);
  e.minGrip = 3.0;
  ASSERT_TRUE(testing::driveGiver(e, paper, R2rGiverState::Wait));
  for (int i = 0; i < 2500 && paper.state() == R2rGiverState::Wait; ++i) {
    e.in.pullForce = 1.5 * i / 2500.0;
    e.tick();
  }
  EXPECT_EQ(paper.state(), R2rGiverState::Release);  // the preload crossed ψ_p
  EXPECT_NEAR(e.events.back().value("f_pull,g"), 0.6, 0.01);
}

// The load abort (ours, docs/method.md §9.4, fsm.giver_load_abort_time T_κ): a release whose
// measured load is outside the contracted (κ·μ) LS while the grip is above f_n,min.
namespace load_abort {

ControlParameters withLoadAbort(double abortTime) {
  ControlParameters p;
  p.giverLoadAbortTime = abortTime;
  return p;
}

// Ramps the first release (from f_n,i = 3 N at 0.3 N/s) with ω_g = 0 (a load that is mostly a
// force gives Eq. 18 nothing) and the load outside the contracted LS while `outside` says so;
// returns at the first transition out of Release (or false after 15 s).
bool rampWithLoad(Driver<R2rGiverFsm>& d, R2rGiverFsm& fsm,
                  const std::function<bool(double reference)>& outside) {
  d.minGrip = 3.0;
  if (!testing::driveGiver(d, fsm, R2rGiverState::Release)) return false;
  return d.tickUntil(
      [&] {
        d.in.virtualSlipVelocity = 0.0;
        d.in.insideContractedLimitSurface = !outside(d.gripper.forceReference());
        return fsm.state() != R2rGiverState::Release;
      },
      7500);
}

}  // namespace load_abort

TEST(R2rGiverFsm, ALoadOutsideTheContractedLsAboveTheLeastGripAbortsWithTheLoadAbortOn) {
  R2rGiverFsm fsm(load_abort::withLoadAbort(0.1));
  Driver<R2rGiverFsm> d(fsm);
  double outsideFrom = -1.0;
  ASSERT_TRUE(load_abort::rampWithLoad(d, fsm, [&](double reference) {
    const bool outside = reference < 2.0;  // the load leaves the κ·μ LS as the grip falls
    if (outside && outsideFrom < 0.0) outsideFrom = d.now();
    return outside;
  }));
  const TransitionEvent abort = d.events.back();
  EXPECT_TRUE(labelIs(abort, "Release", "Wait", "load outside kappa LS"));
  EXPECT_NEAR(abort.time - outsideFrom, 0.1, 0.005);  // after T_κ outside
  EXPECT_GT(abort.value("f_n"), 1.9);                 // aborted with grip left
  EXPECT_DOUBLE_EQ(abort.value("T_kappa"), 0.1);
  EXPECT_EQ(fsm.aborts(), 1);
  // As Eq. 18's abort: back to f_n,i with the giver's cue.
  EXPECT_EQ(fsm.waitPhase(), R2rGiverWaitPhase::AbortCue);
  EXPECT_EQ(d.last.grip.mode, GripMode::FixedForce);
  EXPECT_DOUBLE_EQ(d.last.grip.fixedForce, fsm.initialGripForce());
  EXPECT_EQ(d.last.arm.kind, ArmMotionKind::Cue);
}

TEST(R2rGiverFsm, ALoadInsideTheContractedLsIsReleasedWithTheLoadAbortOn) {
  R2rGiverFsm fsm(load_abort::withLoadAbort(0.1));
  Driver<R2rGiverFsm> d(fsm);
  // Outside only for less than T_κ at a time: no abort either.
  ASSERT_TRUE(load_abort::rampWithLoad(
      d, fsm, [&](double reference) { return reference < 2.0 && std::fmod(d.now(), 0.2) < 0.08; }));
  EXPECT_TRUE(labelIs(d.events.back(), "Release", "End", "grip released"));
  EXPECT_EQ(fsm.aborts(), 0);
}

TEST(R2rGiverFsm, ALoadOutsideTheContractedLsOnlyBelowTheLeastGripIsReleased) {
  // f_n,min = 0.5 N: under it the grip is letting go anyway, whatever the load.
  R2rGiverFsm fsm(load_abort::withLoadAbort(0.1));
  Driver<R2rGiverFsm> d(fsm);
  ASSERT_TRUE(load_abort::rampWithLoad(d, fsm, [](double reference) { return reference <= 0.5; }));
  EXPECT_TRUE(labelIs(d.events.back(), "Release", "End", "grip released"));
  EXPECT_EQ(fsm.aborts(), 0);
}

TEST(R2rGiverFsm, TheLoadAbortIsOffByDefault) {
  R2rGiverFsm fsm;  // T_κ = 0: the paper's giver, Eq. 18 alone
  Driver<R2rGiverFsm> d(fsm);
  ASSERT_TRUE(load_abort::rampWithLoad(d, fsm, [](double) { return true; }));
  EXPECT_TRUE(labelIs(d.events.back(), "Release", "End", "grip released"));
  EXPECT_EQ(fsm.aborts(), 0);
}

}  // namespace
}  // namespace handover::core::fsm
