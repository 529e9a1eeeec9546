// One robot's handover controller on its device ports (DESIGN.md "One tick", steps 1–4): reads the
// fingertip sensors, the gripper and the arm; watches them (the safe hold); estimates (limit
// surface, load, slip); steps its state machine; turns the grip directive into a force reference
// and the arm directive into an arm command; writes what it measured and decided into the tick's
// telemetry. It sees only drivers/ports and the clock the caller passes: the same code runs on
// the simulated world (app/task/sim_handover_task.hpp), on a hardware rig and, fed from recorded
// rows, in a replay. It never reads a world's truth.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <string>

#include "app/runtime/machine_kind.hpp"
#include "app/runtime/tick_task.hpp"
#include "core/contact/limit_surface.hpp"
#include "core/control/grip_controller.hpp"
#include "core/estimation/grasp_estimator.hpp"
#include "core/estimation/sensor_noise.hpp"
#include "core/fsm/handover_fsm.hpp"
#include "drivers/ports/arm_port.hpp"
#include "drivers/ports/fingertip_sensor_port.hpp"
#include "drivers/ports/gripper_port.hpp"
#include "drivers/ports/sample_check.hpp"

namespace handover::app {

// What the controller believes and knows of its robot before the run (configuration, not
// measurement).
struct RobotControllerConfig {
  MachineKind machine = MachineKind::None;
  // H2R, then carry the object and present it to a human (paper §4.2): after H2R's Holding has
  // lasted carryPause, the robot switches to R2H.
  bool presentAfterReceiving = false;
  double carryPause = 2.0;  // s
  // The fingertip–object friction the controller believes (objects.json; SPEC §9.1's σ1).
  double mu = 0.85, delta = 1.83e-3, viscousPerArea = 3.47e8, sigma1 = 0.0;
  double objectWidth = 0.05;      // m, the finger offset until the gripper reports its opening
  double gripperMaxForce = 80.0;  // N, the device's limit (the grip reference never exceeds it)
  double initialGrip = 0.0;       // N, the grip reference when the robot starts holding
  // The grasp it goes to (R2R receiver): the object's centre of gravity as seen from the grasp,
  // in the grasp frame (m). The regrasp slides toward it; the slide is tracked from the arm's
  // measured motion.
  Eigen::Vector3d centreOfGravityInGrasp = Eigen::Vector3d::Zero();
  int staleTicks = 5;  // no new fingertip sample for this many ticks: the sensor is silent
  // What the devices can produce: a sample outside is rejected and the robot holds
  // (drivers/ports/sample_check.hpp; the fingertip range from the gripper's force limit).
  drivers::SampleLimits sampleLimits = drivers::sampleLimitsForGripper(80.0);
};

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

// The events of one tick (a hold entered or cleared, a transition, a state overdue), for the task
// to publish.
struct ControllerEvents {
  std::array<RuntimeEvent, 4> events;
  int count = 0;
  void add(const RuntimeEvent& event) {
    if (count < static_cast<int>(events.size())) events[count++] = event;
  }
};

class RobotController {
 public:
  RobotController(int index, std::shared_ptr<const core::LimitSurfaceCurves> curves,
                  const core::ControlParameters& parameters, const RobotControllerConfig& config,
                  drivers::FingertipSensorPort& sensors, drivers::GripperPort& gripper,
                  drivers::ArmPort& arm);

  void adopt(const core::ControlParameters& parameters) noexcept;
  // One tick: read, watch, estimate, decide, act (commands sent to the ports), telemetry. The
  // returned output is the machine's decision this tick.
  const core::fsm::FsmOutput& step(const ControllerTickInputs& inputs, RobotTelemetry& out,
                                   ControllerEvents& events) noexcept;

