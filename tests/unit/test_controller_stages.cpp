// The stages of a controller tick, each driven alone (app/control/controller_stages.hpp): the
// port checks' memory, the watchdog's verdict, the act stage's grip directive and arm command, the
// telemetry published from a tick through the field table, and the machines behind one interface.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/control/controller_stages.hpp"
#include "core/fsm/handover_fsm.hpp"

namespace handover::app {
namespace {

using drivers::DeviceStatus;

drivers::FingertipSample plausibleSample(double stamp, std::uint32_t sequence) {
  drivers::FingertipSample sample;
  sample.stamp = stamp;
  sample.sequence = sequence;
  sample.fingers[0].force = Eigen::Vector3d(0.0, 0.5, 2.0);
  sample.fingers[1].force = Eigen::Vector3d(0.0, 0.5, 2.0);
  return sample;
}

TEST(PortChecks, ARejectedSampleHoldsUntilEnoughPlausibleTicksAndIsRemembered) {
  PortChecks checks;
  const drivers::SampleLimits limits;
  drivers::GripperState gripper;
  gripper.width = 0.05;
  const drivers::ArmState arm;
  SensedTick s = checks.check(plausibleSample(0.002, 1), gripper, arm, true, limits, 3);
  EXPECT_FALSE(s.rejected);
  EXPECT_FALSE(s.implausible);
  EXPECT_TRUE(s.finite);
  drivers::FingertipSample spiked = plausibleSample(0.004, 2);
  spiked.fingers[1].force.z() = 1e300;
  s = checks.check(spiked, gripper, arm, true, limits, 3);
  EXPECT_TRUE(s.rejected);
  EXPECT_EQ(s.fault.kind, drivers::SampleFaultKind::FingertipForce);
  EXPECT_EQ(s.fault.device, 1);
  // Two plausible ticks are not enough, the third is.
  EXPECT_TRUE(checks.check(plausibleSample(0.006, 3), gripper, arm, true, limits, 3).implausible);
  EXPECT_TRUE(checks.check(plausibleSample(0.008, 4), gripper, arm, true, limits, 3).implausible);
  EXPECT_FALSE(checks.check(plausibleSample(0.010, 5), gripper, arm, true, limits, 3).implausible);
  EXPECT_EQ(checks.rejectedSamples(), 1u);
  EXPECT_EQ(checks.lastFault().kind, drivers::SampleFaultKind::FingertipForce);
  // A fingertip stamp is remembered even on a tick the arm spoiled.
  drivers::ArmState lost = arm;
  lost.pose.translation().x() = 50.0;
  EXPECT_EQ(checks.check(plausibleSample(1.0, 6), gripper, lost, true, limits, 3).fault.kind,
            drivers::SampleFaultKind::ArmPosition);
  EXPECT_EQ(checks.check(plausibleSample(0.5, 7), gripper, arm, true, limits, 3).fault.kind,
            drivers::SampleFaultKind::FingertipClock);
}

TEST(Watchdog, TheVerdictIsTheFirstReasonInOrder) {
  WatchdogFacts facts;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::None);
  facts.noiseRefused = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::ForceNoise);
  facts.nonFinite = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::NonFiniteInput);
  facts.deadlineStreak = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::DeadlineMisses);
  facts.sensorSilent = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::SensorSilent);
  facts.gripperOrArmFault = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::DeviceFault);
  facts.implausibleSample = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::ImplausibleSample);
  facts.fingertipStatus = DeviceStatus::Stale;  // stale is the silence check's, not a fault
  EXPECT_EQ(holdReasonFor(facts), HoldReason::ImplausibleSample);
  facts.fingertipStatus = DeviceStatus::Disconnected;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::FingertipFault);
  facts.operatorHold = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::Operator);
  facts.emergencyStop = true;
  EXPECT_EQ(holdReasonFor(facts), HoldReason::EmergencyStop);
}

TEST(WatchdogCounters, CountTicksWithoutANewOrWithANonFiniteSample) {
  WatchdogCounters counters;
  SensedTick s;
  s.fresh = true;
  s.finite = true;
  counters.update(s);
  EXPECT_EQ(counters.staleTicks(), 0);
  s.fresh = false;
  counters.update(s);
  counters.update(s);
  EXPECT_EQ(counters.staleTicks(), 2);
  s.finite = false;
  counters.update(s);
  EXPECT_EQ(counters.nonFiniteTicks(), 1);
  s.fresh = true;
  s.finite = true;
  counters.update(s);
  EXPECT_EQ(counters.staleTicks(), 0);
  EXPECT_EQ(counters.nonFiniteTicks(), 0);
}

