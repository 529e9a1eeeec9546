// Recording headless runs: metadata from the scenario, one writer per run, write errors kept out
// of the tick path and reported at the end of the run.
#include "app/headless/recording_observer.hpp"

#include "app/task/sim_handover_task.hpp"

#include <QDir>
#include <QFileInfo>
#include <exception>

namespace handover::app {

RunMetadata recordingMetadata(const drivers::sim::ScenarioSpec& scenario,
                              const core::ControlParameters& parameters,
                              const QString& scenarioFile) {
  using drivers::sim::TaskKind;
  RunMetadata m;
  m.scenarioName = scenario.name;
  m.scenarioFile = scenarioFile.toStdString();
  m.task = drivers::sim::taskKindName(scenario.task);
  m.object = scenario.object.id;
  m.robotCount = std::min<int>(static_cast<int>(scenario.robots.size()), kMaxRobots);
  m.period = 1.0 / parameters.loopRate;
  m.parameters = parameters;
  m.carryPause = SimTaskOptions{}.carryPause;
  for (int i = 0; i < m.robotCount; ++i) {
    const drivers::sim::RobotSpec& spec = scenario.robots[static_cast<std::size_t>(i)];
    RobotRunInfo robot;
    switch (scenario.task) {
      case TaskKind::H2R:
        robot.machines = {kMachineH2r};
        break;
      case TaskKind::R2H:
        robot.machines = {kMachineR2h};
        break;
      case TaskKind::H2RThenR2H:
        robot.machines = {kMachineH2r, kMachineR2h};
        break;
      case TaskKind::R2R:
        robot.machines = {i == 0 ? kMachineR2rReceiver : kMachineR2rGiver};
        break;
    }
    robot.robot = spec.robot;
    robot.mu = spec.belief.mu;  // what the controller believed
    robot.delta = spec.belief.delta;
    robot.viscousPerArea = spec.belief.viscousPerArea;
    robot.sigma1 = spec.belief.sigma1;
    robot.plantMu = spec.pad.friction;  // what the world was
    robot.plantDelta = spec.pad.radiusScale;
    robot.plantViscousPerArea = spec.pad.viscousPerArea;
    robot.plantViscousSaturation = spec.pad.viscousSaturation;
    robot.plantBristleStiffnessPerArea = spec.pad.bristleStiffnessPerArea;
    const RobotControllerConfig controller = simControllerConfig(scenario, i);
    robot.fingerOffset = controller.objectWidth;
    robot.initialGripReference = controller.initialGrip;
    robot.gripperMaxForce = controller.gripperMaxForce;
    robot.fingertipForceRange = controller.sampleLimits.fingertipForce;
    robot.fingertipTorqueRange = controller.sampleLimits.fingertipTorque;
    for (int k = 0; k < 3; ++k) {
      robot.centreOfGravityInGrasp[static_cast<std::size_t>(k)] =
          controller.centreOfGravityInGrasp[k];
    }
    m.robots.push_back(robot);
  }
  return m;
}

QString recordingPathFor(const RunObserverRequest& request) {
  if (request.runCount <= 1) return request.recordPath;
  const QFileInfo info(request.recordPath);
  const QString suffix = info.completeSuffix().isEmpty()
                             ? QStringLiteral(".csv")
                             : QStringLiteral(".") + info.completeSuffix();
  return info.dir().filePath(info.baseName() + QStringLiteral("_seed") +
                             QString::number(request.seed) + suffix);
}

RecordingObserver::RecordingObserver(QString csvPath, QString scenarioFile)
    : csvPath_(std::move(csvPath)), scenarioFile_(std::move(scenarioFile)) {}

void RecordingObserver::onRunStart(const drivers::sim::ScenarioSpec& scenario,
                                   const core::ControlParameters& parameters) {
  writer_ = std::make_unique<RecordingWriter>(
      csvPath_, recordingMetadata(scenario, parameters, scenarioFile_));
}

void RecordingObserver::onEvent(const RuntimeEvent& event) noexcept {
  if (!writer_ || !error_.empty()) return;
  try {
    writer_->appendEvent(event);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void RecordingObserver::onRecord(const TelemetryRecord& record) noexcept {
  if (!writer_ || !error_.empty()) return;
  try {
    writer_->append(record);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void RecordingObserver::onRunEnd(const RunMetrics& /*metrics*/) {
  if (!writer_) return;
  if (error_.empty()) {
    try {
      writer_->finish(true);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  if (!error_.empty()) throw RecordingError(error_);
}

RunObserverFactory recordingObserverFactory() {
  return [](const RunObserverRequest& request) -> std::unique_ptr<RunObserver> {
    return std::make_unique<RecordingObserver>(recordingPathFor(request), request.scenarioFile);
  };
}

}  // namespace handover::app
