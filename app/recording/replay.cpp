// Replaying a recording open loop: per robot a RobotController fed with the recorded sensor
// signals, arm motions completed after the time the recorded arm took for the same motion, and
// the comparison of replayed with recorded transitions.
#include "app/recording/replay.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

namespace handover::app {
namespace {

Eigen::Matrix3d worldFromGrasp(const RobotTelemetry& robot) {
  Eigen::Quaterniond q(robot.armOrientation[0], robot.armOrientation[1], robot.armOrientation[2],
                       robot.armOrientation[3]);
  const double norm = q.norm();
  if (!(norm > 1e-9) || !std::isfinite(norm)) return Eigen::Matrix3d::Identity();
  q.coeffs() /= norm;
  return q.toRotationMatrix();
}

core::Wrench fingerWrench(const RobotTelemetry& robot, int finger) {
  core::Wrench w;
  const double* v = robot.wrench[finger];
  w.force = Eigen::Vector3d(v[0], v[1], v[2]);
  w.torque = Eigen::Vector3d(v[3], v[4], v[5]);
  return w;
}

Eigen::Vector3d vector3(const double (&v)[3]) {
  return {v[0], v[1], v[2]};
}

// A recorded relative arm motion: the row its id was first commanded and the row the arm first
// reported it complete (−1: never).
struct RecordedMotion {
  long issueRow = 0;
  long completeRow = -1;
  std::uint8_t kind = 0;
  std::uint32_t id = 0;
};

std::vector<RecordedMotion> recordedMotions(const std::vector<TelemetryRecord>& records,
                                            int robot) {
  std::vector<RecordedMotion> motions;
  for (std::size_t row = 0; row < records.size(); ++row) {
    const RobotTelemetry& r = records[row].robots[robot];
    if (r.completedMotionId != 0) {
      for (RecordedMotion& m : motions) {
        if (m.id == r.completedMotionId && m.completeRow < 0)
          m.completeRow = static_cast<long>(row);
      }
    }
    if (r.armMotionId != 0) {
      const bool known = std::any_of(motions.begin(), motions.end(), [&](const RecordedMotion& m) {
        return m.id == r.armMotionId;
      });
      if (!known) motions.push_back({static_cast<long>(row), -1, r.armMotion, r.armMotionId});
    }
  }
  return motions;
}

// The replayed arm: the k-th replayed relative motion takes as many rows as the k-th recorded
// one (same kind), else its nominal duration (twice for a cue). A motion no longer commanded
// before it completed was stopped: it never completes (as a real arm).
class ReplayArm {
 public:
  ReplayArm(std::vector<RecordedMotion> recorded, double period)
      : recorded_(std::move(recorded)), period_(period) {}

  std::uint32_t completedAt(long row) {
    if (runningId_ != 0 && completeRow_ >= 0 && row >= completeRow_) {
      completed_ = runningId_;
      runningId_ = 0;
    }
    return completed_;
  }

  void command(const core::fsm::ArmDirective& arm, long row) {
    if (!arm.isRelativeMotion() || arm.motionId == 0) {
      runningId_ = 0;
      return;
    }
    if (arm.motionId == runningId_ || arm.motionId == completed_) return;
    runningId_ = arm.motionId;
    const std::size_t k = issued_++;
    if (k < recorded_.size() && recorded_[k].kind == static_cast<std::uint8_t>(arm.kind)) {
      const RecordedMotion& m = recorded_[k];
      completeRow_ = m.completeRow < 0 ? -1 : row + (m.completeRow - m.issueRow);
    } else {
      const double duration = arm.duration * (arm.returnToStart ? 2.0 : 1.0);
      completeRow_ = row + 1 + static_cast<long>(std::ceil(duration / period_ - 1e-9));
    }
  }

