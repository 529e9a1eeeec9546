// Each safe hold's grip rule on a controller of its own ports (docs/safety.md): a robot holds an
// object at 2 N, a hold begins, and the load then grows to need ≈ 6 N. Holds that leave the
// fingertips trusted (operator, e-stop, a gripper or arm fault, a deadline streak) keep slip
// avoidance on and follow the load; holds that make the estimate untrustworthy (a silent, faulted,
// non-finite or too noisy fingertip) freeze the reference. No hold ever lowers it. And the state
// watch: a grasp that cannot complete is logged as overdue.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "app/control/robot_controller.hpp"

namespace handover::app {
namespace {

using drivers::DeviceStatus;

struct FakeSensors final : drivers::FingertipSensorPort {
  drivers::FingertipSample sample;
  bool advancing = true;  // a new sample every tick
  drivers::FingertipSample latest() const override { return sample; }
  void tick(double time) {
    if (advancing) ++sample.sequence;
    sample.stamp = time;
  }
  // Both fingers pressed with `normal` N and pulled along their y axis with `tangential` N: a
  // pure translation, so f_nLS = m_s·Σ f_t/μ (docs/method.md §1).
  void load(double normal, double tangential) {
    for (int finger = 0; finger < 2; ++finger) {
      sample.fingers[finger].force = Eigen::Vector3d(0.0, tangential, normal);
      sample.fingers[finger].torque.setZero();
    }
  }
};

struct FakeGripper final : drivers::GripperPort {
  drivers::GripperState stateNow;
  drivers::GripperCommand last;
  FakeGripper() { stateNow.width = 0.05; }
  void command(const drivers::GripperCommand& command) override { last = command; }
  drivers::GripperState state() const override { return stateNow; }
};

struct FakeArm final : drivers::ArmPort {
  drivers::ArmState stateNow;
  void command(const drivers::ArmCommand&) override {}
  drivers::ArmState state() const override { return stateNow; }
};

// What one hold kind is made of: what the test changes at the hold, and what it expects.
struct HoldCase {
  const char* name;
  HoldReason reason;
  bool followsLoad;
};

class ControllerHolds : public ::testing::TestWithParam<HoldCase> {};

// μ 0.85 and m_s 1.1: f_t 2.32 N a finger needs f_nLS = 1.1·4.64/0.85 ≈ 6 N.
constexpr double kHeldGrip = 2.0;
constexpr double kRisenTangential = 2.32;

TEST_P(ControllerHolds, EachHoldKeepsOrFreezesTheGripAsItsRuleSays) {
  const HoldCase& c = GetParam();
  FakeSensors sensors;
  FakeGripper gripper;
  FakeArm arm;
  core::ControlParameters parameters;
  if (c.reason == HoldReason::ForceNoise) parameters.pullThreshold = 1e-4;  // any noise hides it
  RobotControllerConfig config;
  config.initialGrip = kHeldGrip;
  config.gripperMaxForce = 20.0;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  RobotController controller(0, curves, parameters, config, sensors, gripper, arm);
  ControllerTickInputs inputs;
  RobotTelemetry out;
  double time = 0.0;
  int tick = 0;
  const auto step = [&] {
    time += inputs.period;
    sensors.tick(time);
    // A little noise on the normal forces (the noise check needs some; the estimate does not).
    const double wobble = 0.02 * std::sin(1.7 * ++tick);
    sensors.sample.fingers[0].force.z() += wobble;
    ControllerEvents events;
    inputs.time = time;
    controller.step(inputs, out, events);
    sensors.sample.fingers[0].force.z() -= wobble;
    return events;
  };
  sensors.load(1.0, 0.1);  // a light load: the held 2 N is plenty
  for (int i = 0; i < 250; ++i) step();
  ASSERT_NEAR(out.gripReference, kHeldGrip, 1e-9);
  // The noise check refuses at the end of its window (0.2 s) and holds from then on.
  ASSERT_EQ(out.grasping, c.reason != HoldReason::ForceNoise);

  // The hold.
  switch (c.reason) {
    case HoldReason::Operator:
      inputs.operatorHold = true;
      break;
    case HoldReason::EmergencyStop:
      inputs.emergencyStop = true;
      break;
    case HoldReason::DeviceFault:
      gripper.stateNow.status = DeviceStatus::Fault;
      break;
    case HoldReason::DeadlineMisses:
      inputs.deadlineMissStreak = inputs.deadlineMissLimit;
      break;
    case HoldReason::SensorSilent:
      sensors.advancing = false;
      break;
    case HoldReason::FingertipFault:
      sensors.sample.status = DeviceStatus::Fault;
      break;
    case HoldReason::NonFiniteInput:
      break;  // below: the samples themselves
    case HoldReason::ForceNoise:
      break;  // refused from the noise window on
    default:
      FAIL() << "no case for " << holdReasonName(c.reason);
  }
  if (c.reason == HoldReason::NonFiniteInput) {
    sensors.sample.fingers[1].force.x() = std::numeric_limits<double>::quiet_NaN();
  }
  bool entered = false;
  double lowest = 1e9, highest = 0.0;
  for (int i = 0; i < 300; ++i) {
    // The load grows once the hold is on (a silent sensor's last sample changes too, as a driver
    // that overwrote it without a new sequence number would).
    if (i == 50) {
      sensors.load(1.0, kRisenTangential);
      if (c.reason == HoldReason::NonFiniteInput) {
        sensors.sample.fingers[1].force.x() = std::numeric_limits<double>::quiet_NaN();
      }
    }
    const ControllerEvents events = step();
    for (int k = 0; k < events.count; ++k) {
      if (events.events[k].kind == RuntimeEvent::Kind::HoldEntered) {
        EXPECT_EQ(events.events[k].reason, c.reason);
        entered = true;
      }
    }
    lowest = std::min(lowest, out.gripReference);
    highest = std::max(highest, out.gripReference);
    EXPECT_NE(gripper.last.kind, drivers::GripperCommand::Kind::Open);
  }
  EXPECT_TRUE(entered || controller.holdReason() == c.reason)
      << "held for " << holdReasonName(controller.holdReason());
  EXPECT_EQ(controller.holdReason(), c.reason);
  EXPECT_GE(lowest, kHeldGrip - 1e-9) << "a hold lowered the grip";
  EXPECT_EQ(holdTrustsFingertips(c.reason), c.followsLoad);
  if (c.followsLoad) {
    EXPECT_GE(out.gripReference, out.minGripForce - 1e-9) << "slip avoidance is on";
    EXPECT_GT(out.minGripForce, 5.5);
    EXPECT_STREQ(holdGripRule(c.reason), "grip kept, slip avoidance on");
  } else {
    EXPECT_NEAR(highest, kHeldGrip, 1e-9) << "the reference is frozen";
    EXPECT_EQ(std::string(holdGripRule(c.reason)).rfind("grip frozen: ", 0), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, ControllerHolds,
    ::testing::Values(HoldCase{"Operator", HoldReason::Operator, true},
                      HoldCase{"EmergencyStop", HoldReason::EmergencyStop, true},
                      HoldCase{"GripperFault", HoldReason::DeviceFault, true},
                      HoldCase{"DeadlineMisses", HoldReason::DeadlineMisses, true},
                      HoldCase{"SensorSilent", HoldReason::SensorSilent, false},
                      HoldCase{"FingertipFault", HoldReason::FingertipFault, false},
                      HoldCase{"NonFinite", HoldReason::NonFiniteInput, false},
                      HoldCase{"ForceNoise", HoldReason::ForceNoise, false}),
    [](const ::testing::TestParamInfo<HoldCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace handover::app

namespace handover::app {
namespace {

// A grasp that cannot complete — the fingertips read 40 % low, so the measured grip settles at
// 0.3 N under the contact force r_c·f_n,min = 0.4 N — is logged as overdue once it has lasted
// fsm.state_overdue_time with both fingers on the object (once per visit), and the report says so.
TEST(StateWatch, AGraspThatDoesNotCompleteIsLoggedAsOverdueOnce) {
  FakeSensors sensors;
  FakeGripper gripper;
  FakeArm arm;
  core::ControlParameters parameters;
  parameters.stateOverdueTime = 1.0;
  RobotControllerConfig config;
  config.machine = MachineKind::H2R;
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(4.0);
  RobotController controller(0, curves, parameters, config, sensors, gripper, arm);
  ControllerTickInputs inputs;
  inputs.servoAvailable = true;
  inputs.servoTrajectoryEnded = true;
  inputs.servoErrorNorm = 0.001;  // the grasp pose is reached at once: Init → Grasp
  RobotTelemetry out;
  sensors.load(0.15, 0.02);  // each finger: 0.15 N (the grip 0.3 N)
  int overdue = 0;
  double overdueAt = -1.0;
  for (int tick = 1; tick <= 1500; ++tick) {  // 3 s
    sensors.tick(tick * inputs.period);
    inputs.time = tick * inputs.period;
    ControllerEvents events;
    controller.step(inputs, out, events);
    for (int k = 0; k < events.count; ++k) {
      const RuntimeEvent& e = events.events[k];
      if (e.kind != RuntimeEvent::Kind::StateOverdue) continue;
      ++overdue;
      overdueAt = e.time;
      EXPECT_STREQ(e.transition.from, "H2R Grasp");
      EXPECT_STREQ(e.transition.guard, "state overdue");
      EXPECT_NEAR(e.transition.value("t_in_contact"), 1.0, 0.003);
      EXPECT_NEAR(e.transition.value("f_n"), 0.3, 1e-9);
    }
  }
  EXPECT_EQ(controller.h2r().state(), core::fsm::H2rState::Grasp);
  EXPECT_EQ(overdue, 1);
  EXPECT_NEAR(overdueAt, 1.002, 0.003);  // Grasp from the first tick on
  EXPECT_TRUE(controller.stateWasOverdue());
  EXPECT_NEAR(controller.longestWaitInState(), 3.0 - 0.002, 0.003);
  const std::string note = overdueStateMessage(controller, 0);
  EXPECT_NE(note.find("robot 0 stayed 3.0 s in H2R Grasp with both fingers on the object"),
            std::string::npos)
      << note;

  // The contact guard sits under the closing force: a grip settled at f_n,min fires it.
  sensors.load(0.25, 0.02);  // 0.5 N
  for (int tick = 1501; tick <= 1600; ++tick) {
    sensors.tick(tick * inputs.period);
    inputs.time = tick * inputs.period;
    ControllerEvents events;
    controller.step(inputs, out, events);
  }
  EXPECT_EQ(controller.h2r().state(), core::fsm::H2rState::MoveBack);
}

}  // namespace
}  // namespace handover::app
