// Replay of a recording with other parameters ("what would ψ_p = 0.8 have done?"): the recorded
// sensor signals (finger wrenches, arm orientation, the vision and arm inputs of the machines) go
// through a fresh GraspEstimator, the run's state machine(s) and GripController; the replayed
// transitions are compared with the recorded ones. OPEN LOOP: the recorded plant does not react to
// the replayed commands (a later release does not keep the partner pulling, an earlier one does
// not drop the object), so results after the first diverging transition are indicative only.
#pragma once

#include "runtime/machine_kind.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "control/grip_controller.hpp"
#include "estimation/grasp_estimator.hpp"
#include "fsm/handover_fsm.hpp"
#include "params/control_parameters.hpp"
#include "recording/recording_format.hpp"
#include "recording/recording_reader.hpp"
#include "runtime/telemetry.hpp"

namespace handover::app {

// The values of the telemetry column r<i>.machine.

// One robot's controller without devices: GraspEstimator → state machine → GripController, the
// order of one worker tick (DESIGN.md steps 2–4). The replay and the tests that make synthetic
// recordings both run it, so a replay with the recorded parameters reproduces the recording.
class RecordedRowController {
 public:
  RecordedRowController(const core::LimitSurfaceCurves& curves,
                        const core::ControlParameters& parameters, const RobotRunInfo& robot);

  // Starts `kind` from its initial state when it is not the running machine (estimator and grip
  // controller keep their state: "h2r+r2h" goes on holding the object).
  void selectMachine(MachineKind kind);
  MachineKind machine() const { return kind_; }

  // One tick. Reads the sensor and input fields of `robot` (wrench, arm_q*, input_valid,
  // vision_valid, servo_trajectory_ended, servo_error, completed_motion_id, retreat/regrasp/
  // present vectors) and writes the estimate and decision fields (f*_cor … pull_force,
  // estimate_valid, fsm_state, grip_mode, arm_motion, arm_motion_id, servo_enabled, fault_hold,
  // grip_reference, dynamic_force, virtual_angle, machine). Returns the machine's output.
  core::fsm::FsmOutput step(RobotTelemetry& robot, double time, double period);

  const core::GraspEstimate& estimate() const { return estimator_.estimate(); }
  const core::GripController& gripController() const { return grip_; }
  bool finished() const;

 private:
  using Machine = std::variant<std::monostate, core::fsm::H2rFsm, core::fsm::R2hFsm,
                               core::fsm::R2rGiverFsm, core::fsm::R2rReceiverFsm>;

  core::ControlParameters parameters_;
  core::GraspEstimator estimator_;
  core::GripController grip_;
  Machine machine_;
  MachineKind kind_ = MachineKind::None;
};

struct ReplayOptions {
  core::ControlParameters parameters;  // the parameters to try (motion.* keys included)
  // Set (by another thread) to stop the replay at the next row; null: never cancelled.
  const std::atomic<bool>* cancel = nullptr;
};
// The recording's own parameters (edit a copy to try others).
ReplayOptions recordedReplayOptions(const Recording& recording);

struct TransitionComparison {
  enum class Status : std::uint8_t { Same, Moved, Appeared, Disappeared };
  Status status = Status::Same;
  int robot = 0;
  std::string machine;
  std::string from;
  std::string to;
  int occurrence = 0;         // 0 for the first from→to of this robot and machine, 1 …
  std::string guard;          // the replayed guard (the recorded one when it disappeared)
  double recordedTime = 0.0;  // s, NaN when it appeared
  double replayedTime = 0.0;  // s, NaN when it disappeared
  double shift = 0.0;         // replayed − recorded (s), NaN unless both exist
};
const char* comparisonStatusName(TransitionComparison::Status status);

struct ReplayResult {
  std::vector<RecordedEvent> recordedTransitions;
  std::vector<RecordedEvent> replayedTransitions;
  std::vector<TransitionComparison> comparison;  // by time of the earlier of the two
  std::vector<TelemetryRecord> records;          // the replayed telemetry (same rows)
  std::vector<std::string> notes;                // open loop, parameter changes, warnings
  int moved = 0;
  int appeared = 0;
  int disappeared = 0;
  // Stopped by ReplayOptions::cancel: records and replayedTransitions hold the rows replayed so
  // far, and nothing was compared (comparison empty, the counts 0).
  bool cancelled = false;
};

// Throws RecordingError when the recording cannot be replayed (no rows, unknown machine).
// Checks options.cancel before every row.
ReplayResult replayRecording(const Recording& recording, const ReplayOptions& options);

// A plain-text report: notes, the parameter changes, and one line per compared transition.
std::string formatReplayReport(const ReplayResult& result);

}  // namespace handover::app