  MachineKind machine() const { return machine_; }
  const core::ControlParameters& parameters() const { return parameters_; }
  HoldReason holdReason() const { return hold_; }
  // Samples the port checks rejected so far, and the last one's fault.
  std::uint64_t rejectedSamples() const { return rejectedSamples_; }
  const drivers::SampleFault& lastSampleFault() const { return lastSampleFault_; }
  const core::GraspEstimator& estimator() const { return *estimator_; }
  const core::GripController& gripController() const { return grip_; }
  const core::ForceNoiseCheck& noiseCheck() const { return noiseCheck_; }
  const core::fsm::H2rFsm& h2r() const { return h2r_; }
  const core::fsm::R2hFsm& r2h() const { return r2h_; }
  const core::fsm::R2rGiverFsm& giver() const { return giver_; }
  const core::fsm::R2rReceiverFsm& receiver() const { return receiver_; }
  // The phases in which the servo runs on the camera's outputs: H2R Init and Grasp, the R2R
  // receiver's Init while servoing and closing.
  bool cameraServoing() const noexcept;
  // The phases that close the fingers on the object: H2R Grasp, the R2R receiver's closing.
  bool closing() const noexcept;
  bool finished() const noexcept;
  // The longest a state that waits on the robot's own action lasted with both fingers on the
  // object outside holds (H2R Grasp and MoveBack, the R2R receiver's closing), and which state
  // ("H2R Grasp"); 0 and "" when none has been entered.
  double longestWaitInState() const noexcept { return longestWait_; }
  const char* longestWaitState() const noexcept { return longestWaitState_; }
  // Some state's wait went past fsm.state_overdue_time (logged once per visit).
  bool stateWasOverdue() const noexcept { return overdueEver_; }

 private:
  core::fsm::FsmOutput stepMachine(const core::fsm::FsmInputs& inputs) noexcept;
  std::uint8_t machineState() const noexcept;
  // The state's name when it waits on the robot's own action (see longestWaitInState), or null.
  const char* waitingStateName() const noexcept;
  void watchState(bool inContact, bool holding, double gripForce, double period, double time,
                  ControllerEvents& events) noexcept;
  void setHold(HoldReason reason, double time, ControllerEvents& events) noexcept;
  void trackRegrasp(const core::fsm::TransitionEvent& transition,
                    const drivers::ArmState& arm) noexcept;

  int index_;
  std::shared_ptr<const core::LimitSurfaceCurves> curves_;
  core::ControlParameters parameters_;
  RobotControllerConfig config_;
  drivers::FingertipSensorPort& sensors_;
  drivers::GripperPort& gripper_;
  drivers::ArmPort& arm_;
  MachineKind machine_;
  std::unique_ptr<core::GraspEstimator> estimator_;
  core::GripController grip_;
  core::fsm::H2rFsm h2r_;
  core::fsm::R2hFsm r2h_;
  core::fsm::R2rGiverFsm giver_;
  core::fsm::R2rReceiverFsm receiver_;
  core::ForceNoiseCheck noiseCheck_;  // SPEC §6 live: a refusal holds the robot (ForceNoise)
  core::fsm::FsmOutput decision_;
  std::uint32_t lastSequence_ = 0;
  int staleTicks_ = 0;
  int nonFiniteTicks_ = 0;
  HoldReason hold_ = HoldReason::None;
  // The port checks (drivers/ports/sample_check.hpp): the last stamps accepted, the last fault,
  // plausible ticks since it, and the arm orientation of the last accepted sample.
  double lastFingertipStamp_ = -std::numeric_limits<double>::infinity();
  double lastGripperStamp_ = -std::numeric_limits<double>::infinity();
  double lastArmStamp_ = -std::numeric_limits<double>::infinity();
  drivers::SampleFault lastSampleFault_;
  int plausibleTicks_ = 1 << 20;
  std::uint64_t rejectedSamples_ = 0;
  Eigen::Matrix3d lastWorldFromGrasp_ = Eigen::Matrix3d::Identity();
  double holdingSince_ = -1.0;
  // The state watch (longestWaitInState): the state being timed, its time in contact.
  std::uint8_t watchedMachine_ = 0, watchedState_ = 0xff;
  double waitInState_ = 0.0;
  double longestWait_ = 0.0;
  const char* longestWaitState_ = "";
  bool overdueReported_ = false;
  bool overdueEver_ = false;
  Eigen::Vector3d centreOfGravity_;  // in the grasp frame, moved by each regrasp's slide
  Eigen::Vector3d regraspStart_ = Eigen::Vector3d::Zero();  // arm position when Regrasp began
};

// A state that waited on the robot's own action past fsm.state_overdue_time
// (RobotController::stateWasOverdue) in words, for a report; empty when none did.
std::string overdueStateMessage(const RobotController& controller, int robot);

// The estimator's parameters from the run's parameters and the friction the controller
// believes (used by the controller and by the replay of a recording).
core::GraspEstimatorParameters controllerEstimatorParameters(
    const core::ControlParameters& parameters, const RobotControllerConfig& config);

}  // namespace handover::app