 private:
  std::vector<RecordedMotion> recorded_;
  double period_;
  std::size_t issued_ = 0;
  std::uint32_t runningId_ = 0;
  long completeRow_ = -1;
  std::uint32_t completed_ = 0;
};

std::string formatTime(double t) {
  if (std::isnan(t)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", t);
  return buffer;
}

}  // namespace

const char* comparisonStatusName(TransitionComparison::Status status) {
  switch (status) {
    case TransitionComparison::Status::Same:
      return "same";
    case TransitionComparison::Status::Moved:
      return "moved";
    case TransitionComparison::Status::Appeared:
      return "appeared";
    case TransitionComparison::Status::Disappeared:
      return "disappeared";
  }
  return "unknown";
}

RobotControllerConfig recordedControllerConfig(const RunMetadata& metadata, int robot) {
  const RobotRunInfo& info = metadata.robots[static_cast<std::size_t>(robot)];
  RobotControllerConfig config;
  config.machine =
      info.machines.empty() ? MachineKind::None : machineKindFromName(info.machines.front());
  config.presentAfterReceiving = info.machines.size() > 1 && info.machines[0] == kMachineH2r &&
                                 info.machines[1] == kMachineR2h;
  config.carryPause = metadata.carryPause;
  config.mu = info.mu;
  config.delta = info.delta;
  config.viscousPerArea = info.viscousPerArea;
  config.sigma1 = info.sigma1;
  config.objectWidth = info.fingerOffset;
  config.gripperMaxForce = info.gripperMaxForce;
  // The fingertips' range from the recorded gripper (WSG's 80 N where a sidecar has none).
  config.sampleLimits = drivers::sampleLimitsForGripper(
      std::isfinite(info.gripperMaxForce) ? info.gripperMaxForce : 80.0);
  if (std::isfinite(info.fingertipForceRange)) {
    config.sampleLimits.fingertipForce = info.fingertipForceRange;
  }
  if (std::isfinite(info.fingertipTorqueRange)) {
    config.sampleLimits.fingertipTorque = info.fingertipTorqueRange;
  }
  config.initialGrip = info.initialGripReference;
  config.centreOfGravityInGrasp =
      Eigen::Vector3d(info.centreOfGravityInGrasp[0], info.centreOfGravityInGrasp[1],
                      info.centreOfGravityInGrasp[2]);
  return config;
}

// The ports of a recorded row: what the devices reported at that tick.
struct RecordedRobot::RowPorts {
  struct Sensors final : drivers::FingertipSensorPort {
    const RobotTelemetry* row = nullptr;
    drivers::FingertipSample latest() const override {
      drivers::FingertipSample sample;
      sample.stamp = row->sensorStamp;
      sample.sequence = row->sensorSequence;
      sample.fingers = {fingerWrench(*row, 0), fingerWrench(*row, 1)};
      sample.status = static_cast<drivers::DeviceStatus>(row->sensorStatus);
      return sample;
    }
  };
  struct Gripper final : drivers::GripperPort {
    const RobotTelemetry* row = nullptr;
    double fallbackWidth = 0.05;
    bool fault = false;
    void command(const drivers::GripperCommand&) override {}  // open loop: nothing acts
    drivers::GripperState state() const override {
      drivers::GripperState state;
      // The opening of the row (the sidecar's object width where a recording has none).
      state.width = std::isfinite(row->gripperWidth) ? row->gripperWidth : fallbackWidth;
      state.measuredForce = row->gripperMeasuredForce;
      state.status = fault ? drivers::DeviceStatus::Fault : drivers::DeviceStatus::Ok;
      return state;
    }
  };
  struct Arm final : drivers::ArmPort {
    const RobotTelemetry* row = nullptr;
    void command(const drivers::ArmCommand&) override {}  // the replayed arm is ReplayArm
    drivers::ArmState state() const override {
      drivers::ArmState state;
      state.pose.linear() = worldFromGrasp(*row);
      state.pose.translation() = vector3(row->armPosition);
      state.completedMotionId = row->completedMotionId;
      return state;
    }
  };
  Sensors sensors;
  Gripper gripper;
  Arm arm;
};

RecordedRobot::RecordedRobot(std::shared_ptr<const core::LimitSurfaceCurves> curves,
                             const core::ControlParameters& parameters, const RunMetadata& metadata,
                             int robot)
    : ports_(std::make_unique<RowPorts>()) {
  const RobotControllerConfig config = recordedControllerConfig(metadata, robot);
  ports_->gripper.fallbackWidth = config.objectWidth;
  controller_ = std::make_unique<RobotController>(robot, std::move(curves), parameters, config,
                                                  ports_->sensors, ports_->gripper, ports_->arm);
}

RecordedRobot::~RecordedRobot() = default;

const core::fsm::FsmOutput& RecordedRobot::step(RobotTelemetry& row, double time, double period) {
  // The ports read a copy: the controller writes its columns into `row` as it goes.
  const RobotTelemetry recorded = row;
  ports_->sensors.row = &recorded;
  ports_->gripper.row = &recorded;
  ports_->arm.row = &recorded;
  const auto hold = static_cast<HoldReason>(recorded.holdReason);
  ports_->gripper.fault = hold == HoldReason::DeviceFault;
  ControllerTickInputs inputs;
  inputs.time = time;
  inputs.period = period;
  inputs.operatorHold = hold == HoldReason::Operator;
  inputs.emergencyStop = hold == HoldReason::EmergencyStop;
  inputs.deadlineMissStreak = hold == HoldReason::DeadlineMisses ? inputs.deadlineMissLimit : 0;
  inputs.servoAvailable = recorded.visionValid;
  inputs.servoErrorNorm = recorded.servoError;
  inputs.servoTrajectoryEnded = recorded.servoTrajectoryEnded;
  events_ = ControllerEvents{};
  return controller_->step(inputs, row, events_);
}

ReplayOptions recordedReplayOptions(const Recording& recording) {
  ReplayOptions options;
  options.parameters = recording.parameters();
  return options;
}

ReplayResult replayRecording(const Recording& recording, const ReplayOptions& options) {
  const RunMetadata& metadata = recording.metadata();
  if (recording.records.empty()) {
    throw RecordingError(recording.csvPath.toStdString() + ": no rows to replay");
  }
  ReplayResult result;
  result.recordedTransitions = recording.transitions();
  result.notes.push_back(
      "open loop: the recorded plant and partner do not react to the replayed commands; after "
      "the first transition that moves, the replayed signals are still the recorded ones");
  for (const std::string& key : metadata.defaultedParameters) {
    result.notes.push_back("parameter " + key +
                           " is not in this recording (made before it existed): replayed with "
                           "its default");
  }
  for (const core::ParameterBinding& b : core::parameterBindings()) {
    const double before = recording.parameters().*b.member;
    const double after = options.parameters.*b.member;
    if (before != after) {
      char line[160];
      std::snprintf(line, sizeof line, "parameter %.*s: %g -> %g", static_cast<int>(b.key.size()),
                    b.key.data(), before, after);
      result.notes.emplace_back(line);
    }
  }
  for (const std::string& warning : recording.warnings) {
    result.notes.push_back("recording: " + warning);
  }

  const auto curves =
      std::make_shared<const core::LimitSurfaceCurves>(options.parameters.pressureExponent);
  const double period = metadata.period;
  std::vector<std::unique_ptr<RecordedRobot>> robots;
  std::vector<ReplayArm> arms;
  for (int i = 0; i < metadata.robotCount; ++i) {
    const RobotRunInfo& info = metadata.robots[static_cast<std::size_t>(i)];
    if (info.machines.empty()) {
      throw RecordingError(recording.sidecarPath.toStdString() + ": robots[" + std::to_string(i) +
                           "].machines is empty: nothing to replay");
    }
    robots.push_back(std::make_unique<RecordedRobot>(curves, options.parameters, metadata, i));
    arms.emplace_back(recordedMotions(recording.records, i), period);
  }

  result.records.reserve(recording.records.size());
  for (std::size_t row = 0; row < recording.records.size(); ++row) {
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
      result.cancelled = true;
      result.notes.push_back("cancelled after " + std::to_string(row) + " of " +
                             std::to_string(recording.records.size()) + " rows: nothing compared");
      return result;
    }
    TelemetryRecord record = recording.records[row];
    for (int i = 0; i < metadata.robotCount; ++i) {
      RobotTelemetry& robot = record.robots[i];
      robot.completedMotionId =
          arms[static_cast<std::size_t>(i)].completedAt(static_cast<long>(row));
      const core::fsm::FsmOutput& out =
          robots[static_cast<std::size_t>(i)]->step(robot, record.time, period);
      arms[static_cast<std::size_t>(i)].command(out.arm, static_cast<long>(row));
      if (out.transition)
        result.replayedTransitions.push_back(recordedTransition(*out.transition, i));
      const ControllerEvents& events = robots[static_cast<std::size_t>(i)]->lastEvents();
      for (int k = 0; k < events.count; ++k) {
        const RuntimeEvent& event = events.events[k];
        if (event.kind == RuntimeEvent::Kind::HoldEntered ||
            event.kind == RuntimeEvent::Kind::HoldCleared) {
          result.replayedHolds.push_back(recordedEvent(event));
        }
      }
    }
    result.records.push_back(record);
  }

