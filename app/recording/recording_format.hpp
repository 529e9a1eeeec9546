// The on-disk format of a recording (a CSV of telemetry rows plus a JSON sidecar) and the values
// both sides share: the run's metadata, the recorded events, the errors, and the number codec.
//
// Files of a recording "run.csv":
//   run.csv   one header line "name [unit]" per column of telemetryColumns(robotCount), comma
//             separated, then one line per tick; numbers in the shortest form that reads back to
//             the same double ("NaN", "Inf", "-Inf" for non-finite values), flags as 0/1, '\n'
//             line ends, no comment lines. pandas: pd.read_csv("run.csv"); MATLAB:
//             readtable("run.csv", "VariableNamingRule", "preserve"); PlotJuggler: CSV loader,
//             time column "time [s]".
//   run.json  the sidecar (sidecarPathFor): format and software version, scenario, task, loop
//             period, robot count, the full parameter set (every key of core::parameterBindings(),
//             the state machines' motions included), per robot the machines it runs and the
//             object's friction, every event (transitions with time, robot, machine, from, to,
//             guard and values), rows written, dropped rows and events, and whether the run ended
//             normally. Always replaced atomically (temporary file + rename).
#pragma once

#include <QJsonObject>
#include <QString>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "app/config/json_fields.hpp"
#include "app/runtime/telemetry.hpp"
#include "app/runtime/tick_task.hpp"
#include "core/fsm/fsm_types.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::app {

constexpr int kRecordingFormatVersion = 1;

// A recording that cannot be written or read: the message names the file, the line or key and
// what is wrong.
class RecordingError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

// Throws RecordingError "<file>: <what>".
[[noreturn]] void throwRecordingError(const QString& file, const std::string& what);

// The state machine names of core::fsm (kMachineName) as recorded in the sidecar.
inline constexpr const char* kMachineH2r = "H2R";
inline constexpr const char* kMachineR2h = "R2H";
inline constexpr const char* kMachineR2rGiver = "R2R giver";
inline constexpr const char* kMachineR2rReceiver = "R2R receiver";

// What the replay needs to rebuild one robot's estimator and machines.
struct RobotRunInfo {
  // The machines this robot runs, in order ("h2r+r2h": {"H2R", "R2H"}); telemetry column
  // r<i>.machine (1 H2R, 2 R2H, 3 giver, 4 receiver) tells which one is active at each tick.
  std::vector<std::string> machines;
  std::string robot;               // e.g. "iiwa" (the friction entry of the object database)
  double mu = 0.85;                // μ
  double delta = 1.83e-3;          // δ (m·N^−γ)
  double viscousPerArea = 3.47e8;  // β_a
  double sigma1 = 0.0;         // σ1 at c̃ = 0 (N·m·s/rad; × (1 + 2c̃²)); 0: Eq. 11 with β_a
  double fingerOffset = 0.05;  // m, distance between the contact centres
  // The simulated world's own pad (docs/method.md §9.2), for the record only: a replay never reads
  // it. NaN when the run had no simulated world or the sidecar predates it.
  double plantMu = std::numeric_limits<double>::quiet_NaN();
  double plantDelta = std::numeric_limits<double>::quiet_NaN();
  double plantViscousPerArea = std::numeric_limits<double>::quiet_NaN();
  double plantViscousSaturation = std::numeric_limits<double>::quiet_NaN();
  double plantBristleStiffnessPerArea = std::numeric_limits<double>::quiet_NaN();  // N/m³
  double initialGripReference = 0.0;  // N, GripController::reset() value at the start
  // The device's force limit the controller clamped its reference to (infinite: none, or a
  // sidecar from before it was recorded).
  double gripperMaxForce = std::numeric_limits<double>::infinity();
  // The fingertips' range the controller checked samples against (N, N·m; NaN: not recorded,
  // then the range follows from the gripper's limit as the controller derives it).
  double fingertipForceRange = std::numeric_limits<double>::quiet_NaN();
  double fingertipTorqueRange = std::numeric_limits<double>::quiet_NaN();
  // The object's centre of gravity seen from the grasp, grasp frame (m): the R2R receiver's
  // regrasp goes toward it (zero: not recorded, or not an R2R receiver).
  std::array<double, 3> centreOfGravityInGrasp{};
};

