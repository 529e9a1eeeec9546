// RunController: start/stop of a live run, the 60 Hz drain into the store and the log, the
// parameter versions, the live score.
#include "ui/model/run_controller.hpp"

#include <QFileInfo>
#include <cmath>
#include <exception>

namespace handover::ui {
namespace {

constexpr int kDrainIntervalMs = 16;  // ≈ 60 Hz

QString describe(const ParameterSet& parameters, const std::vector<ParameterDifference>& changes) {
  QStringList parts;
  for (const ParameterDifference& d : changes) {
    const app::ParameterSpec* spec = parameters.schema().find(d.key);
    const QString symbol =
        spec != nullptr ? QString::fromStdString(spec->symbol) : QString::fromStdString(d.key);
    const QString unit = spec != nullptr && spec->unit != "1"
                             ? QStringLiteral(" ") + QString::fromStdString(spec->unit)
                             : QString();
    parts << QStringLiteral("%1: %2 → %3%4")
                 .arg(symbol, QString::number(d.before, 'g', 6), QString::number(d.after, 'g', 6),
                      unit);
  }
  return parts.join(QStringLiteral("; "));
}

QString formatSeconds(double value) {
  return std::isfinite(value) ? QString::number(value, 'f', 2) + QStringLiteral(" s")
                              : QStringLiteral("—");
}

}  // namespace

RunController::RunController(SignalStore& store, EventLog& log, ParameterSet& parameters,
                             QObject* parent)
    : QObject(parent), store_(store), log_(log), parameters_(parameters) {
  timer_.setInterval(kDrainIntervalMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &RunController::drain);
  connect(&parameters_, &ParameterSet::changed, this, &RunController::onParametersChanged);
  wall_.start();
}

RunController::~RunController() {
  connectCancel_.store(true);
  if (connectThread_.joinable()) connectThread_.join();  // connect() returns at once
  if (state_ == State::Running) finishRun(false);
}

std::optional<QString> RunController::start(const drivers::sim::ScenarioSpec& scenario,
                                            const QString& label,
                                            const app::LiveRunOptions& options) {
  if (state_ == State::Running || state_ == State::Connecting)
    return QStringLiteral("a run is going: stop it first");
  const core::ControlParameters parameters = parameters_.values();
  std::unique_ptr<app::LiveRun> run;
  try {
    if (!curves_ || curvesExponent_ != parameters.pressureExponent) {
      curves_ = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
      curvesExponent_ = parameters.pressureExponent;
    }
    run = std::make_unique<app::LiveRun>(scenario, parameters, curves_, options);
  } catch (const std::exception& error) {
    return QString::fromUtf8(error.what());
  }
  begin(std::move(run), scenario.task, label, options);
  return std::nullopt;
}

std::optional<QString> RunController::startHardware(const app::HardwareProfile& profile,
                                                    const QString& label,
                                                    const app::LiveRunOptions& options,
                                                    double connectTimeout) {
  if (state_ == State::Running) return QStringLiteral("a run is going: stop it first");
  if (state_ == State::Connecting) return QStringLiteral("the rig is still connecting");
  if (connectThread_.joinable()) connectThread_.join();
  const core::ControlParameters parameters = parameters_.values();
  try {
    if (!curves_ || curvesExponent_ != parameters.pressureExponent) {
      curves_ = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
      curvesExponent_ = parameters.pressureExponent;
    }
    pendingRig_ = std::make_unique<app::HardwareRigTask>(profile, parameters, curves_);
    if (!options.recordPath.isEmpty()) {
      pendingRig_->recordCameraFrames(app::cameraFramesFolderFor(options.recordPath.toStdString()));
    }
  } catch (const std::exception& error) {
    return QString::fromUtf8(error.what());
  }
  pendingProfile_ = profile;
  pendingOptions_ = options;
  pendingLabel_ = label;
  connectCancelled_ = false;
  LogEntry connecting;
  connecting.text = QStringLiteral("connecting to the rig %1: %2 device(s), up to %3 s in all")
                        .arg(label)
                        .arg(app::deviceCount(profile))
                        .arg(connectTimeout, 0, 'g', 3);
  log_.clear();
  log_.add(connecting);
  state_ = State::Connecting;
  emit stateChanged();
  app::HardwareRigTask* rig = pendingRig_.get();
  connectCancel_.store(false);
  connectThread_ = std::thread([this, rig, connectTimeout] {
    std::vector<std::string> problems;
    try {
      problems = rig->connect(connectTimeout, &connectCancel_);
    } catch (const std::exception& error) {
      problems.push_back(std::string("the rig: ") + error.what());
    }
    QMetaObject::invokeMethod(
        this, [this, problems = std::move(problems)] { onRigConnected(problems); },
        Qt::QueuedConnection);
  });
  return std::nullopt;
}

void RunController::onRigConnected(const std::vector<std::string>& problems) {
  if (connectThread_.joinable()) connectThread_.join();
  if (state_ != State::Connecting) return;
  std::unique_ptr<app::HardwareRigTask> rig = std::move(pendingRig_);
  const auto refuse = [this](const QString& text) {
    state_ = State::Idle;
    emit stateChanged();
    emit message(text);
  };
  if (connectCancelled_) {
    LogEntry cancelled;
    cancelled.text = QStringLiteral("connecting cancelled by the operator; nothing started");
    log_.add(cancelled);
    refuse(cancelled.text);
    return;
  }
  if (!problems.empty()) {
    QStringList lines;
    for (const std::string& problem : problems) {
      LogEntry entry;
      entry.text = QString::fromStdString(problem);
      log_.add(entry);
      lines << entry.text;
    }
    refuse(QStringLiteral("The rig is not ready, the task does not start: %1")
               .arg(lines.join(QStringLiteral("; "))));
    return;
  }
  std::unique_ptr<app::LiveRun> run;
  try {
    run = std::make_unique<app::LiveRun>(std::move(rig), pendingProfile_, parameters_.values(),
                                         pendingOptions_);
  } catch (const std::exception& error) {
    refuse(QString::fromUtf8(error.what()));
    return;
  }
  const std::vector<std::string> devices = run->deviceReport();
  begin(std::move(run), app::rigTaskKind(pendingProfile_), pendingLabel_, pendingOptions_);
  for (const std::string& line : devices) {
    LogEntry entry;
    entry.text = QString::fromStdString(line);
    log_.add(entry);
  }
}

void RunController::begin(std::unique_ptr<app::LiveRun> run, drivers::sim::TaskKind task,
                          const QString& label, const app::LiveRunOptions& options) {
  const bool onHardware = run->onHardware();
  run_ = std::move(run);
  app::ScoreThresholds thresholds;  // the gripper's own limit is the run's: grip.max_force
  for (double& limit : thresholds.gripLimit) limit = parameters_.values().maxGripForce;
  score_ = std::make_unique<app::RunMetrics>(task, thresholds);
  store_.reset(run_->robotCount());
  log_.clear();
  pendingEvents_.clear();
  versionChanges_.clear();
  label_ = label;
  recordingPath_ = options.recordPath;
  speed_ = run_->speed();
  holdRequested_ = false;
  emergencyStopped_ = false;
  realTimeFactor_ = 0.0;
  rateWindowSim_ = 0.0;
  rateWindowWall_ = wall_.elapsed();
  lastVisionFrames_ = 0;
  visionWindowStart_ = -1.0;
  visionWindowFrames_ = 0;
  cameraFrameRate_ = 0.0;
  cameraLatency_ = 0.0;

  LogEntry started;
  started.kind = LogEntry::Kind::RunStarted;
  started.text = QStringLiteral("run started: %1 (%2, %3%4%5)")
                     .arg(label, QString::fromStdString(drivers::sim::taskKindName(task)),
                          onHardware ? QStringLiteral("hardware rig, ") : QString(),
                          QString::fromUtf8(app::runSpeedName(run_->speed())),
                          options.recordPath.isEmpty()
                              ? QString()
                              : QStringLiteral(", recording to ") + options.recordPath);
  log_.add(started);
  parameters_.setRunning(true);
  state_ = State::Running;
  run_->start();
  timer_.start();
  emit stateChanged();
}

void RunController::stop() {
  if (state_ == State::Connecting) {
    connectCancelled_ = true;    // nothing starts once connect() has returned
    connectCancel_.store(true);  // and it returns at once
    return;
  }
  if (state_ != State::Running) return;
  finishRun(false);
}

void RunController::hold() {
  if (state_ != State::Running || emergencyStopped_) return;
  holdRequested_ = true;
  run_->hold();
  emit stateChanged();
}

void RunController::resume() {
  if (state_ != State::Running || emergencyStopped_) return;
  holdRequested_ = false;
  run_->resume();
  emit stateChanged();
}

void RunController::emergencyStop() {
  if (state_ != State::Running) return;
  emergencyStopped_ = true;
  run_->emergencyStop();
  emit stateChanged();
}

bool RunController::setSpeed(app::RunSpeed speed) {
  if (state_ == State::Connecting) return false;  // a rig runs in real time
  if (state_ != State::Running) {
    speed_ = speed;
    return true;
  }
  if (!run_->setSpeed(speed)) return false;
  speed_ = speed;
  emit stateChanged();
  return true;
}

app::LoopStatistics RunController::statistics() const {
  return run_ != nullptr ? run_->statistics() : app::LoopStatistics{};
}

std::uint32_t RunController::workerParameterVersion() const {
  return run_ != nullptr ? run_->statistics().parameterVersion : 0;
}

std::uint32_t RunController::publishedParameterVersion() const {
  return run_ != nullptr ? run_->publishedVersion() : 0;
}

const app::CameraSnapshot* RunController::cameraSnapshot() {
  return run_ != nullptr ? run_->latestCameraSnapshot() : nullptr;
}

void RunController::onParametersChanged(const std::vector<ParameterDifference>& changes) {
  if (state_ != State::Running || changes.empty()) return;
  const std::uint32_t version = run_->publishParameters(parameters_.values());
  versionChanges_[version] = describe(parameters_, changes);
}

void RunController::feed(const app::RuntimeEvent& event) {
  score_->onEvent(event);
  if (event.kind == app::RuntimeEvent::Kind::ParametersAdopted) {
    const auto it = versionChanges_.find(event.parameterVersion);
    if (it == versionChanges_.end()) return;  // the start set (version 0)
    LogEntry entry;
    entry.kind = LogEntry::Kind::ParameterChange;
    entry.time = event.time;
    entry.parameterVersion = event.parameterVersion;
    entry.text = QStringLiteral("parameters v%1: %2").arg(event.parameterVersion).arg(it->second);
    log_.add(entry);
    versionChanges_.erase(it);
    return;
  }
  log_.addRuntimeEvent(event);
}

void RunController::drain() {
  if (run_ == nullptr) return;
  bool arrived = false;
  app::RuntimeEvent event;
  while (run_->events().pop(event)) {
    pendingEvents_.push_back(event);
    arrived = true;
  }
  app::TelemetryRecord record;
  while (run_->telemetry().pop(record)) {
    // A tick's events come before its record (RunMetrics' order).
    while (!pendingEvents_.empty() && pendingEvents_.front().time <= record.time) {
      feed(pendingEvents_.front());
      pendingEvents_.pop_front();
    }
    score_->onRecord(record);
    store_.append(record);
    arrived = true;
    const app::RobotTelemetry& camera = record.robots[0];
    if (camera.visionFrames != lastVisionFrames_) {
      if (visionWindowStart_ < 0.0) visionWindowStart_ = record.time;
      visionWindowFrames_ += camera.visionFrames - lastVisionFrames_;
      lastVisionFrames_ = camera.visionFrames;
      cameraLatency_ = record.time - camera.visionStamp;
      if (record.time - visionWindowStart_ >= 1.0) {
        cameraFrameRate_ = visionWindowFrames_ / (record.time - visionWindowStart_);
        visionWindowStart_ = record.time;
        visionWindowFrames_ = 0;
      }
    }
  }
  const qint64 now = wall_.elapsed();
  if (now - rateWindowWall_ >= 1000) {
    realTimeFactor_ = (store_.latestTime() - rateWindowSim_) /
                      (static_cast<double>(now - rateWindowWall_) * 1e-3);
    rateWindowSim_ = store_.latestTime();
    rateWindowWall_ = now;
  }
  if (arrived) emit dataArrived();
  if (state_ == State::Running && !finishing_ && run_->workerFinished() &&
      run_->telemetry().size() == 0 && run_->events().size() == 0) {
    finishRun(true);
  }
}

void RunController::finishRun(bool endedNormally) {
  if (state_ != State::Running || finishing_) return;
  finishing_ = true;
  timer_.stop();
  drain();  // what the worker published before the stop request
  const std::optional<std::string> error = run_->finish(endedNormally);
  drain();  // and up to its last tick (the safe hold)
  finishing_ = false;
  while (!pendingEvents_.empty()) {
    feed(pendingEvents_.front());
    pendingEvents_.pop_front();
  }
  score_->finish(!endedNormally);
  LogEntry ended;
  ended.kind = LogEntry::Kind::RunEnded;
  ended.time = store_.latestTime();
  ended.text = endedNormally ? QStringLiteral("run ended (%1)").arg(label_)
                             : QStringLiteral("run stopped by the operator (%1)").arg(label_);
  log_.add(ended);
  for (const std::string& line : run_->deviceReport()) {  // a rig's devices at the end
    LogEntry device;
    device.time = store_.latestTime();
    device.text = QString::fromStdString(line);
    log_.add(device);
  }
  logScore();
  if (!recordingPath_.isEmpty()) {
    LogEntry recorded;
    recorded.time = store_.latestTime();
    recorded.text =
        error ? QStringLiteral("recording failed: %1").arg(QString::fromStdString(*error))
              : QStringLiteral("recording complete: %1 (+ %2)")
                    .arg(recordingPath_, QFileInfo(app::sidecarPathFor(recordingPath_)).fileName());
    log_.add(recorded);
    if (error) emit message(recorded.text);
  }
  parameters_.setRunning(false);
  state_ = State::Finished;
  holdRequested_ = false;
  emit stateChanged();
}

void RunController::logScore() {
  for (int i = 0; i < score_->phaseCount(); ++i) {
    const app::PhaseScore& phase = score_->phase(i);
    if (!phase.started) continue;
    LogEntry entry;
    entry.time = phase.endTime;
    const char* failure = app::failureKindName(phase.failure);
    entry.text = QStringLiteral("%1 %2: transfer %3, release latency %4")
                     .arg(QString::fromLatin1(app::handoverPhaseName(phase.phase)).toUpper(),
                          phase.success ? QStringLiteral("succeeded")
                                        : QStringLiteral("failed (%1)")
                                              .arg(QString::fromLatin1(failure ? failure : "?")),
                          formatSeconds(phase.transferTime), formatSeconds(phase.releaseLatency));
    log_.add(entry);
  }
}

}  // namespace handover::ui