  // Pair the n-th recorded and the n-th replayed occurrence of each (robot, machine, from, to).
  using Key = std::tuple<int, std::string, std::string, std::string>;
  std::map<Key, std::vector<const RecordedEvent*>> recorded;
  std::map<Key, std::vector<const RecordedEvent*>> replayed;
  for (const RecordedEvent& e : result.recordedTransitions) {
    recorded[{e.robot, e.machine, e.from, e.to}].push_back(&e);
  }
  for (const RecordedEvent& e : result.replayedTransitions) {
    replayed[{e.robot, e.machine, e.from, e.to}].push_back(&e);
  }
  std::map<Key, bool> keys;
  for (const auto& [key, list] : recorded) keys[key] = true;
  for (const auto& [key, list] : replayed) keys[key] = true;
  for (const auto& [key, unused] : keys) {
    const auto& a = recorded[key];
    const auto& b = replayed[key];
    for (std::size_t n = 0; n < std::max(a.size(), b.size()); ++n) {
      TransitionComparison c;
      c.robot = std::get<0>(key);
      c.machine = std::get<1>(key);
      c.from = std::get<2>(key);
      c.to = std::get<3>(key);
      c.occurrence = static_cast<int>(n);
      c.recordedTime = n < a.size() ? a[n]->time : kNaN;
      c.replayedTime = n < b.size() ? b[n]->time : kNaN;
      c.guard = n < b.size() ? b[n]->guard : a[n]->guard;
      c.shift = c.replayedTime - c.recordedTime;
      if (n >= b.size()) {
        c.status = TransitionComparison::Status::Disappeared;
        ++result.disappeared;
      } else if (n >= a.size()) {
        c.status = TransitionComparison::Status::Appeared;
        ++result.appeared;
      } else if (std::abs(c.shift) < 0.5 * period) {
        c.status = TransitionComparison::Status::Same;
      } else {
        c.status = TransitionComparison::Status::Moved;
        ++result.moved;
      }
      result.comparison.push_back(c);
    }
  }
  const auto firstTime = [](const TransitionComparison& c) {
    return std::isnan(c.recordedTime)   ? c.replayedTime
           : std::isnan(c.replayedTime) ? c.recordedTime
                                        : std::min(c.recordedTime, c.replayedTime);
  };
  std::stable_sort(result.comparison.begin(), result.comparison.end(),
                   [&](const TransitionComparison& x, const TransitionComparison& y) {
                     return firstTime(x) < firstTime(y);
                   });
  return result;
}

std::string formatReplayReport(const ReplayResult& result) {
  std::string out = "Replay report\n";
  for (const std::string& note : result.notes) out += "  note: " + note + "\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "  transitions: %zu recorded, %zu replayed; %d moved, %d appeared, %d "
                "disappeared\n",
                result.recordedTransitions.size(), result.replayedTransitions.size(), result.moved,
                result.appeared, result.disappeared);
  out += line;
  for (const RecordedEvent& hold : result.replayedHolds) {
    std::snprintf(line, sizeof line, "  hold: robot %d at %s s %s %s%s%s\n", hold.robot,
                  formatTime(hold.time).c_str(),
                  hold.kind == RuntimeEvent::Kind::HoldEntered ? "entered" : "cleared",
                  hold.holdReason.c_str(), hold.holdDetail.empty() ? "" : ": ",
                  hold.holdDetail.c_str());
    out += line;
  }
  out +=
      "  robot machine        transition            guard              recorded   replayed  "
      "   shift  status\n";
  for (const TransitionComparison& c : result.comparison) {
    const std::string transition = c.from + " -> " + c.to;
    const std::string shift = std::isnan(c.shift) ? std::string("-") : formatTime(c.shift);
    std::snprintf(line, sizeof line, "  %5d %-14s %-21s %-18s %8s s %8s s %8s s  %s\n", c.robot,
                  c.machine.c_str(), transition.c_str(), c.guard.c_str(),
                  formatTime(c.recordedTime).c_str(), formatTime(c.replayedTime).c_str(),
                  shift.c_str(), comparisonStatusName(c.status));
    out += line;
  }
  return out;
}

}  // namespace handover::app