// The run's metadata the writer puts into the sidecar (the software version is added by it).
struct RunMetadata {
  std::string scenarioName;
  std::string scenarioFile;
  std::string task;         // "h2r", "r2h", "h2r+r2h", "r2r" (drivers::sim::taskKindName)
  std::string object;       // object id, e.g. "A"
  int robotCount = 1;       // 1..kMaxRobots
  double period = 0.002;    // s, the nominal loop period the controller integrated with
  double carryPause = 2.0;  // s, H2R Holding before an "h2r+r2h" robot presents the object
  core::ControlParameters parameters;  // incl. the state machines' motions (motion.* keys)
  std::vector<RobotRunInfo> robots;    // robotCount entries
  // Read back only: parameter keys the sidecar does not have (a recording made before the
  // parameter existed); `parameters` holds their defaults and a replay says so.
  std::vector<std::string> defaultedParameters;
};

// One recorded event with owned strings (RuntimeEvent holds string literals).
struct RecordedEvent {
  RuntimeEvent::Kind kind = RuntimeEvent::Kind::Transition;
  double time = 0.0;
  int robot = 0;
  // Kind::Transition and Kind::StateOverdue (from = to = the state, guard "state overdue")
  std::string machine;
  std::string from;
  std::string to;
  int fromState = 0;
  int toState = 0;
  std::string guard;
  std::vector<std::pair<std::string, double>> values;
  // Kind::HoldEntered (and HoldCleared from recordedEvent(); the sidecar keeps the former only)
  std::string holdReason;
  std::string holdDetail;  // Kind::HoldEntered: what was wrong ("fingertip 0: f_z 1e+300 N …")
  // Kind::ParametersAdopted
  std::uint32_t parameterVersion = 0;
};

RecordedEvent recordedEvent(const RuntimeEvent& event);

// A column (its name without the robot prefix, or with it) that recordings of this format made
// before it existed lack: they read as its default (r<i>.grasping, r<i>.rejected_sample).
bool recordingColumnAddedLater(const std::string& columnName);
// A transition produced by a machine (for replays).
RecordedEvent recordedTransition(const core::fsm::TransitionEvent& transition, int robot);

const char* runtimeEventKindName(RuntimeEvent::Kind kind);

// How the run ended, as the sidecar reports it.
struct RecordingSummary {
  std::uint64_t rowsWritten = 0;
  std::uint64_t droppedRows = 0;    // telemetry records lost because the ring was full
  std::uint64_t droppedEvents = 0;  // events lost because the ring was full
  bool complete = false;            // the writer finished (false: crash or still running)
  bool endedNormally = false;       // the run itself ended normally
};

// "dir/run.csv" → "dir/run.json"; a path without ".csv" gets ".json" appended.
QString sidecarPathFor(const QString& csvPath);

// The CSV header cells "name [unit]" of telemetryColumns(robotCount).
std::vector<std::string> csvHeaderCells(const std::vector<TelemetryColumn>& columns);

// Number codec of the CSV: appends the shortest round-trip text of value; parses a whole cell.
void appendCsvNumber(std::string& out, double value);
bool parseCsvNumber(const char* begin, const char* end, double& value);

// Sidecar (de)serialisation. The parser throws RecordingError naming `file` and the key.
QJsonObject sidecarJson(const RunMetadata& metadata, const std::vector<RecordedEvent>& events,
                        const RecordingSummary& summary, const QString& csvFileName);
struct Sidecar {
  RunMetadata metadata;
  std::vector<RecordedEvent> events;
  RecordingSummary summary;
  std::string softwareVersion;
  std::string created;  // ISO 8601, UTC
  int formatVersion = 0;
};
Sidecar parseSidecar(const QJsonObject& json, const QString& file);

// The software version compiled in (PROJECT_VERSION).
const char* softwareVersion();

}  // namespace handover::app
