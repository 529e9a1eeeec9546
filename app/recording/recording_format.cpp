// The recording format shared by the writer and the reader: number codec, header cells, events,
// and the sidecar's JSON (see recording_format.hpp for the layout).
#include "app/recording/recording_format.hpp"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonValue>
#include <charconv>
#include <cmath>
#include <limits>

#ifndef HANDOVER_VERSION
#define HANDOVER_VERSION "unknown"
#endif

namespace handover::app {
namespace {

constexpr double kAnyNumber = 1e300;

QString text(const std::string& value) {
  return QString::fromStdString(value);
}

// JSON has no NaN/∞: those are written as the strings "NaN", "Inf", "-Inf".
QJsonValue jsonNumber(double value) {
  if (std::isnan(value)) return QStringLiteral("NaN");
  if (std::isinf(value)) return value > 0 ? QStringLiteral("Inf") : QStringLiteral("-Inf");
  return value;
}

double numberOrSpecial(const QJsonValue& value, const QString& file, const QString& key) {
  if (value.isDouble()) return value.toDouble();
  if (value.isString()) {
    const QString s = value.toString();
    if (s == QLatin1String("NaN")) return std::numeric_limits<double>::quiet_NaN();
    if (s == QLatin1String("Inf")) return std::numeric_limits<double>::infinity();
    if (s == QLatin1String("-Inf")) return -std::numeric_limits<double>::infinity();
  }
  throw RecordingError((file + QStringLiteral(": ") + key +
                        QStringLiteral(": expected a number (or \"NaN\", \"Inf\", \"-Inf\")"))
                           .toStdString());
}

RuntimeEvent::Kind eventKindFromName(const std::string& name, const JsonFields& fields) {
  for (const RuntimeEvent::Kind kind :
       {RuntimeEvent::Kind::Transition, RuntimeEvent::Kind::HoldEntered,
        RuntimeEvent::Kind::HoldCleared, RuntimeEvent::Kind::ParametersAdopted,
        RuntimeEvent::Kind::Finished, RuntimeEvent::Kind::StateOverdue}) {
    if (name == runtimeEventKindName(kind)) return kind;
  }
  fields.fail(QStringLiteral("kind"),
              QStringLiteral("unknown event kind \"") + text(name) + QStringLiteral("\""));
}

QJsonObject eventJson(const RecordedEvent& e) {
  QJsonObject json{{QStringLiteral("kind"), QLatin1String(runtimeEventKindName(e.kind))},
                   {QStringLiteral("time"), jsonNumber(e.time)},
                   {QStringLiteral("robot"), e.robot}};
  switch (e.kind) {
    case RuntimeEvent::Kind::Transition:
    case RuntimeEvent::Kind::StateOverdue: {
      json.insert(QStringLiteral("machine"), text(e.machine));
      json.insert(QStringLiteral("from"), text(e.from));
      json.insert(QStringLiteral("to"), text(e.to));
      json.insert(QStringLiteral("from_state"), e.fromState);
      json.insert(QStringLiteral("to_state"), e.toState);
      json.insert(QStringLiteral("guard"), text(e.guard));
      QJsonArray values;
      for (const auto& [name, value] : e.values) {
        values.append(QJsonObject{{QStringLiteral("name"), text(name)},
                                  {QStringLiteral("value"), jsonNumber(value)}});
      }
      json.insert(QStringLiteral("values"), values);
      break;
    }
    case RuntimeEvent::Kind::HoldEntered:
      json.insert(QStringLiteral("reason"), text(e.holdReason));
      if (!e.holdDetail.empty()) json.insert(QStringLiteral("detail"), text(e.holdDetail));
      break;
    case RuntimeEvent::Kind::ParametersAdopted:
      json.insert(QStringLiteral("parameter_version"), static_cast<double>(e.parameterVersion));
      break;
    case RuntimeEvent::Kind::HoldCleared:
    case RuntimeEvent::Kind::Finished:
      break;
  }
  return json;
}

RecordedEvent parseEvent(const JsonFields& f, const QString& file) {
  RecordedEvent e;
  e.kind = eventKindFromName(f.string(QStringLiteral("kind")), f);
  e.time = numberOrSpecial(f.object().value(QStringLiteral("time")), file,
                           f.keyPath(QStringLiteral("time")));
  e.robot = static_cast<int>(f.number(QStringLiteral("robot"), 0, kMaxRobots - 1));
  switch (e.kind) {
    case RuntimeEvent::Kind::Transition:
    case RuntimeEvent::Kind::StateOverdue: {
      e.machine = f.string(QStringLiteral("machine"));
      e.from = f.string(QStringLiteral("from"));
      e.to = f.string(QStringLiteral("to"));
      e.fromState = static_cast<int>(f.number(QStringLiteral("from_state"), 0, 255));
      e.toState = static_cast<int>(f.number(QStringLiteral("to_state"), 0, 255));
      e.guard = f.string(QStringLiteral("guard"));
      const QJsonArray values = f.array(QStringLiteral("values"));
      for (int i = 0; i < values.size(); ++i) {
        const JsonFields v = f.element(values, QStringLiteral("values"), i);
        e.values.emplace_back(v.string(QStringLiteral("name")),
                              numberOrSpecial(v.object().value(QStringLiteral("value")), file,
                                              v.keyPath(QStringLiteral("value"))));
      }
      break;
    }
    case RuntimeEvent::Kind::HoldEntered:
      e.holdReason = f.string(QStringLiteral("reason"));
      if (f.object().contains(QStringLiteral("detail"))) {
        e.holdDetail = f.string(QStringLiteral("detail"));
      }
      break;
    case RuntimeEvent::Kind::ParametersAdopted:
      e.parameterVersion = static_cast<std::uint32_t>(
          f.number(QStringLiteral("parameter_version"), 0, 4294967295.0));
      break;
    case RuntimeEvent::Kind::HoldCleared:
    case RuntimeEvent::Kind::Finished:
      break;
  }
  return e;
}

}  // namespace

void throwRecordingError(const QString& file, const std::string& what) {
  throw RecordingError(file.toStdString() + ": " + what);
}

const char* softwareVersion() {
  return HANDOVER_VERSION;
}

const char* runtimeEventKindName(RuntimeEvent::Kind kind) {
  switch (kind) {
    case RuntimeEvent::Kind::Transition:
      return "transition";
    case RuntimeEvent::Kind::HoldEntered:
      return "hold_entered";
    case RuntimeEvent::Kind::HoldCleared:
      return "hold_cleared";
    case RuntimeEvent::Kind::ParametersAdopted:
      return "parameters_adopted";
    case RuntimeEvent::Kind::Finished:
      return "finished";
    case RuntimeEvent::Kind::StateOverdue:
      return "state_overdue";
  }
  return "unknown";
}

RecordedEvent recordedTransition(const core::fsm::TransitionEvent& t, int robot) {
  RecordedEvent e;
  e.kind = RuntimeEvent::Kind::Transition;
  e.time = t.time;
  e.robot = robot;
  e.machine = t.machine != nullptr ? t.machine : "";
  e.from = t.from != nullptr ? t.from : "";
  e.to = t.to != nullptr ? t.to : "";
  e.fromState = t.fromState;
  e.toState = t.toState;
  e.guard = t.guard != nullptr ? t.guard : "";
  for (int i = 0; i < t.valueCount && i < core::fsm::TransitionEvent::kMaxValues; ++i) {
    const core::fsm::GuardValue& v = t.values[static_cast<std::size_t>(i)];
    e.values.emplace_back(v.name != nullptr ? v.name : "", v.value);
  }
  return e;
}

RecordedEvent recordedEvent(const RuntimeEvent& event) {
  RecordedEvent e;
  if (event.kind == RuntimeEvent::Kind::Transition ||
      event.kind == RuntimeEvent::Kind::StateOverdue) {
    e = recordedTransition(event.transition, event.robot);
  }
  e.kind = event.kind;
  e.time = event.time;
  e.robot = event.robot;
  if (event.kind == RuntimeEvent::Kind::HoldEntered ||
      event.kind == RuntimeEvent::Kind::HoldCleared) {
    e.holdReason = holdReasonName(event.reason);  // the sidecar keeps it for HoldEntered only
    if (event.kind == RuntimeEvent::Kind::HoldEntered && !event.sampleFault.ok()) {
      char detail[160];
      drivers::formatSampleFault(event.sampleFault, detail, sizeof detail);
      e.holdDetail = detail;
    }
  }
  if (event.kind == RuntimeEvent::Kind::ParametersAdopted) {
    e.parameterVersion = event.parameterVersion;
  }
  return e;
}

bool recordingColumnAddedLater(const std::string& columnName) {
  const std::size_t dot = columnName.find('.');
  const std::string base = dot == std::string::npos ? columnName : columnName.substr(dot + 1);
  return base == "grasping" || base == "rejected_sample";
}

QString sidecarPathFor(const QString& csvPath) {
  if (csvPath.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive)) {
    return csvPath.left(csvPath.size() - 4) + QStringLiteral(".json");
  }
  return csvPath + QStringLiteral(".json");
}

