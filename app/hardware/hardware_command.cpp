// The --hardware command (hardware_command.hpp).
#include "app/hardware/hardware_command.hpp"

#include <QDir>
#include <QFileInfo>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "app/cli/command_line.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/hardware/hardware_rig.hpp"
#include "app/recording/recording_writer.hpp"
#include "app/runtime/worker.hpp"

namespace handover::app {
namespace {

// The command's options (--help is generated from them).
const CommandSpec& hardwareCommand() {
  static const CommandSpec spec{
      QStringLiteral("--hardware"),
      {QStringLiteral("[--headless] --hardware PROFILE [--set key=value ...] [--record FILE]"),
       QStringLiteral("    [--connect-timeout S] [--deadline-miss-limit N]"),
       QStringLiteral("    [--sensor-silence-limit S] [--resources DIR]")},
      QStringLiteral("Runs the controller on the devices of a hardware profile without the "
                     "window; events and safe holds are printed as they happen."),
      {{QStringLiteral("hardware"), QStringLiteral("PROFILE"),
        QStringLiteral("hardware profile (resources/hardware/*.json): the devices, their "
                       "addresses and limits, Table 1 per robot")},
       {QStringLiteral("headless"), QString(), QStringLiteral("(the default for --hardware)")},
       {QStringLiteral("set"), QStringLiteral("key=value"),
        QStringLiteral("override a parameter of resources/parameters.json (repeatable)")},
       {QStringLiteral("record"), QStringLiteral("FILE"),
        QStringLiteral("record the run (CSV + JSON sidecar; a camera's frames in FILE without "
                       ".csv + .frames/, which a folder camera replays)")},
       {QStringLiteral("connect-timeout"), QStringLiteral("S"),
        QStringLiteral("seconds to wait for every device before giving up (default 5)")},
       {QStringLiteral("deadline-miss-limit"), QStringLiteral("N"),
        QStringLiteral("missed loop deadlines in a row that put the task in its safe hold "
                       "(default 5)")},
       {QStringLiteral("sensor-silence-limit"), QStringLiteral("S"),
        QStringLiteral("seconds without a new fingertip sample after which a sensor counts as "
                       "silent and the task holds the object, for every robot (default: the "
                       "profile's fingertips.silence_limit, 0.01)")},
       {QStringLiteral("resources"), QStringLiteral("DIR"),
        QStringLiteral("folder with parameters.json")}},
      0,
      QStringLiteral("exit status: 0 ran, 2 usage, configuration error, or a device that did not "
                     "answer\n")};
  return spec;
}

}  // namespace

int runHardwareCommand(const QStringList& arguments, const QString& defaultResources,
                       std::ostream& out, std::ostream& err) {
  if (asksForHelp(arguments)) {
    printCommandHelp(hardwareCommand(), out);
    return 0;
  }
  QString profilePath, recordPath, resources;
  std::vector<std::string> assignments;
  double connectTimeout = 5.0;
  int deadlineMissLimit = WorkerOptions{}.deadlineMissLimit;
  std::optional<double> silenceLimit;
  try {
    const ParsedCommand command = parseCommand(hardwareCommand(), arguments);
    profilePath = command.text(QStringLiteral("hardware"));
    recordPath = command.text(QStringLiteral("record"));
    resources = command.text(QStringLiteral("resources"), defaultResources);
    for (const QString& assignment : command.texts(QStringLiteral("set"))) {
      assignments.push_back(assignment.toStdString());
    }
    connectTimeout = command.number(QStringLiteral("connect-timeout"), 5.0, 0.001, 600.0);
    deadlineMissLimit = static_cast<int>(
        command.integer(QStringLiteral("deadline-miss-limit"), deadlineMissLimit, 1, 1000000));
    if (command.isSet(QStringLiteral("sensor-silence-limit"))) {
      silenceLimit = command.number(QStringLiteral("sensor-silence-limit"), 0.0, 0.002, 1.0);
    }
    if (profilePath.isEmpty()) {
      usageError(QStringLiteral("--hardware needs a profile file; try --hardware --help"));
    }
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }
  core::ControlParameters parameters;
  std::unique_ptr<HardwareRigTask> rig;
  HardwareProfile profile;
  try {
    const ParameterSchema schema =
        ParameterSchema::load(QDir(resources).filePath(QStringLiteral("parameters.json")));
    parameters = schema.defaults();
    schema.applyAssignments(parameters, assignments, QStringLiteral("--set"));
    profile = loadHardwareProfile(profilePath);
    if (silenceLimit) {
      for (HardwareRobotProfile& robot : profile.robots)
        robot.fingertips.silenceLimit = *silenceLimit;
    }
    rig = std::make_unique<HardwareRigTask>(profile, parameters);
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }
  if (!recordPath.isEmpty()) {
    try {
      rig->recordCameraFrames(cameraFramesFolderFor(recordPath.toStdString()));
    } catch (const std::exception& error) {
      err << "handover-studio: --record: " << error.what() << "\n";
      return 2;
    }
  }
  out << "hardware profile " << profile.name << " (" << profile.task << "): connecting to "
      << deviceCount(profile) << " devices…\n";
  const std::vector<std::string> problems = rig->connect(connectTimeout);
  if (!problems.empty()) {
    err << "handover-studio: the rig is not ready, the task does not start:\n";
    for (const std::string& problem : problems) err << "  " << problem << "\n";
    return 2;
  }
  for (const std::string& line : rig->deviceReport()) out << "  " << line << "\n";

  std::unique_ptr<RecordingWriter> writer;
  try {
    if (!recordPath.isEmpty()) {
      writer =
          std::make_unique<RecordingWriter>(recordPath, rigRecordingMetadata(profile, parameters));
    }
  } catch (const std::exception& error) {
    err << "handover-studio: --record: " << error.what() << "\n";
    return 2;
  }
  WorkerOptions options;
  options.rate = parameters.loopRate;
  options.mode = LoopMode::RealTime;
  options.deadlineMissLimit = deadlineMissLimit;
  Worker worker(*rig, options);
  worker.publishParameters(parameters, 1);
  worker.start();
  TelemetryRecord record;
  RuntimeEvent event;
  std::string recordError;
  const auto drain = [&] {
    while (worker.events().pop(event)) {
      if (writer && recordError.empty()) writer->appendEvent(event);
      if (event.kind == RuntimeEvent::Kind::Transition) {
        const RecordedEvent t = recordedTransition(event.transition, event.robot);
        char line[200];
        std::snprintf(line, sizeof line, "%8.3f s  robot %d  %s: %s -> %s (%s)\n", event.time,
                      event.robot, t.machine.c_str(), t.from.c_str(), t.to.c_str(),
                      t.guard.c_str());
        out << line << std::flush;
      } else if (event.kind == RuntimeEvent::Kind::HoldEntered) {
        const RecordedEvent hold = recordedEvent(event);
        out << "safe hold, robot " << int(event.robot) << ": " << hold.holdReason
            << (hold.holdDetail.empty() ? "" : " (" + hold.holdDetail + ")") << " — "
            << holdGripRule(event.reason) << "\n";
      } else if (event.kind == RuntimeEvent::Kind::StateOverdue) {
        char line[200];
        std::snprintf(line, sizeof line, "%8.3f s  robot %d  %s overdue: %.1f s in contact\n",
                      event.time, event.robot, event.transition.from,
                      event.transition.value("t_in_contact"));
        out << line << std::flush;
      }
    }
    while (worker.telemetry().pop(record)) {
      if (!writer || !recordError.empty()) continue;
      try {
        writer->append(record);
      } catch (const std::exception& error) {
        recordError = error.what();
      }
    }
  };
  while (!worker.finished()) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  worker.stop();
  drain();
  rig->stopDevices();  // the camera's recorded frames written to the end before the report
  const LoopStatistics statistics = worker.statistics();
  if (writer && recordError.empty()) {
    try {
      writer->finish(true, worker.telemetry().dropped(), worker.events().dropped());
    } catch (const std::exception& error) {
      recordError = error.what();
    }
  }
  for (const std::string& line : rig->deviceReport()) out << "  " << line << "\n";
  char summary[160];
  std::snprintf(summary, sizeof summary, "ran %.1f s: %llu ticks, %llu overruns\n", rig->time(),
                static_cast<unsigned long long>(statistics.ticks),
                static_cast<unsigned long long>(statistics.overruns));
  out << summary;
  if (!recordError.empty()) {
    err << "handover-studio: the recording stopped: " << recordError << "\n";
    return 2;
  }
  return 0;
}

}  // namespace handover::app
