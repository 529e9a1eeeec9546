// A sample no sensor can produce is a fault, not data (docs/safety.md): the port checks of
// drivers/ports/sample_check against each device's range and clock, their messages, and every
// statistic of the estimators fed 1e300, ±∞, NaN and denormals — none overflows or stays poisoned.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/estimation/grasp_estimator.hpp"
#include "core/estimation/sensor_noise.hpp"
#include "core/estimation/slip_observer.hpp"
#include "core/fsm/fsm_support.hpp"
#include "drivers/ports/sample_check.hpp"

namespace handover {
namespace {

using drivers::SampleFaultKind;

constexpr double kHuge = 1e300;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenormal = 4.9e-324;

std::string text(const drivers::SampleFault& fault) {
  char line[160];
  drivers::formatSampleFault(fault, line, sizeof line);
  return line;
}

TEST(SampleChecks, FingertipForcesAndTorquesOutsideTheirRangeAreNamed) {
  const drivers::SampleLimits limits = drivers::sampleLimitsForGripper(80.0);
  EXPECT_DOUBLE_EQ(limits.fingertipForce, 200.0);
  EXPECT_DOUBLE_EQ(limits.fingertipTorque, 4.0);
  drivers::FingertipSample sample;
  sample.fingers[0].force = Eigen::Vector3d(0.3, -1.0, 5.0);
  EXPECT_TRUE(drivers::checkFingertipSample(sample, limits, 0.0).ok());
  sample.fingers[0].force.z() = kHuge;
  drivers::SampleFault fault = drivers::checkFingertipSample(sample, limits, 0.0);
  EXPECT_EQ(fault.kind, SampleFaultKind::FingertipForce);
  EXPECT_EQ(text(fault), "fingertip 0: f_z 1e+300 N outside ±200 N");
  sample.fingers[0].force.z() = 5.0;
  sample.fingers[1].torque.x() = -9.0;
  fault = drivers::checkFingertipSample(sample, limits, 0.0);
  EXPECT_EQ(fault.kind, SampleFaultKind::FingertipTorque);
  EXPECT_EQ(text(fault), "fingertip 1: tau_x -9 N*m outside ±4 N*m");
  // A non-finite value is the non-finite check's (its own hold), not this one's; a denormal is
  // a number like another.
  sample.fingers[1].torque.x() = kNaN;
  EXPECT_TRUE(drivers::checkFingertipSample(sample, limits, 0.0).ok());
  sample.fingers[1].torque.x() = kDenormal;
  EXPECT_TRUE(drivers::checkFingertipSample(sample, limits, 0.0).ok());
}

TEST(SampleChecks, AClockThatGoesBackIsAFault) {
  const drivers::SampleLimits limits;
  drivers::FingertipSample sample;
  sample.stamp = 4.99;
  const drivers::SampleFault fault = drivers::checkFingertipSample(sample, limits, 5.0);
  EXPECT_EQ(fault.kind, SampleFaultKind::FingertipClock);
  EXPECT_EQ(text(fault), "fingertips: stamp 4.99 s went back from 5 s");
  sample.stamp = 5.0;
  EXPECT_TRUE(drivers::checkFingertipSample(sample, limits, 5.0).ok());  // the same time again
  EXPECT_TRUE(drivers::checkFingertipSample(sample, limits,
                                            -std::numeric_limits<double>::infinity())
                  .ok());  // the first sample
  drivers::ArmState arm;
  arm.stamp = 1.0;
  EXPECT_EQ(drivers::checkArmState(arm, limits, 2.0).kind, SampleFaultKind::ArmClock);
  drivers::GripperState gripper;
  gripper.width = 0.05;
  gripper.stamp = 1.0;
  EXPECT_EQ(drivers::checkGripperState(gripper, limits, 2.0).kind, SampleFaultKind::GripperClock);
}

TEST(SampleChecks, GripperAndArmOutsideTheirModelsAreFaults) {
  const drivers::SampleLimits limits;
  drivers::GripperState gripper;  // WSG-50: 0.11 m, 80 N
  gripper.width = 0.05;
  gripper.measuredForce = 12.0;
  EXPECT_TRUE(drivers::checkGripperState(gripper, limits, 0.0).ok());
  gripper.width = 0.5;
  EXPECT_EQ(text(drivers::checkGripperState(gripper, limits, 0.0)),
            "gripper: width 0.5 m outside [-0.005, 0.115] m");
  gripper.width = kNaN;
  EXPECT_EQ(drivers::checkGripperState(gripper, limits, 0.0).kind, SampleFaultKind::GripperWidth);
  gripper.width = 0.05;
  gripper.measuredForce = -kHuge;
  EXPECT_EQ(drivers::checkGripperState(gripper, limits, 0.0).kind, SampleFaultKind::GripperForce);

  drivers::ArmState arm;
  arm.pose.translation() = Eigen::Vector3d(0.4, 1.1, 0.9);
  EXPECT_TRUE(drivers::checkArmState(arm, limits, 0.0).ok());
  arm.pose.translation().y() = kInf;
  EXPECT_EQ(text(drivers::checkArmState(arm, limits, 0.0)), "arm: y inf m outside ±3 m");
  arm.pose.translation().y() = 12.0;
  EXPECT_EQ(drivers::checkArmState(arm, limits, 0.0).kind, SampleFaultKind::ArmPosition);
  arm.pose.translation().y() = 1.1;
  arm.pose.linear() = 2.0 * Eigen::Matrix3d::Identity();  // not a rotation
  EXPECT_EQ(drivers::checkArmState(arm, limits, 0.0).kind, SampleFaultKind::ArmRotation);
  arm.pose.linear() = -Eigen::Matrix3d::Identity();  // a reflection
  EXPECT_EQ(drivers::checkArmState(arm, limits, 0.0).kind, SampleFaultKind::ArmRotation);
  arm.pose.linear()(0, 0) = kNaN;
  EXPECT_EQ(drivers::checkArmState(arm, limits, 0.0).kind, SampleFaultKind::ArmRotation);
}

// The noise estimator: ±∞ and NaN are no samples; 1e300 is clamped to what a force can be, so
// σ stays finite; denormals are numbers.
TEST(StatisticsCannotBePoisoned, TheSensorNoiseEstimator) {
  for (const double bad : {kHuge, -kHuge, kInf, -kInf, kNaN, kDenormal}) {
    core::SensorNoiseEstimator estimator(50);
    for (int i = 0; i < 60; ++i) {
      core::Wrench w;
      w.force = Eigen::Vector3d(0.01 * std::sin(i), 0.0, 0.5);
      if (i == 20) w.force.z() = bad;
      estimator.add(w, w);
    }
    const core::SensorNoiseEstimate& e = estimator.estimate();
    EXPECT_TRUE(e.ready) << bad;
    EXPECT_TRUE(std::isfinite(e.largestForceSigma)) << bad;
    EXPECT_TRUE(e.forceBias[0].allFinite()) << bad;
    if (!std::isfinite(bad)) {
      EXPECT_LT(e.largestForceSigma, 0.02) << bad << ": the sample did not count";
    }
  }
}

// The guard filter of f_z^w and f_pull: a NaN or ±∞ never enters; a 1e300 is clamped and has
// left the filter within half a second (an unclamped 1e300 would stay for many seconds and
// fire a release cue early).
TEST(StatisticsCannotBePoisoned, TheGuardFilterOfTheEstimator) {
  const core::LimitSurfaceCurves curves(4.0);
  for (const double bad : {kHuge, -kHuge, kInf, -kInf, kNaN, kDenormal}) {
    core::GraspEstimator estimator(curves, core::GraspEstimatorParameters{});
    core::Wrench finger;
    finger.force = Eigen::Vector3d(0.0, 1.4, 3.0);
    const Eigen::Matrix3d worldFromGrasp = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 100; ++i) estimator.step(finger, finger, worldFromGrasp, 0.002);
    const double settled = estimator.estimate().guardLoad.verticalForce;
    core::Wrench spiked = finger;
    spiked.force.y() = bad;
    for (int i = 0; i < 10; ++i) estimator.step(spiked, finger, worldFromGrasp, 0.002);
    for (int i = 0; i < 250; ++i) estimator.step(finger, finger, worldFromGrasp, 0.002);
    const core::GraspEstimate& e = estimator.estimate();
    EXPECT_TRUE(std::isfinite(e.guardLoad.verticalForce)) << bad;
    EXPECT_NEAR(e.guardLoad.verticalForce, settled, 1e-3) << bad;
    EXPECT_TRUE(std::isfinite(e.slipVelocity)) << bad;
    EXPECT_TRUE(e.valid) << bad;
  }
}

TEST(StatisticsCannotBePoisoned, TheSlipObserver) {
  for (const double bad : {kHuge, -kHuge, kInf, -kInf, kNaN, kDenormal}) {
    core::SlipObserver observer;
    observer.step({0.01, 0.0, 0.03}, 0.002);
    observer.step({0.01, bad, 0.03}, 0.002);
    EXPECT_TRUE(std::isfinite(observer.slipVelocity())) << bad;
    for (int i = 0; i < 500; ++i) observer.step({0.01, 0.0, 0.03}, 0.002);
    EXPECT_NEAR(observer.slipVelocity(), 0.0, 1e-3) << bad << ": recovered";
  }
}

TEST(StatisticsCannotBePoisoned, ThePullBaseline) {
  for (const double bad : {kHuge, -kHuge, kInf, -kInf, kNaN}) {
    core::fsm::detail::PullBaseline baseline;
    baseline.reset(0.2);
    for (int i = 0; i < 10; ++i) baseline.update(bad, 0.002, 0.5);
    // After the bad samples a pull of 0.2 N reads as no change at all.
    EXPECT_NEAR(baseline.update(0.2, 0.002, 0.5), 0.0, 1e-9) << bad;
  }
  // A denormal is a pull of 0 N like another: the baseline follows it as it would.
  core::fsm::detail::PullBaseline baseline;
  baseline.reset(0.2);
  for (int i = 0; i < 10; ++i) baseline.update(kDenormal, 0.002, 0.5);
  const double deviation = baseline.update(0.2, 0.002, 0.5);
  EXPECT_NEAR(deviation, 0.2 * (1.0 - std::pow(1.0 - 0.002 / 0.502, 10)), 1e-9);
}

}  // namespace
}  // namespace handover
