// Replay of a recording with other parameters ("what would ψ_p = 0.8 have done?"): the recorded
// sensor signals (finger wrenches, gripper opening, arm pose, the vision and arm inputs of the
// machines) go through a fresh RobotController — the same class the run used — and the replayed
// transitions are compared with the recorded ones. OPEN LOOP: the recorded plant does not react to
// the replayed commands (a later release does not keep the partner pulling, an earlier one does
// not drop the object), so results after the first diverging transition are indicative only.
#pragma once

#include "app/runtime/machine_kind.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "app/control/robot_controller.hpp"
#include "app/recording/recording_format.hpp"
#include "app/recording/recording_reader.hpp"
#include "app/runtime/telemetry.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::app {

// One robot's RobotController (app/control — the code the run ran) fed from recorded rows: the
// row's fingertip sample, gripper opening and arm pose stand in for the ports; its vision columns
// for the servo's camera output; its hold reason for what the controller cannot know from the
// ports (the operator, an e-stop, deadline misses, a device fault). The controller writes its
// estimate and decision columns back into the row. The replay and the tests that make synthetic
// recordings both run it, so a replay with the recorded parameters reproduces the recording.
class RecordedRobot {
 public:
  RecordedRobot(std::shared_ptr<const core::LimitSurfaceCurves> curves,
                const core::ControlParameters& parameters, const RunMetadata& metadata, int robot);
  ~RecordedRobot();

  // One tick on `row` (its input columns read, its controller columns written). completedMotionId
  // in the row is what the (replayed) arm reports as done.
  const core::fsm::FsmOutput& step(RobotTelemetry& row, double time, double period);

  const RobotController& controller() const { return *controller_; }
  // The events of the last step (holds entered and cleared, transitions, states overdue).
  const ControllerEvents& lastEvents() const { return events_; }
  MachineKind machine() const { return controller_->machine(); }
  bool finished() const { return controller_->finished(); }

 private:
  struct RowPorts;
  std::unique_ptr<RowPorts> ports_;
  std::unique_ptr<RobotController> controller_;
  ControllerEvents events_;
};

// The controller configuration a recording's sidecar describes for robot `robot`.
RobotControllerConfig recordedControllerConfig(const RunMetadata& metadata, int robot);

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
  // The safe holds the replayed controllers entered and left (the recorded operator's holds
  // included), with what was wrong where a device sent an implausible sample.
  std::vector<RecordedEvent> replayedHolds;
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
