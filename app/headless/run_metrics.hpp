// The score of one simulated handover run (docs/method.md §8): an online accumulator fed every
// telemetry record and runtime event, with fixed memory, that yields per-phase success, failure
// kind and figures (times, latency, premature releases, grip, margin, slip, observer error).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/runtime/machine_kind.hpp"
#include "app/runtime/telemetry.hpp"
#include "app/runtime/tick_task.hpp"
#include "core/params/control_parameters.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

// Stopped: the operator stopped the run before the handover completed (nothing failed).
// TurnedInReceiver / SlidInReceiver: the giver let go, but the object did not stay where the
// receiving robot holds it (docs/method.md §8, §9.4).
enum class FailureKind : std::uint8_t {
  None,
  Drop,
  Timeout,
  PrematureRelease,
  Fault,
  Stopped,
  TurnedInReceiver,
  SlidInReceiver,
};
// "drop", "timeout", "premature_release", "fault", "stopped", "turned_in_receiver",
// "slid_in_receiver"; nullptr for None.
const char* failureKindName(FailureKind kind);
// Every kind of failure, in the order reports and tables list them.
inline constexpr FailureKind kFailureKinds[] = {
    FailureKind::Drop,          FailureKind::Timeout, FailureKind::PrematureRelease,
    FailureKind::Fault,         FailureKind::Stopped, FailureKind::TurnedInReceiver,
    FailureKind::SlidInReceiver};

// One handover inside a run: H2R (the human gives to robot 0), R2H (robot 0 gives to the human),
// R2R (robot 1 gives to robot 0).
enum class HandoverPhase : std::uint8_t { H2R, R2H, R2R };
const char* handoverPhaseName(HandoverPhase phase);  // "h2r", "r2h", "r2r"

// Thresholds of the score (docs/method.md §1 contact threshold, §8 criteria).
struct ScoreThresholds {
  double contactForce = 0.03;    // N: a grip below this is released (docs/method.md §1)
  double holdTime = 0.1;         // s the receiver must hold after the giver's full release
  double carriedFraction = 0.9;  // of the weight the partner must carry at a release
  // N, per robot: the most the grip reference can ask (grip.max_force and the gripper's own
  // limit). The grip invariant asks for min(f_nLS, this): a gripper cannot grip harder.
  double gripLimit[kMaxRobots] = {kNoGripLimit, kNoGripLimit};
  static constexpr double kNoGripLimit = 1e300;
};

// The thresholds of a run of `scenario` with `parameters` (its robots' grip limits).
ScoreThresholds scoreThresholdsFor(const drivers::sim::ScenarioSpec& scenario,
                                   const core::ControlParameters& parameters);

// A robot's figures within one phase. NaN where not defined (e.g. no tick qualified).
struct RobotScore {
  int robot = -1;                 // index; −1: the phase has no robot in this role
  double peakGripForce = 0.0;     // N, max measured f_n over the phase
  double finalGripForce = 0.0;    // N, measured f_n at the phase's last tick
  double minGripMargin = 0.0;     // 1, min (f_n − f_n,min)/f_n while holding alone (truth)
  double timeBelowMinGrip = 0.0;  // s holding alone with f_n < f_n,min (truth)
  double peakSlipAngle = 0.0;     // rad, max |∫ true slip rate| within one grasp
  double peakSlipDistance = 0.0;  // m, max ∫ true slip speed within one grasp
  double observerRmsError = 0.0;  // rad/s, RMS(ω − true slip rate) in contact
  double observerSamples = 0.0;   // ticks in the RMS
  // The grip invariant, from the controller's own signals (docs/safety.md): while both fingers
  // touch, the estimate is trusted and the grip is not let go or slipping on purpose, the
  // reference f_n,ref is never under f_nLS for longer than the grip loop's lag.
  double gripDeficitTime = 0.0;   // s, time under f_nLS past the lag (kGripLag) of each episode
  double worstGripDeficit = 0.0;  // N, the largest f_nLS − f_n,ref past the lag
  // The truth: the object's slide (path length) and turn (largest net angle) in the fingers while
  // the robot neither lets it go nor slides or turns it on purpose.
  double slideOutsideRelease = 0.0;  // m
  double turnOutsideRelease = 0.0;   // rad
  // A robot receiver only (truth): the object's turn (largest net angle) and slide (path length)
  // in its fingers from the giver's full release to the phase's end, outside what it does on
  // purpose. NaN until the giver has fully released.
  double turnAfterRelease = 0.0;   // rad
  double slideAfterRelease = 0.0;  // m
};

// The grip loop's lag the invariant allows (the gripper's 50 Hz command loop and more).
inline constexpr double kGripLag = 0.05;  // s
// A slide in the fingers outside a release that counts as the object lost its place.
inline constexpr double kSlideLimit = 0.005;  // m
// A received object stays put (docs/method.md §8, §9.4): after the giver's full release it turns
// less than ψ_ϑ of Table 1 and slides less than 1 cm in the receiving robot's fingers.
inline constexpr double kReceivedTurnLimit = 0.087;  // rad
inline constexpr double kReceivedSlideLimit = 0.01;  // m

