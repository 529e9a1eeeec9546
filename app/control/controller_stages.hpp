// The stages of one robot's controller tick (docs/architecture.md "One tick"): sense → watch →
// estimate → decide → act → publish. Each stage's output is a plain struct; the stateless stages
// are free functions a unit test drives alone (the watchdog's verdict, the hold's grip directive,
// the arm command), the stateful ones (the port checks, the watchdog's counters) small classes.
// RobotController (robot_controller.hpp) runs them in order; its telemetry is published from the
// whole tick (ControllerTick) through the one field table app/runtime/robot_telemetry_fields.def.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>

#include "app/runtime/tick_task.hpp"
#include "core/control/grip_controller.hpp"
#include "core/estimation/grasp_estimator.hpp"
#include "core/estimation/sensor_noise.hpp"
#include "core/fsm/fsm_types.hpp"
#include "drivers/ports/arm_port.hpp"
#include "drivers/ports/fingertip_sensor_port.hpp"
#include "drivers/ports/gripper_port.hpp"
#include "drivers/ports/sample_check.hpp"

namespace handover::app {

// What the caller adds to the ports each tick: the loop's health, the operator, and the servo's
// newest camera output already turned into an end-effector twist (the vision stage's work).
struct ControllerTickInputs {
  double time = 0.0;  // s, the source's clock
  double period = 0.002;
  int deadlineMissStreak = 0;
  int deadlineMissLimit = 5;
  bool operatorHold = false;
  bool emergencyStop = false;
  // The servo (a robot that servos by camera): a fresh output that did not lose the object.
  bool servoAvailable = false;
  drivers::Vector6d servoTwist = drivers::Vector6d::Zero();  // world frame, for the arm
  double servoErrorNorm = 0.0;
  bool servoTrajectoryEnded = false;

  // A task's tick: its clock, the worker's loop health and the operator (no servo output yet).
  static ControllerTickInputs of(double time, const TickContext& context,
                                 const OperatorState& operatorState) noexcept {
    ControllerTickInputs inputs;
    inputs.time = time;
    inputs.period = context.period;
    inputs.deadlineMissStreak = context.deadlineMissStreak;
    inputs.deadlineMissLimit = context.deadlineMissLimit;
    inputs.operatorHold = operatorState.hold;
    inputs.emergencyStop = operatorState.emergencyStop;
    return inputs;
  }
};

// Sense: the ports' samples of this tick and their checks against what the devices can produce.
struct SensedTick {
  drivers::FingertipSample sample;
  drivers::GripperState gripper;
  drivers::ArmState arm;
  bool fresh = false;          // a new fingertip sample (its sequence moved)
  bool finite = false;         // every fingertip value finite
  drivers::SampleFault fault;  // the first failed check this tick (ok: none)
  bool rejected = false;       // !fault.ok(): nothing of this tick reaches the estimator
  bool implausible = false;    // rejected, or too few plausible ticks since the last rejection
};

// The port checks (drivers/ports/sample_check.hpp) with what they remember: each device's last
// accepted stamp (its clock moves on with each of its own samples that passes), the plausible
// ticks since the last rejection, the last fault and how many samples were rejected.
class PortChecks {
 public:
  // `plausibleTicksNeeded`: plausible ticks after a rejection before the devices count again.
  SensedTick check(const drivers::FingertipSample& sample, const drivers::GripperState& gripper,
                   const drivers::ArmState& arm, bool fresh, const drivers::SampleLimits& limits,
                   int plausibleTicksNeeded) noexcept;
  const drivers::SampleFault& lastFault() const noexcept { return lastFault_; }
  std::uint64_t rejectedSamples() const noexcept { return rejected_; }

 private:
  double lastFingertipStamp_ = -std::numeric_limits<double>::infinity();
  double lastGripperStamp_ = -std::numeric_limits<double>::infinity();
  double lastArmStamp_ = -std::numeric_limits<double>::infinity();
  drivers::SampleFault lastFault_;
  int plausibleTicks_ = std::numeric_limits<int>::max() / 2;
  std::uint64_t rejected_ = 0;
};

// Watch: the facts the watchdog weighs this tick, and its verdict (one hold reason: the first of
// operator, e-stop and the faults in order of what makes the estimate least trustworthy).
struct WatchdogFacts {
  bool emergencyStop = false;
  bool operatorHold = false;
  drivers::DeviceStatus fingertipStatus = drivers::DeviceStatus::Ok;
  bool implausibleSample = false;
  bool gripperOrArmFault = false;
  bool sensorSilent = false;  // no fresh sample for more than the staleness limit
  bool deadlineStreak = false;
  bool nonFinite = false;  // non-finite samples for more than the staleness limit
  bool noiseRefused = false;
};
HoldReason holdReasonFor(const WatchdogFacts& facts) noexcept;

// The watchdog's counters: ticks without a fresh sample, ticks with a non-finite one.
class WatchdogCounters {
 public:
  void update(const SensedTick& sensed) noexcept;
  int staleTicks() const noexcept { return staleTicks_; }
  int nonFiniteTicks() const noexcept { return nonFiniteTicks_; }
  std::uint32_t lastSequence() const noexcept { return lastSequence_; }

 private:
  std::uint32_t lastSequence_ = 0;
  int staleTicks_ = 0;
  int nonFiniteTicks_ = 0;
};

// Act: the grip directive of the tick. A hold keeps the object (docs/safety.md): Hold, which never
// falls below the held reference and keeps slip avoidance on while the estimate is trusted;
// otherwise the machine's directive.
core::GripDirective gripDirectiveFor(bool holding, const core::fsm::FsmOutput& decision) noexcept;
// Act: the arm command of the tick: stopped in a hold or a machine's fault tick; else the servo's
// twist (when it has one), the machine's compliant velocity or its relative motion.
drivers::ArmCommand armCommandFor(bool holding, const core::fsm::FsmOutput& decision,
                                  const ControllerTickInputs& inputs) noexcept;

// The whole tick, stage by stage: what the telemetry table publishes.
struct ControllerTick {
  ControllerTickInputs inputs;
  // sense
  drivers::FingertipSample sample;
  drivers::GripperState gripper;
  drivers::ArmState arm;
  Eigen::Quaterniond armRotation = Eigen::Quaterniond::Identity();
  drivers::SampleFault sampleFault;
  bool sampleFresh = false;  // fresh, finite and plausible
  // watch
  HoldReason hold = HoldReason::None;
  bool holding = false;
  double guardNoise = 0.0;
  NoiseRefusal noiseRefusal = NoiseRefusal::None;
  // estimate
  core::GraspEstimate estimate;
  bool grasping = false;
  // decide
  core::fsm::FsmInputs machineInputs;
  core::fsm::FsmOutput decision;
  std::uint8_t machine = 0;
  std::uint8_t machineState = 0;
  double virtualAngle = 0.0;
  double initialVerticalForce = std::numeric_limits<double>::quiet_NaN();
  double initialGripForce = std::numeric_limits<double>::quiet_NaN();
  // act
  core::GripCommand grip;
};

// Publish: the tick into the robot's telemetry (every column the controller fills, by the table).
void publishTelemetry(const ControllerTick& tick, RobotTelemetry& out) noexcept;

}  // namespace handover::app