TEST(ActStage, AHoldStopsTheArmAndHoldsTheGripElseTheMachineDecides) {
  core::fsm::FsmOutput decision;
  decision.grip = {core::GripMode::Open, 0.0};
  decision.arm.kind = core::fsm::ArmMotionKind::MoveBack;
  decision.arm.displacement = Eigen::Vector3d(-0.005, 0.0, 0.0);
  decision.arm.duration = 0.1;
  decision.arm.motionId = 7;
  ControllerTickInputs inputs;
  EXPECT_EQ(gripDirectiveFor(true, decision).mode, core::GripMode::Hold);
  EXPECT_EQ(gripDirectiveFor(false, decision).mode, core::GripMode::Open);
  EXPECT_EQ(armCommandFor(true, decision, inputs).kind, drivers::ArmCommand::Kind::Stop);
  const drivers::ArmCommand move = armCommandFor(false, decision, inputs);
  EXPECT_EQ(move.kind, drivers::ArmCommand::Kind::RelativeMotion);
  EXPECT_EQ(move.motionId, 7u);
  EXPECT_TRUE(move.displacement.isApprox(Eigen::Vector3d(-0.005, 0.0, 0.0)));
  decision.faultHold = true;
  EXPECT_EQ(armCommandFor(false, decision, inputs).kind, drivers::ArmCommand::Kind::Stop);
  decision.faultHold = false;
  decision.arm.kind = core::fsm::ArmMotionKind::Servo;
  EXPECT_EQ(armCommandFor(false, decision, inputs).kind, drivers::ArmCommand::Kind::Stop)
      << "no servo output: stopped";
  inputs.servoAvailable = true;
  inputs.servoTwist << 0.01, 0.0, 0.0, 0.0, 0.0, 0.1;
  const drivers::ArmCommand servo = armCommandFor(false, decision, inputs);
  EXPECT_EQ(servo.kind, drivers::ArmCommand::Kind::Twist);
  EXPECT_DOUBLE_EQ(servo.twist[5], 0.1);
}

// Every column the controller fills comes from the tick through the table; the task's columns
// (camera, truth) are left as they were.
TEST(PublishStage, TheTableFillsTheControllersColumnsFromTheTick) {
  ControllerTick tick;
  tick.sample = plausibleSample(1.25, 42);
  tick.sample.status = DeviceStatus::Stale;
  tick.estimate.gripForce = 4.0;
  tick.estimate.minGripForce = 3.5;
  tick.estimate.fingers[1].load.normalForce = 2.1;
  tick.estimate.fingers[0].load.torsion = 0.003;
  tick.estimate.fingers[1].load.torsion = -0.001;
  tick.grip.forceReference = 4.2;
  tick.grip.mode = core::GripMode::Hold;
  tick.hold = HoldReason::Operator;
  tick.holding = true;
  tick.machine = 2;
  tick.machineState = 3;
  tick.decision.arm.kind = core::fsm::ArmMotionKind::MoveBack;
  tick.decision.arm.motionId = 9;
  tick.machineInputs.retreatDirection = Eigen::Vector3d(0.0, -1.0, 0.0);
  tick.armRotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  tick.sampleFault.kind = drivers::SampleFaultKind::GripperWidth;
  tick.grasping = true;
  RobotTelemetry out;
  out.trueGripForce = 7.0;  // the task's
  out.visionFrames = 3;
  publishTelemetry(tick, out);
  EXPECT_DOUBLE_EQ(out.wrench[1][2], 2.0);
  EXPECT_DOUBLE_EQ(out.sensorStamp, 1.25);
  EXPECT_EQ(out.sensorSequence, 42u);
  EXPECT_EQ(out.sensorStatus, static_cast<std::uint8_t>(DeviceStatus::Stale));
  EXPECT_DOUBLE_EQ(out.gripForce, 4.0);
  EXPECT_DOUBLE_EQ(out.minGripForce, 3.5);
  EXPECT_DOUBLE_EQ(out.torsion, 0.004);
  EXPECT_DOUBLE_EQ(out.fingerNormalForce[1], 2.1);
  EXPECT_DOUBLE_EQ(out.gripReference, 4.2);
  EXPECT_EQ(out.holdReason, static_cast<std::uint8_t>(HoldReason::Operator));
  EXPECT_TRUE(out.faultHold);
  EXPECT_EQ(out.machine, 2);
  EXPECT_EQ(out.fsmState, 3);
  EXPECT_EQ(out.armMotionId, 9u);
  EXPECT_DOUBLE_EQ(out.retreatDirection[1], -1.0);
  EXPECT_NEAR(out.armOrientation[3], std::sin(0.25), 1e-12);
  EXPECT_EQ(out.rejectedSample, static_cast<std::uint8_t>(drivers::SampleFaultKind::GripperWidth));
  EXPECT_TRUE(out.grasping);
  EXPECT_DOUBLE_EQ(out.trueGripForce, 7.0);
  EXPECT_EQ(out.visionFrames, 3u);
}

TEST(HandoverMachines, FourMachinesOneInterface) {
  core::fsm::H2rFsm h2r;
  core::fsm::R2hFsm r2h;
  core::fsm::R2rGiverFsm giver;
  core::fsm::R2rReceiverFsm receiver;
  const core::fsm::HandoverMachine* machines[] = {&h2r, &r2h, &giver, &receiver};
  const char* names[] = {"H2R", "R2H", "R2R giver", "R2R receiver"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_STREQ(machines[i]->machineName(), names[i]);
    EXPECT_EQ(machines[i]->stateValue(), 0);
    EXPECT_FALSE(machines[i]->finished());
  }
  // Who servos and who closes, at the start: H2R Init and the receiver's servoing phase.
  EXPECT_TRUE(h2r.cameraServoing());
  EXPECT_FALSE(h2r.closing());
  EXPECT_EQ(h2r.waitingStateName(), nullptr);
  EXPECT_TRUE(receiver.cameraServoing());
  EXPECT_FALSE(receiver.closing());
  EXPECT_FALSE(r2h.cameraServoing());
  EXPECT_FALSE(giver.cameraServoing());
}

}  // namespace
}  // namespace handover::app