struct PhaseScore {
  HandoverPhase phase = HandoverPhase::H2R;
  bool started = false;
  bool success = false;
  FailureKind failure = FailureKind::None;
  double startTime = 0.0;         // s
  double endTime = 0.0;           // s, the phase's last tick
  double successTime = 0.0;       // s, the giver's full release of a confirmed success (NaN)
  double totalTime = 0.0;         // s, start → success (or → end)
  double transferTime = 0.0;      // s, receiver's first contact → giver's full release (NaN)
  double releaseLatency = 0.0;    // s, cue → giver's full release (NaN)
  double cueTime = 0.0;           // s (NaN)
  double releaseTime = 0.0;       // s, giver's full release (NaN)
  int prematureReleases = 0;      // releases while the partner carried < 90 % of the weight
  double supportAtRelease = 0.0;  // 1, partner's support / weight at the last release (NaN)
  int faultHolds = 0;             // safe holds entered by a robot of the phase
  int rejectedSamples = 0;        // ticks a robot of the phase rejected an implausible sample
  int aborts = 0;                 // R2R: giver Release → Wait (Eq. 18)
  int regrasps = 0;               // R2R: receiver Wait → Regrasp (Eq. 19)
  bool dropped = false;
  RobotScore receiver;  // H2R, R2R: robot 0
  RobotScore giver;     // R2H: robot 0; R2R: robot 1
};

// One logged transition of the run (the strings are the machines' literals).
struct TransitionEntry {
  double time = 0.0;  // s
  int robot = 0;
  const char* machine = "";
  const char* from = "";
  const char* to = "";
  const char* guard = "";
};

struct MetricValue {
  std::string key;     // "h2r.transfer_time_s" …
  double value = 0.0;  // NaN when not defined in this run
};

class RunMetrics {
 public:
  static constexpr int kMaxPhases = 2;
  static constexpr std::size_t kMaxTransitions = 256;

  explicit RunMetrics(drivers::sim::TaskKind task, ScoreThresholds thresholds = {});

  void reset();
  // Events of a tick come before its record (the task publishes them while it ticks).
  void onEvent(const RuntimeEvent& event) noexcept;
  void onRecord(const TelemetryRecord& record) noexcept;
  // Closes the open phase at the last record; idempotent. Call it before reading the results.
  // `stoppedByOperator`: the operator's Stop ended the run (a phase that did not complete then
  // fails as "stopped", unless it dropped or released early).
  void finish(bool stoppedByOperator = false) noexcept;

  drivers::sim::TaskKind task() const { return task_; }
  int phaseCount() const { return phaseCount_; }
  const PhaseScore& phase(int index) const { return phases_[index].score; }
  // Every phase succeeded; otherwise the failure of the first phase that failed.
  bool success() const;
  FailureKind failure() const;
  double duration() const { return lastTime_; }  // s, the last record's time

  const std::vector<TransitionEntry>& transitions() const { return transitions_; }
  int droppedTransitions() const { return droppedTransitions_; }

  // Every figure as "<phase>.<name>_<unit>" (docs/headless.md, "Headless runs and reports").
  std::vector<MetricValue> metrics() const;

 private:
  // Where a participant's signals come from.
  enum class Party : std::uint8_t { HumanGiver, HumanReceiver, Robot0, Robot1 };

  struct RobotAccumulator {
    bool inContact = false;
    double slipAngle = 0.0;
    double slipDistance = 0.0;
    double observerSquares = 0.0;
    std::uint8_t lastActiveMode = 0;  // the last grip mode other than Hold
    double deficitFor = 0.0;          // s, the current episode of f_n,ref < f_nLS
    double heldAngle = 0.0;           // rad, net turn outside releases within the grasp
    double receivedAngle = 0.0;       // rad, net turn since the giver's full release
  };

  struct PhaseAccumulator {
    PhaseScore score;
    Party giver = Party::HumanGiver;
    Party receiver = Party::Robot0;
    bool active = false;
    bool closed = false;
    bool haveGiverGrip = false;
    bool giverGripping = false;
    double contactStart = 0.0;  // NaN while the receiver is not in contact (before the release)
    double heldSince = 0.0;     // NaN: receiver contact after the release, for the hold time
    bool released = false;
    bool confirmed = false;
    std::uint8_t holdReason[kMaxRobots] = {};
    RobotAccumulator robots[kMaxRobots];
  };

  void startPhase(PhaseAccumulator& phase, const TelemetryRecord& record) noexcept;
  void updatePhase(PhaseAccumulator& phase, const TelemetryRecord& record, double dt) noexcept;
  void updateRobot(PhaseAccumulator& phase, RobotScore& score, const TelemetryRecord& record,
                   bool partnerHolds, bool received, double dt) noexcept;
  void closePhase(PhaseAccumulator& phase) noexcept;
  PhaseAccumulator* phaseOfMachine(MachineKind machine) noexcept;
  bool phaseRunsNow(const PhaseAccumulator& phase, const TelemetryRecord& record) const noexcept;

  drivers::sim::TaskKind task_;
  ScoreThresholds thresholds_;
  int phaseCount_ = 0;
  PhaseAccumulator phases_[kMaxPhases];
  std::vector<TransitionEntry> transitions_;
  int droppedTransitions_ = 0;
  bool haveRecord_ = false;
  bool stoppedByOperator_ = false;
  double lastTime_ = 0.0;
  bool finished_ = false;
};

}  // namespace handover::app
