// Grip-force control of docs/method.md §3: SA static and dynamic (Eq. 12), bounds, anti-windup,
// pivoting (Eq. 13) at two loop rates, the release ramp, controlled sliding and the safe hold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/control/grip_controller.hpp"

namespace handover::core {
namespace {

GripControlInput estimates(double minGripForce, double slipVelocity = 0.0,
                           double freePivotForce = 0.0) {
  return {minGripForce, slipVelocity, freePivotForce, true};
}

// The same estimates of a grasp (both fingers on the object, the estimate trusted).
GripControlInput grasp(double minGripForce, double slipVelocity = 0.0) {
  GripControlInput input = estimates(minGripForce, slipVelocity);
  input.grasping = true;
  return input;
}

TEST(GripController, StaticSlippingAvoidanceFollowsMinimumGripForceWithinBounds) {
  GripController controller;
  const GripDirective sa{GripMode::SlippingAvoidanceStatic, 0.0};
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(3.2), 0.002).forceReference, 3.2);
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(7.9, 0.4), 0.002).forceReference, 7.9);
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(0.1), 0.002).forceReference, 0.5);  // lower
  const GripCommand high = controller.step(sa, estimates(25.0), 0.002);
  EXPECT_DOUBLE_EQ(high.forceReference, 20.0);  // upper bound
  EXPECT_TRUE(high.saturated);
  EXPECT_DOUBLE_EQ(high.dynamicForce, 0.0);
}

TEST(GripController, DynamicActionAddsForceWhileSlippingAndDecaysAfter) {
  GripController controller;
  const GripDirective sa{GripMode::SlippingAvoidanceDynamic, 0.0};
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(2.0, 0.0), 0.002).forceReference, 2.0);
  double peak = 0.0;
  for (int i = 0; i < 100; ++i) {  // 0.2 s of slip at 0.05 rad/s
    const GripCommand command = controller.step(sa, estimates(2.0, 0.05), 0.002);
    EXPECT_GT(command.forceReference, 2.0 + 13.0 * 0.05 - 1e-12);
    peak = std::max(peak, command.forceReference);
  }
  EXPECT_GT(peak, 2.0 + 13.0 * 0.05 + 0.1);  // the integrator has built up on top of K_p·ω
  // Slip stops: the proportional part vanishes at once, the leaky integrator decays with
  // time constant K_dc/K_i = 0.7 s.
  const double integratorAtStop = controller.integratorState();
  controller.step(sa, estimates(2.0, 0.0), 0.002);
  for (int i = 1; i < 350; ++i) controller.step(sa, estimates(2.0, 0.0), 0.002);
  EXPECT_NEAR(controller.integratorState(), integratorAtStop * std::exp(-0.7 / 0.7), 1e-3);
  for (int i = 0; i < 2500; ++i) controller.step(sa, estimates(2.0, 0.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 2.0, 0.01);
}

// k_cue's floor (ours): dynamic SA never commands less than the floor, adds its slip action on
// top of f_nLS as before when that is higher, and stays within the gripper's limit.
TEST(GripController, DynamicSlippingAvoidanceKeepsTheCueFloor) {
  GripController controller;
  GripDirective sa{GripMode::SlippingAvoidanceDynamic, 0.0};
  sa.floor = 6.0;
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(2.0, 0.0), 0.002).forceReference, 6.0);
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(7.0, 0.0), 0.002).forceReference, 7.0);
  const double withSlip = controller.step(sa, estimates(7.0, 0.1), 0.002).forceReference;
  EXPECT_GT(withSlip, 7.0 + 13.0 * 0.1 - 1e-12);
  sa.floor = 50.0;
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(2.0, 0.0), 0.002).forceReference, 20.0);
  sa.floor = std::numeric_limits<double>::quiet_NaN();  // a bad floor is no floor
  EXPECT_NEAR(controller.step(sa, estimates(2.0, 0.0), 0.002).forceReference, 2.0, 0.2);
  sa.floor = 0.0;  // off: the paper's SA
  GripController plain;
  EXPECT_DOUBLE_EQ(plain.step(sa, estimates(2.0, 0.0), 0.002).forceReference, 2.0);
}

