// One robot's handover controller on its device ports, one tick in six stages
// (app/control/controller_stages.hpp, docs/architecture.md "One tick"): sense (read the
// fingertips, the gripper and the arm, check the samples), watch (the safe hold), estimate (limit
// surface, load, slip), decide (the active state machine), act (grip reference and arm command to
// the ports), publish (the tick's telemetry). It sees only drivers/ports and the clock the caller
// passes: the same code runs on the simulated world (app/task/sim_handover_task.hpp), on a
// hardware rig and, fed from recorded rows, in a replay. It never reads a world's truth.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <string>

#include "app/control/controller_stages.hpp"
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
  // The fingertip–object friction the controller believes (objects.json; docs/method.md §9.1's σ1).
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
  std::uint64_t rejectedSamples() const { return portChecks_.rejectedSamples(); }
  const drivers::SampleFault& lastSampleFault() const { return portChecks_.lastFault(); }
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
  // The stages of step() (controller_stages.hpp).
  SensedTick sense() noexcept;
  HoldReason watch(const SensedTick& sensed, const ControllerTickInputs& inputs) noexcept;
  void estimate(const SensedTick& sensed, ControllerTick& tick) noexcept;
  void decide(const SensedTick& sensed, ControllerTick& tick, ControllerEvents& events) noexcept;
  void act(ControllerTick& tick, ControllerEvents& events) noexcept;
  void handOverMachine(double time) noexcept;

  // The machine of a kind (nullptr for None), and the one running.
  core::fsm::HandoverMachine* machineOf(MachineKind kind) noexcept;
  const core::fsm::HandoverMachine* active() const noexcept { return active_; }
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
  core::fsm::HandoverMachine* active_ = nullptr;  // machineOf(machine_)
  core::ForceNoiseCheck
      noiseCheck_;  // docs/method.md §6 live: a refusal holds the robot (ForceNoise)
  core::fsm::FsmOutput decision_;
  PortChecks portChecks_;
  WatchdogCounters counters_;
  HoldReason hold_ = HoldReason::None;
  bool estimateTrusted_ = false;  // this tick's: the fingertips can be believed
  Eigen::Matrix3d lastWorldFromGrasp_ = Eigen::Matrix3d::Identity();  // of the last accepted tick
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