std::vector<std::string> csvHeaderCells(const std::vector<TelemetryColumn>& columns) {
  std::vector<std::string> cells;
  cells.reserve(columns.size());
  for (const TelemetryColumn& column : columns) {
    cells.push_back(column.name + " [" + column.unit + "]");
  }
  return cells;
}

void appendCsvNumber(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "NaN";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "Inf" : "-Inf";
    return;
  }
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

bool parseCsvNumber(const char* begin, const char* end, double& value) {
  if (begin == end) return false;
  if (*begin == '+') return false;  // never written; from_chars would reject it anyway
  const std::from_chars_result result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

QJsonObject sidecarJson(const RunMetadata& metadata, const std::vector<RecordedEvent>& events,
                        const RecordingSummary& summary, const QString& csvFileName) {
  QJsonObject parameters;
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    parameters.insert(QString::fromUtf8(binding.key.data(), static_cast<int>(binding.key.size())),
                      metadata.parameters.*binding.member);
  }
  QJsonArray robots;
  for (const RobotRunInfo& robot : metadata.robots) {
    QJsonArray machines;
    for (const std::string& machine : robot.machines) machines.append(text(machine));
    QJsonObject entry{{QStringLiteral("machines"), machines},
                      {QStringLiteral("robot"), text(robot.robot)},
                      {QStringLiteral("mu"), robot.mu},
                      {QStringLiteral("delta"), robot.delta},
                      {QStringLiteral("viscous_per_area"), robot.viscousPerArea},
                      {QStringLiteral("sigma1"), robot.sigma1},
                      {QStringLiteral("finger_offset"), robot.fingerOffset},
                      {QStringLiteral("initial_grip_reference"), robot.initialGripReference}};
    if (std::isfinite(robot.gripperMaxForce)) {
      entry.insert(QStringLiteral("gripper_max_force"), robot.gripperMaxForce);
    }
    if (std::isfinite(robot.fingertipForceRange) && std::isfinite(robot.fingertipTorqueRange)) {
      entry.insert(QStringLiteral("fingertip_force_range"), robot.fingertipForceRange);
      entry.insert(QStringLiteral("fingertip_torque_range"), robot.fingertipTorqueRange);
    }
    entry.insert(QStringLiteral("centre_of_gravity_in_grasp"),
                 QJsonArray{robot.centreOfGravityInGrasp[0], robot.centreOfGravityInGrasp[1],
                            robot.centreOfGravityInGrasp[2]});
    if (std::isfinite(robot.plantMu)) {
      // What the world's pad really was (the controller's belief is above).
      QJsonObject plant{{QStringLiteral("mu"), robot.plantMu},
                        {QStringLiteral("delta"), robot.plantDelta},
                        {QStringLiteral("viscous_per_area"), robot.plantViscousPerArea},
                        {QStringLiteral("viscous_saturation"), robot.plantViscousSaturation}};
      if (std::isfinite(robot.plantBristleStiffnessPerArea)) {
        plant.insert(QStringLiteral("bristle_stiffness_per_area"),
                     robot.plantBristleStiffnessPerArea);
      }
      entry.insert(QStringLiteral("plant"), plant);
    }
    robots.append(entry);
  }
  QJsonArray eventArray;
  for (const RecordedEvent& event : events) eventArray.append(eventJson(event));
  return QJsonObject{
      {QStringLiteral("format"), QStringLiteral("handover-recording")},
      {QStringLiteral("format_version"), kRecordingFormatVersion},
      {QStringLiteral("software_version"), QLatin1String(softwareVersion())},
      {QStringLiteral("created"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
      {QStringLiteral("csv"), csvFileName},
      {QStringLiteral("scenario"),
       QJsonObject{{QStringLiteral("name"), text(metadata.scenarioName)},
                   {QStringLiteral("file"), text(metadata.scenarioFile)}}},
      {QStringLiteral("task"), text(metadata.task)},
      {QStringLiteral("object"), text(metadata.object)},
      {QStringLiteral("robot_count"), metadata.robotCount},
      {QStringLiteral("period"), metadata.period},
      {QStringLiteral("carry_pause"), metadata.carryPause},
      {QStringLiteral("parameters"), parameters},
      {QStringLiteral("robots"), robots},
      {QStringLiteral("events"), eventArray},
      {QStringLiteral("rows"), static_cast<double>(summary.rowsWritten)},
      {QStringLiteral("dropped_rows"), static_cast<double>(summary.droppedRows)},
      {QStringLiteral("dropped_events"), static_cast<double>(summary.droppedEvents)},
      {QStringLiteral("complete"), summary.complete},
      {QStringLiteral("ended_normally"), summary.endedNormally},
  };
}

Sidecar parseSidecar(const QJsonObject& json, const QString& file) {
  try {
    const JsonFields f(file, QString(), json);
    Sidecar s;
    if (f.string(QStringLiteral("format")) != "handover-recording") {
      f.fail(QStringLiteral("format"), QStringLiteral("is not \"handover-recording\""));
    }
    s.formatVersion =
        static_cast<int>(f.number(QStringLiteral("format_version"), 1, kRecordingFormatVersion));
    s.softwareVersion = f.string(QStringLiteral("software_version"));
    s.created = f.string(QStringLiteral("created"));
    RunMetadata& m = s.metadata;
    const JsonFields scenario = f.child(QStringLiteral("scenario"));
    m.scenarioName = scenario.string(QStringLiteral("name"));
    m.scenarioFile = scenario.string(QStringLiteral("file"));
    m.task = f.string(QStringLiteral("task"));
    m.object = f.string(QStringLiteral("object"));
    m.robotCount = static_cast<int>(f.number(QStringLiteral("robot_count"), 1, kMaxRobots));
    m.period = f.number(QStringLiteral("period"), 1e-6, 10.0);
    m.carryPause = f.optionalNumber(QStringLiteral("carry_pause"), 0.0, 3600.0, 2.0);
    // A key the sidecar lacks was added after the recording was made: its default is used (and
    // listed); a key that is there must be a number.
    const JsonFields parameters = f.child(QStringLiteral("parameters"));
    const core::ControlParameters defaults;
    for (const core::ParameterBinding& binding : core::parameterBindings()) {
      const QString key =
          QString::fromUtf8(binding.key.data(), static_cast<int>(binding.key.size()));
      if (parameters.has(key)) {
        m.parameters.*binding.member = parameters.number(key, -kAnyNumber, kAnyNumber);
      } else {
        m.parameters.*binding.member = defaults.*binding.member;
        m.defaultedParameters.emplace_back(binding.key);
      }
    }
    const QJsonArray robots = f.array(QStringLiteral("robots"));
    if (robots.size() != m.robotCount) {
      f.fail(QStringLiteral("robots"), QStringLiteral("has ") + QString::number(robots.size()) +
                                           QStringLiteral(" entries, robot_count is ") +
                                           QString::number(m.robotCount));
    }
    for (int i = 0; i < robots.size(); ++i) {
      const JsonFields r = f.element(robots, QStringLiteral("robots"), i);
      RobotRunInfo info;
      const QJsonArray machines = r.array(QStringLiteral("machines"));
      for (int k = 0; k < machines.size(); ++k) {
        const std::string name = machines.at(k).toString().toStdString();
        if (name != kMachineH2r && name != kMachineR2h && name != kMachineR2rGiver &&
            name != kMachineR2rReceiver) {
          r.fail(QStringLiteral("machines[") + QString::number(k) + QLatin1Char(']'),
                 QStringLiteral("unknown machine; allowed: H2R, R2H, R2R giver, R2R receiver"));
        }
        info.machines.push_back(name);
      }
      info.robot = r.string(QStringLiteral("robot"));
      info.mu = r.number(QStringLiteral("mu"), 1e-6, kAnyNumber);
      info.delta = r.number(QStringLiteral("delta"), 1e-9, kAnyNumber);
      info.viscousPerArea = r.number(QStringLiteral("viscous_per_area"), 0.0, kAnyNumber);
      info.sigma1 = r.optionalNumber(QStringLiteral("sigma1"), 0.0, kAnyNumber, 0.0);
      if (r.has(QStringLiteral("plant"))) {
        const JsonFields plant = r.child(QStringLiteral("plant"));
        info.plantMu = plant.number(QStringLiteral("mu"), 0.0, kAnyNumber);
        info.plantDelta = plant.number(QStringLiteral("delta"), 0.0, kAnyNumber);
        info.plantViscousPerArea =
            plant.number(QStringLiteral("viscous_per_area"), 0.0, kAnyNumber);
        info.plantViscousSaturation =
            plant.number(QStringLiteral("viscous_saturation"), 0.0, kAnyNumber);
        // Optional: older sidecars do not have it (the plant's default then).
        info.plantBristleStiffnessPerArea =
            plant.optionalNumber(QStringLiteral("bristle_stiffness_per_area"), 0.0, kAnyNumber,
                                 std::numeric_limits<double>::quiet_NaN());
      }
      info.fingerOffset = r.number(QStringLiteral("finger_offset"), 0.0, kAnyNumber);
      info.initialGripReference =
          r.number(QStringLiteral("initial_grip_reference"), 0.0, kAnyNumber);
      info.gripperMaxForce = r.optionalNumber(QStringLiteral("gripper_max_force"), 0.0, kAnyNumber,
                                              info.gripperMaxForce);
      info.fingertipForceRange = r.optionalNumber(QStringLiteral("fingertip_force_range"), 0.0,
                                                  kAnyNumber, info.fingertipForceRange);
      info.fingertipTorqueRange = r.optionalNumber(QStringLiteral("fingertip_torque_range"), 0.0,
                                                   kAnyNumber, info.fingertipTorqueRange);
      if (r.has(QStringLiteral("centre_of_gravity_in_grasp"))) {
        const QString key = QStringLiteral("centre_of_gravity_in_grasp");
        const QJsonArray cog = r.array(key);
        if (cog.size() != 3) r.fail(key, QStringLiteral("needs 3 numbers (x, y, z in m)"));
        for (int k = 0; k < 3; ++k) {
          info.centreOfGravityInGrasp[static_cast<std::size_t>(k)] =
              r.arrayNumber(cog, key, k, -kAnyNumber, kAnyNumber);
        }
      }
      m.robots.push_back(std::move(info));
    }
    const QJsonArray events = f.array(QStringLiteral("events"));
    for (int i = 0; i < events.size(); ++i) {
      s.events.push_back(parseEvent(f.element(events, QStringLiteral("events"), i), file));
    }
    s.summary.rowsWritten = static_cast<std::uint64_t>(f.number(QStringLiteral("rows"), 0, 9e15));
    s.summary.droppedRows =
        static_cast<std::uint64_t>(f.number(QStringLiteral("dropped_rows"), 0, 9e15));
    s.summary.droppedEvents =
        static_cast<std::uint64_t>(f.number(QStringLiteral("dropped_events"), 0, 9e15));
    s.summary.complete = f.boolean(QStringLiteral("complete"));
    s.summary.endedNormally = f.boolean(QStringLiteral("ended_normally"));
    return s;
  } catch (const RecordingError&) {
    throw;
  } catch (const ConfigError& error) {
    throw RecordingError(std::string("recording sidecar ") + error.what());
  }
}

}  // namespace handover::app