// τ_relax (ours): SA dynamic rises with Eq. 12 at once and falls with the time constant; a Hold
// keeps the relaxation going from the held grip; off (0) it falls at once (the paper's SA).
TEST(GripController, DynamicSlippingAvoidanceFallsWithTheRelaxTime) {
  GripControllerParameters parameters;
  parameters.relaxTime = 0.1;
  GripController controller(parameters);
  const GripDirective sa{GripMode::SlippingAvoidanceDynamic, 0.0};
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(6.0, 0.0), 0.002).forceReference, 6.0);
  double reference = 0.0;
  for (int i = 0; i < 50; ++i)
    reference = controller.step(sa, estimates(3.0, 0.0), 0.002).forceReference;
  EXPECT_NEAR(reference, 3.0 + 3.0 * std::exp(-1.0), 1e-9);  // 0.1 s = one time constant
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(7.0, 0.0), 0.002).forceReference, 7.0);
  GripControlInput stale = estimates(3.0, 0.0);
  stale.valid = false;  // a fault: Hold keeps 7 N
  EXPECT_DOUBLE_EQ(controller.step(sa, stale, 0.002).forceReference, 7.0);
  EXPECT_NEAR(controller.step(sa, estimates(3.0, 0.0), 0.002).forceReference,
              3.0 + 4.0 * std::exp(-0.02), 1e-9);
  // From another mode SA starts where Eq. 12 is, as without τ_relax.
  controller.step(GripDirective{GripMode::FixedForce, 9.0}, estimates(3.0, 0.0), 0.002);
  EXPECT_DOUBLE_EQ(controller.step(sa, estimates(3.0, 0.0), 0.002).forceReference, 3.0);
  GripController paper;  // τ_relax = 0
  paper.step(sa, estimates(6.0, 0.0), 0.002);
  EXPECT_DOUBLE_EQ(paper.step(sa, estimates(3.0, 0.0), 0.002).forceReference, 3.0);
}

TEST(GripController, AntiWindupLetsTheForceLeaveSaturationPromptly) {
  GripController controller;
  const GripDirective sa{GripMode::SlippingAvoidanceDynamic, 0.0};
  for (int i = 0; i < 2500; ++i) {  // 5 s of slip at 0.5 rad/s: saturated
    const GripCommand command = controller.step(sa, estimates(5.0, 0.5), 0.002);
    EXPECT_LE(command.forceReference, 20.0);
  }
  EXPECT_GT(controller.step(sa, estimates(5.0, 0.5), 0.002).forceReference, 19.9);
  // The integrator stopped where the force saturated (20 − 5 − K_p·ω = 8.5 N) instead of winding
  // up to its dc value K_dc·ω = 17.5 N.
  EXPECT_GT(controller.integratorState(), 8.0);
  EXPECT_LT(controller.integratorState(), 8.6);
  int ticks = 0;
  while (controller.step(sa, estimates(5.0, 0.0), 0.002).forceReference >= 20.0 && ticks < 5000) {
    ++ticks;
  }
  EXPECT_LT(ticks * 0.002, 0.01);
}

TEST(GripController, PivotingReachesCoulombForceWithTheTimeConstantAtAnyRate) {
  for (const double rate : {500.0, 1000.0}) {
    GripController controller;
    controller.reset(8.0);
    const GripDirective pivot{GripMode::Pivoting, 0.0};
    const double target = 2.0;                                   // f_t/μ
    const double timeConstant = -0.002 / std::log(1.0 - 0.006);  // 0.3323 s
    const int ticks = static_cast<int>(std::lround(timeConstant * rate));
    for (int i = 0; i < ticks; ++i) controller.step(pivot, estimates(0.0, 0.0, target), 1.0 / rate);
    EXPECT_NEAR((controller.forceReference() - target) / (8.0 - target), std::exp(-1.0), 0.005)
        << rate;
    for (int i = 0; i < 10 * ticks; ++i)
      controller.step(pivot, estimates(0.0, 0.0, target), 1.0 / rate);
    EXPECT_NEAR(controller.forceReference(), target, 1e-3) << rate;
  }
  EXPECT_NEAR(pivotFilterCoefficient(0.006, 0.002), 0.006, 1e-15);
}

