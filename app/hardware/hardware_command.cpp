// The --hardware command (hardware_command.hpp).
#include "app/hardware/hardware_command.hpp"

#include <QDir>
#include <QFileInfo>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "app/config/parameter_schema.hpp"
#include "app/hardware/hardware_rig.hpp"
#include "app/recording/recording_writer.hpp"
#include "app/runtime/worker.hpp"

namespace handover::app {
namespace {

constexpr const char* kUsage =
    "usage: handover-studio [--headless] --hardware PROFILE [--set key=value ...]\n"
    "                       [--record FILE] [--connect-timeout S] [--deadline-miss-limit N]\n"
    "                       [--resources DIR]\n"
    "\n"
    "  --hardware PROFILE  hardware profile (resources/hardware/*.json): the devices, their\n"
    "                      addresses and limits, Table 1 per robot\n"
    "  --set key=value     override a parameter of resources/parameters.json\n"
    "  --record FILE       record the run (CSV + JSON sidecar; a camera's frames in\n"
    "                      FILE without .csv + .frames/, which a folder camera replays)\n"
    "  --connect-timeout S seconds to wait for every device before giving up (default 5)\n"
    "  --deadline-miss-limit N  missed loop deadlines in a row that put the task in its safe\n"
    "                      hold (default 5)\n"
    "exit status: 0 ran, 2 usage, configuration error, or a device that did not answer\n";

}  // namespace

int runHardwareCommand(const QStringList& arguments, const QString& defaultResources,
                       std::ostream& out, std::ostream& err) {
  QString profilePath, recordPath, resources = defaultResources;
  std::vector<std::string> assignments;
  double connectTimeout = 5.0;
  int deadlineMissLimit = WorkerOptions{}.deadlineMissLimit;
  for (int i = 0; i < arguments.size(); ++i) {
    const QString& a = arguments[i];
    const bool hasValue = i + 1 < arguments.size();
    if (a == QStringLiteral("--headless")) continue;
    if (a == QStringLiteral("--help") || a == QStringLiteral("-h")) {
      out << kUsage;
      return 0;
    }
    if (a == QStringLiteral("--hardware") && hasValue) {
      profilePath = arguments[++i];
    } else if (a == QStringLiteral("--set") && hasValue) {
      assignments.push_back(arguments[++i].toStdString());
    } else if (a == QStringLiteral("--record") && hasValue) {
      recordPath = arguments[++i];
    } else if (a == QStringLiteral("--resources") && hasValue) {
      resources = arguments[++i];
    } else if (a == QStringLiteral("--deadline-miss-limit") && hasValue) {
      bool ok = false;
      deadlineMissLimit = arguments[++i].toInt(&ok);
      if (!ok || deadlineMissLimit < 1) {
        err << "handover-studio: --deadline-miss-limit wants a whole number ≥ 1, got \""
            << arguments[i].toStdString() << "\"\n";
        return 2;
      }
    } else if (a == QStringLiteral("--connect-timeout") && hasValue) {
      bool ok = false;
      connectTimeout = arguments[++i].toDouble(&ok);
      if (!ok || !(connectTimeout > 0.0) || connectTimeout > 600.0) {
        err << "handover-studio: --connect-timeout wants seconds in (0, 600], got \""
            << arguments[i].toStdString() << "\"\n";
        return 2;
      }
    } else {
      err << "handover-studio: unknown or incomplete argument \"" << a.toStdString()
          << "\" for --hardware\n"
          << kUsage;
      return 2;
    }
  }
  if (profilePath.isEmpty()) {
    err << "handover-studio: --hardware needs a profile file\n" << kUsage;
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
