// The handover task on the simulated world: one RobotController per robot on the world's device
// ports (app/control/robot_controller.hpp — the same controller a hardware rig runs), the world
// stepped in lockstep after them, and the world's truth added to each tick's telemetry for
// scoring (the controllers never read it). The two R2R robots are independent controllers that
// only meet through the plant. The servo of robots[0] (H2R, and R2R receiver) runs on its
// eye-in-hand camera (app/vision: the newest VisionOutput read each tick and turned into the arm's
// twist here, the camera poses published each tick). One scripting hook of the simulated world
// lives here, not in a controller: the simulated human receiver starts its timeline when the
// R2H robot has presented the object (a person would see it).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "app/control/robot_controller.hpp"
#include "app/runtime/machine_kind.hpp"
#include "app/runtime/tick_task.hpp"
#include "app/vision/sim_vision_stage.hpp"
#include "app/vision/vision_thread.hpp"
#include "core/contact/limit_surface.hpp"
#include "drivers/sim/sim_world.hpp"

namespace handover::app {

struct SimTaskOptions {
  int staleTicks = 5;                 // no new fingertip sample for this many ticks: sensor silent
  double carryPause = 2.0;            // s in Holding before an H2R+R2H run presents the object
  double trueMinimumInterval = 0.01;  // s between searches for the plant's true minimum grip
  // robots[0]'s eye-in-hand camera when it servos (H2R, R2R receiver): frame rate, latency,
  // lockstep or thread. Its pipeline's t_f, λ and ε_v are the parameters' at construction.
  SimVisionOptions vision;
  double visionStalePeriods = 3.0;  // an output older than latency + this many frame periods
                                    // is stale: vision invalid (the arm stops)
  std::string targetDirectory;      // the target images (vision/object_targets.hpp); empty:
                                    // the build's resources/targets
  bool cameraSnapshots = false;     // the camera stage publishes frames for a camera view
};

// What robot `robot`'s controller is configured with on this scenario: its machine, the friction
// it believes (the object database's entry — never the simulated world's own pad), the device
// limit, the grip it starts holding with, and the grasp it goes to. Also what a recording's
// sidecar keeps of it, so that a replay configures the same controller.
RobotControllerConfig simControllerConfig(const drivers::sim::ScenarioSpec& scenario, int robot,
                                          const SimTaskOptions& options = {});

class SimHandoverTask : public TickTask {
 public:
  SimHandoverTask(const drivers::sim::ScenarioSpec& scenario,
                  const core::ControlParameters& parameters,
                  std::shared_ptr<const core::LimitSurfaceCurves> curves,
                  SimTaskOptions options = {});

  void tick(const TickContext& context, TelemetryRecord& record) noexcept override;
  void adopt(const core::ControlParameters& parameters, std::uint32_t version) noexcept override;
  void command(const WorkerCommand& command) noexcept override;
  // Lockstep vision: the camera frame when one is due (SimVisionStage::stepLockstep).
  void betweenTicks() noexcept override;
  bool finished() const noexcept override;
  // The operator's Stop ended the run.
  bool stoppedByOperator() const noexcept { return operatorState_.stopped; }
  double time() const noexcept override { return world_.time(); }

  drivers::sim::SimWorld& world() { return world_; }
  const drivers::sim::SimWorld& world() const { return world_; }
  MachineKind machine(int robot) const { return controllers_[robot]->machine(); }
  const RobotController& controller(int robot) const { return *controllers_[robot]; }
  // The robot's estimator (its parameters, its limit-surface table), as the run uses it.
  const core::GraspEstimator& estimator(int robot) const {
    return controllers_[robot]->estimator();
  }
  HoldReason holdReason(int robot) const { return controllers_[robot]->holdReason(); }
  // A ForceNoise hold in words (docs/method.md §6 live: σ_g, the force it hides, k_n·σ_g, what the
  // robot does); empty while the robot is not refused.
  std::string forceNoiseMessage(int robot) const;
  // An R2H robot that spent kUnsettledReportTime or more in one Init phase (its load did not stay
  // quiet long enough to weigh it: typically a noisy slip estimate) in words; empty otherwise.
  std::string unsettledInitMessage(int robot) const;
  static constexpr double kUnsettledReportTime = 5.0;  // s
  // A state that waits on the robot's own action and lasted fsm.state_overdue_time or more with
  // both fingers on the object (RobotController::stateWasOverdue) in words; empty otherwise.
  std::string overdueStateMessage(int robot) const;
  // robots[0]'s camera stage (nullptr unless it servos: H2R or R2R receiver) and its thread
  // (Thread mode).
  SimVisionStage* vision() { return vision_.get(); }
  VisionThread* visionThread() { return visionThread_.get(); }
  // Ticks in which the servo needed the camera and its newest output was stale (older than
  // SimTaskOptions::visionStalePeriods allow, or none yet): the arm was stopped for want of
  // vision. Also in every record (RobotTelemetry::visionStale, visionStaleTicks).
  std::uint32_t visionStaleTicks() const noexcept { return visionStaleTicks_; }

 private:
  // What the world keeps per robot for scoring: the plant's true minimum grip (see stepRobot).
  struct RobotTruth {
    double trueMinimum = 0.0;
    double nextTrueMinimumAt = 0.0;
  };

  void stepRobot(int index, const TickContext& context, RobotTelemetry& out) noexcept;
  void fillTruth(TelemetryRecord& record) noexcept;
  void publishCameraPoses() noexcept;

  drivers::sim::ScenarioSpec scenario_;
  core::ControlParameters parameters_;
  std::shared_ptr<const core::LimitSurfaceCurves> curves_;
  SimTaskOptions options_;
  drivers::sim::SimWorld world_;
  std::array<std::unique_ptr<RobotController>, kMaxRobots> controllers_;
  std::array<RobotTruth, kMaxRobots> truth_{};
  int robotCount_ = 0;
  OperatorState operatorState_;
  std::uint32_t parameterVersion_ = 0;
  int visionRobot_ = -1;           // the robot servoing by camera (robots[0]), −1: none
  double visionStaleLimit_ = 0.0;  // s, age beyond which an output is not used
  std::uint32_t visionStaleTicks_ = 0;
  std::uint64_t posesSequence_ = 0;
  std::unique_ptr<SimVisionStage> vision_;
  std::unique_ptr<VisionThread> visionThread_;  // declared after vision_: stopped first
};

}  // namespace handover::app