TEST(GripController, ReleaseRampFallsAtPointThreeNewtonsPerSecond) {
  GripController controller;
  controller.reset(1.0);
  const GripDirective release{GripMode::ReleaseRamp, 0.0};
  for (int i = 0; i < 500; ++i) controller.step(release, estimates(5.0, 1.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 0.7, 1e-9);
  for (int i = 0; i < 1000; ++i) controller.step(release, estimates(5.0, 1.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 0.1, 1e-9);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(controller.step(release, estimates(5.0, 1.0), 0.002).open);
  }
  EXPECT_DOUBLE_EQ(controller.forceReference(), 0.0);
}

// The R2R giver's ramp starts from f_n,i, the grip when Release was entered, even when a slip
// spike had just raised the reference (docs/method.md §9.3); a cap above the reference changes
// nothing.
TEST(GripController, ReleaseRampStartsFromAtMostTheGivenGrip) {
  GripController controller;
  controller.reset(20.0);
  controller.step({GripMode::ReleaseRamp, 2.5}, estimates(5.0, 1.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 2.5 - 0.3 * 0.002, 1e-12);
  for (int i = 0; i < 499; ++i)
    controller.step({GripMode::ReleaseRamp, 2.5}, estimates(5.0, 1.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 2.5 - 0.3, 1e-9);
  controller.step({GripMode::ReleaseRamp, 9.0}, estimates(5.0, 1.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 2.5 - 0.3 - 0.3 * 0.002, 1e-9);
}

TEST(GripController, InvalidOrNonFiniteEstimatesHoldTheGrip) {
  GripController controller;
  const GripDirective sa{GripMode::SlippingAvoidanceDynamic, 0.0};
  controller.step(sa, estimates(4.0, 0.0), 0.002);
  const double held = controller.forceReference();
  GripControlInput stale = estimates(0.0, 0.0);
  stale.valid = false;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const GripControlInput& bad : {stale, estimates(nan), estimates(1.0, nan),
                                      estimates(std::numeric_limits<double>::infinity())}) {
    const GripCommand command = controller.step(sa, bad, 0.002);
    EXPECT_EQ(command.mode, GripMode::Hold);
    EXPECT_DOUBLE_EQ(command.forceReference, held);
    EXPECT_FALSE(command.open);
  }
  EXPECT_EQ(controller.step(sa, estimates(4.0), nan).mode, GripMode::Hold);
  EXPECT_DOUBLE_EQ(controller.forceReference(), held);
}

// docs/safety.md: a hold keeps the object. With a trusted estimate of a grasp slip avoidance stays
// on — the reference rises with f_nLS (and the slip action) and falls back to the held reference,
// never under it; with an untrusted estimate it is frozen where it is.
TEST(GripController, HoldKeepsSlipAvoidanceOnAndNeverFallsBelowTheHeldReference) {
  GripController controller;
  const GripDirective sa{GripMode::SlippingAvoidanceDynamic, 0.0};
  const GripDirective hold{GripMode::Hold, 0.0};
  controller.step(sa, grasp(2.0), 0.002);
  ASSERT_DOUBLE_EQ(controller.forceReference(), 2.0);
  // The load grows while the operator holds: the reference follows it.
  EXPECT_DOUBLE_EQ(controller.step(hold, grasp(3.5), 0.002).forceReference, 3.5);
  EXPECT_DOUBLE_EQ(controller.step(hold, grasp(6.0), 0.002).forceReference, 6.0);
  // Slip adds its dynamic action as in SA dynamic.
  const GripCommand slipping = controller.step(hold, grasp(6.0, 0.1), 0.002);
  EXPECT_GT(slipping.forceReference, 6.0 + 13.0 * 0.1 - 1e-9);
  EXPECT_EQ(slipping.mode, GripMode::Hold);
  // The load falls again: down to the held reference, never below.
  for (int i = 0; i < 2000; ++i) controller.step(hold, grasp(1.0), 0.002);
  EXPECT_NEAR(controller.forceReference(), 2.0, 1e-9);
  // Beyond the gripper's limit it saturates.
  const GripCommand high = controller.step(hold, grasp(30.0), 0.002);
  EXPECT_DOUBLE_EQ(high.forceReference, 20.0);
  EXPECT_TRUE(high.saturated);
}

TEST(GripController, HoldFreezesTheReferenceWhenTheEstimateIsNotTrusted) {
  GripController controller;
  const GripDirective hold{GripMode::Hold, 0.0};
  controller.step({GripMode::SlippingAvoidanceDynamic, 0.0}, grasp(2.0), 0.002);
  controller.step(hold, grasp(5.0), 0.002);  // slip avoidance raised it during the hold
  ASSERT_DOUBLE_EQ(controller.forceReference(), 5.0);
  GripControlInput untrusted = grasp(9.0);
  untrusted.valid = false;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const GripControlInput& bad : {untrusted, grasp(nan), grasp(1.0, nan)}) {
    // frozen at 5 N whatever the untrusted or non-finite estimate says
    EXPECT_DOUBLE_EQ(controller.step(hold, bad, 0.002).forceReference, 5.0);
  }
  // Not a grasp (a finger off the object): no load to follow, the reference is kept.
  GripControlInput loose = estimates(8.0);
  loose.grasping = false;
  EXPECT_DOUBLE_EQ(controller.step(hold, loose, 0.002).forceReference, 5.0);
}

// A hold while the grip is let go (R2H Release, the R2R release ramp) does not grip again; a hold
// of nothing (the gripper open) does not close it.
TEST(GripController, HoldDuringAReleaseOrOfAnOpenGripperKeepsItSo) {
  GripController ramping;
  ramping.reset(4.0);
  ramping.step({GripMode::ReleaseRamp, 0.0}, grasp(3.0), 0.002);
  const double ramped = ramping.forceReference();
  EXPECT_DOUBLE_EQ(ramping.step({GripMode::Hold, 0.0}, grasp(6.0), 0.002).forceReference, ramped);
  GripController open;
  open.step({GripMode::Open, 0.0}, grasp(2.0), 0.002);
  EXPECT_DOUBLE_EQ(open.step({GripMode::Hold, 0.0}, grasp(2.0), 0.002).forceReference, 0.0);
  GripController fresh;  // never gripped
  EXPECT_DOUBLE_EQ(fresh.step({GripMode::Hold, 0.0}, grasp(2.0), 0.002).forceReference, 0.0);
  EXPECT_FALSE(fresh.step({GripMode::Hold, 0.0}, grasp(2.0), 0.002).open);
}

// The closing (and the R2R giver's return to f_n,i) never lags the load of a grasp; a FixedForce
// of 0 (stop where it is) stays 0.
TEST(GripController, FixedForceNeverLagsTheLoadOfAGrasp) {
  GripController controller;
  const GripDirective close{GripMode::FixedForce, 0.5};
  EXPECT_DOUBLE_EQ(controller.step(close, estimates(3.0), 0.002).forceReference, 0.5);  // no grasp
  EXPECT_DOUBLE_EQ(controller.step(close, grasp(0.3), 0.002).forceReference, 0.5);
  EXPECT_DOUBLE_EQ(controller.step(close, grasp(3.0), 0.002).forceReference, 3.0);
  GripControlInput untrusted = grasp(3.0);
  untrusted.valid = false;
  EXPECT_DOUBLE_EQ(controller.step(close, untrusted, 0.002).forceReference, 0.5);
  EXPECT_DOUBLE_EQ(controller.step({GripMode::FixedForce, 0.0}, grasp(3.0), 0.002).forceReference,
                   0.0);
  // Slipping on purpose is not floored: pivoting and the regrasp slide stay below f_nLS.
  EXPECT_DOUBLE_EQ(
      controller.step({GripMode::ControlledSliding, 0.0}, grasp(3.0), 0.002).forceReference, 1.0);
  EXPECT_TRUE(gripModeSlipsOnPurpose(GripMode::Pivoting));
  EXPECT_TRUE(gripModeReleases(GripMode::ReleaseRamp));
  EXPECT_FALSE(gripModeReleases(GripMode::Hold));
}

TEST(GripController, SlidingFixedForceAndOpen) {
  GripController controller;
  controller.reset(6.0);
  EXPECT_DOUBLE_EQ(
      controller.step({GripMode::ControlledSliding, 0.0}, estimates(6.0), 0.002).forceReference,
      1.0);
  EXPECT_DOUBLE_EQ(
      controller.step({GripMode::FixedForce, 11.0}, estimates(6.0), 0.002).forceReference, 11.0);
  EXPECT_DOUBLE_EQ(controller.step({GripMode::Hold, 0.0}, estimates(0.0), 0.002).forceReference,
                   11.0);
  const GripCommand open = controller.step({GripMode::Open, 0.0}, estimates(6.0), 0.002);
  EXPECT_TRUE(open.open);
  EXPECT_DOUBLE_EQ(open.forceReference, 0.0);
  EXPECT_STREQ(gripModeName(GripMode::SlippingAvoidanceDynamic), "sa_dynamic");
}

}  // namespace
}  // namespace handover::core
