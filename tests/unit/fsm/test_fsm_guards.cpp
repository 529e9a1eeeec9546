// The guards of docs/method.md §5 at and around their thresholds (strict vs non-strict
// inequalities, the sign conventions of f_z^w and f_pull) and with NaN/∞ arguments, which must
// never fire.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/fsm/guards.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::core::fsm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const ControlParameters kP;  // Table 1 defaults

TEST(FsmGuards, Eq14LoadSharingStartsWhenTheRobotFeelsLessWeight) {
  // f_z,i^w = −2 N, ν_s = 0.5: threshold −1 N.
  EXPECT_FALSE(loadSharingStarted(-2.0, -2.0, 0.5));  // full weight on the robot
  EXPECT_FALSE(loadSharingStarted(-1.5, -2.0, 0.5));
  EXPECT_FALSE(loadSharingStarted(-1.0, -2.0, 0.5));  // strict
  EXPECT_TRUE(loadSharingStarted(-0.999, -2.0, 0.5));
  EXPECT_TRUE(loadSharingStarted(0.3, -2.0, 0.5));    // lifted
  EXPECT_FALSE(loadSharingStarted(-2.5, -2.0, 0.5));  // pushed down: more weight, not sharing
}

TEST(FsmGuards, Eq15LoadSharingWithdrawnWhenTheWeightComesBack) {
  // ν_w = 0.98: threshold −1.96 N.
  EXPECT_FALSE(loadSharingWithdrawn(-1.0, -2.0, 0.98));
  EXPECT_FALSE(loadSharingWithdrawn(-1.96, -2.0, 0.98));  // strict
  EXPECT_TRUE(loadSharingWithdrawn(-1.961, -2.0, 0.98));
  EXPECT_TRUE(loadSharingWithdrawn(-2.0, -2.0, 0.98));
}

TEST(FsmGuards, Eq14And15LeaveAHysteresisBand) {
  const double fzi = -2.0;
  for (double fz = -1.95; fz <= -1.01; fz += 0.01) {
    EXPECT_FALSE(loadSharingStarted(fz, fzi, kP.shareRatio)) << fz;
    EXPECT_FALSE(loadSharingWithdrawn(fz, fzi, kP.withdrawRatio)) << fz;
  }
}

TEST(FsmGuards, Eq16HasALiftPartAndAPullPart) {
  EXPECT_FALSE(releaseCueDetected(-0.5, 0.0, 1.0, 0.6));
  EXPECT_FALSE(releaseCueDetected(1.0, 0.0, 1.0, 0.6));    // strict ψ_z
  EXPECT_TRUE(releaseCueDetected(1.001, 0.0, 1.0, 0.6));   // lifted
  EXPECT_FALSE(releaseCueDetected(-0.5, 0.6, 1.0, 0.6));   // strict ψ_p
  EXPECT_TRUE(releaseCueDetected(-0.5, 0.601, 1.0, 0.6));  // pulled out
  EXPECT_FALSE(releaseCueDetected(-0.5, -3.0, 1.0, 0.6));  // a push is not a pull
  EXPECT_TRUE(releaseCueDetected(2.0, 2.0, 1.0, 0.6));
}

TEST(FsmGuards, Eq17GiverPullCue) {
  EXPECT_FALSE(giverPullCueDetected(0.6, 0.6));
  EXPECT_TRUE(giverPullCueDetected(0.61, 0.6));
  EXPECT_FALSE(giverPullCueDetected(-5.0, 0.6));
}

TEST(FsmGuards, Eq18VirtualSlipOnTheAbsoluteAngle) {
  EXPECT_FALSE(virtualSlipExceeded(0.087, 0.087));
  EXPECT_TRUE(virtualSlipExceeded(0.0871, 0.087));
  EXPECT_TRUE(virtualSlipExceeded(-0.0871, 0.087));
  EXPECT_FALSE(virtualSlipExceeded(-0.05, 0.087));
}

TEST(FsmGuards, Eq19ReceiverAbortCueIsAPush) {
  EXPECT_FALSE(receiverAbortCueDetected(-0.6, 0.6));  // strict
  EXPECT_TRUE(receiverAbortCueDetected(-0.61, 0.6));
  EXPECT_FALSE(receiverAbortCueDetected(2.0, 0.6));  // a pull is not the abort cue
}

TEST(FsmGuards, Eq20FullLoadNeedsSlipWithoutPush) {
  EXPECT_TRUE(fullLoadArrived(-0.6, 0.051, 0.6, 0.05));   // f_pull ≥ −ψ_p: boundary included
  EXPECT_FALSE(fullLoadArrived(-0.601, 0.2, 0.6, 0.05));  // that is Eq. 19
  EXPECT_FALSE(fullLoadArrived(0.0, 0.05, 0.6, 0.05));    // |ω| strict
  EXPECT_TRUE(fullLoadArrived(0.0, -0.051, 0.6, 0.05));
  EXPECT_FALSE(fullLoadArrived(0.0, 0.0, 0.6, 0.05));
  // Eqs. 19 and 20 never hold together.
  for (double pull = -1.0; pull <= 1.0; pull += 0.05) {
    EXPECT_FALSE(receiverAbortCueDetected(pull, 0.6) && fullLoadArrived(pull, 1.0, 0.6, 0.05));
  }
}

TEST(FsmGuards, GraspPoseReachedNeedsTheTrajectoryEndAndASmallError) {
  EXPECT_TRUE(graspPoseReached(true, 0.0019, 0.002));
  EXPECT_FALSE(graspPoseReached(true, 0.002, 0.002));  // strict
  EXPECT_FALSE(graspPoseReached(false, 0.0, 0.002));   // trajectory still running
}

TEST(FsmGuards, GraspContactNeedsBothFingersAtTheMinimumForce) {
  EXPECT_TRUE(graspContactEstablished(2, 0.5, 0.5));
  EXPECT_FALSE(graspContactEstablished(2, 0.49, 0.5));
  EXPECT_FALSE(graspContactEstablished(1, 3.0, 0.5));
}

TEST(FsmGuards, GripReleasedOnLowMeasuredForceOrZeroReference) {
  EXPECT_TRUE(gripReleased(0.02, 1.0, 0.03));
  EXPECT_FALSE(gripReleased(0.03, 1.0, 0.03));
  EXPECT_TRUE(gripReleased(0.2, 0.0, 0.03));
  EXPECT_FALSE(gripReleased(0.2, 0.001, 0.03));
}

TEST(FsmGuards, SlipQuietIsStrictlyBelowTheThreshold) {
  EXPECT_TRUE(slipQuiet(0.049, 0.05));
  EXPECT_TRUE(slipQuiet(-0.049, 0.05));
  EXPECT_FALSE(slipQuiet(0.05, 0.05));
}

TEST(FsmGuards, NonFiniteArgumentsNeverFire) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    // Values that would fire each guard, with one argument replaced by `bad`.
    EXPECT_FALSE(loadSharingStarted(bad, -2.0, 0.5));
    EXPECT_FALSE(loadSharingStarted(0.0, bad, 0.5));
    EXPECT_FALSE(loadSharingStarted(0.0, -2.0, bad));
    EXPECT_FALSE(loadSharingWithdrawn(bad, -2.0, 0.98));
    EXPECT_FALSE(loadSharingWithdrawn(-3.0, bad, 0.98));
    EXPECT_FALSE(loadSharingWithdrawn(-3.0, -2.0, bad));
    EXPECT_FALSE(releaseCueDetected(bad, 5.0, 1.0, 0.6));  // the pull part alone would fire
    EXPECT_FALSE(releaseCueDetected(5.0, bad, 1.0, 0.6));  // the lift part alone would fire
    EXPECT_FALSE(releaseCueDetected(5.0, 5.0, bad, 0.6));
    EXPECT_FALSE(releaseCueDetected(5.0, 5.0, 1.0, bad));
    EXPECT_FALSE(giverPullCueDetected(bad, 0.6));
    EXPECT_FALSE(giverPullCueDetected(5.0, bad));
    EXPECT_FALSE(virtualSlipExceeded(bad, 0.087));
    EXPECT_FALSE(virtualSlipExceeded(1.0, bad));
    EXPECT_FALSE(receiverAbortCueDetected(bad, 0.6));
    EXPECT_FALSE(receiverAbortCueDetected(-5.0, bad));
    EXPECT_FALSE(fullLoadArrived(bad, 1.0, 0.6, 0.05));
    EXPECT_FALSE(fullLoadArrived(0.0, bad, 0.6, 0.05));
    EXPECT_FALSE(fullLoadArrived(0.0, 1.0, bad, 0.05));
    EXPECT_FALSE(fullLoadArrived(0.0, 1.0, 0.6, bad));
    EXPECT_FALSE(graspPoseReached(true, bad, 0.002));
    EXPECT_FALSE(graspPoseReached(true, 0.0, bad));
    EXPECT_FALSE(graspContactEstablished(2, bad, 0.5));
    EXPECT_FALSE(graspContactEstablished(2, 3.0, bad));
    EXPECT_FALSE(gripReleased(bad, 0.0, 0.03));
    EXPECT_FALSE(gripReleased(0.0, bad, 0.03));
    EXPECT_FALSE(gripReleased(0.0, 0.0, bad));
    EXPECT_FALSE(slipQuiet(bad, 0.05));
    EXPECT_FALSE(slipQuiet(0.0, bad));
  }
}

TEST(FsmGuards, DefaultThresholdsAreTable1) {
  EXPECT_DOUBLE_EQ(kP.shareRatio, 0.5);
  EXPECT_DOUBLE_EQ(kP.withdrawRatio, 0.98);
  EXPECT_DOUBLE_EQ(kP.liftThreshold, 1.0);
  EXPECT_DOUBLE_EQ(kP.pullThreshold, 0.6);
  EXPECT_DOUBLE_EQ(kP.virtualAngleThreshold, 0.087);
  EXPECT_DOUBLE_EQ(kP.slipVelocityThreshold, 0.05);
  EXPECT_DOUBLE_EQ(kP.servoTolerance, 0.002);
  EXPECT_DOUBLE_EQ(kP.regraspDistance, 0.025);
}

}  // namespace
}  // namespace handover::core::fsm
