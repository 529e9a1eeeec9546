// LiveRun: building the task, worker and recorder of a window's run, and ending it safely.
#include "app/session/live_run.hpp"

#include <chrono>
#include <exception>
#include <stdexcept>
#include <thread>

#include "app/headless/recording_observer.hpp"

namespace handover::app {

const char* runSpeedName(RunSpeed speed) {
  switch (speed) {
    case RunSpeed::RealTime:
      return "real time";
    case RunSpeed::Double:
      return "2×";
    case RunSpeed::Quintuple:
      return "5×";
    case RunSpeed::AsFastAsPossible:
      return "as fast as possible";
  }
  return "?";
}

double lockstepSpeedOf(RunSpeed speed) {
  switch (speed) {
    case RunSpeed::RealTime:
      return 1.0;
    case RunSpeed::Double:
      return 2.0;
    case RunSpeed::Quintuple:
      return 5.0;
    case RunSpeed::AsFastAsPossible:
      return 0.0;
  }
  return 0.0;
}

LiveRun::LiveRun(const drivers::sim::ScenarioSpec& scenario,
                 const core::ControlParameters& parameters,
                 std::shared_ptr<const core::LimitSurfaceCurves> curves, LiveRunOptions options)
    : parameters_(parameters), options_(std::move(options)), taskKind_(scenario.task) {
  robotCount_ = std::min<int>(static_cast<int>(scenario.robots.size()), kMaxRobots);
  SimTaskOptions taskOptions;
  taskOptions.vision.mode =
      options_.speed == RunSpeed::RealTime ? VisionMode::Thread : VisionMode::Lockstep;
  taskOptions.targetDirectory = options_.targetDirectory;
  taskOptions.cameraSnapshots = options_.cameraSnapshots;
  auto task =
      std::make_unique<SimHandoverTask>(scenario, parameters_, std::move(curves), taskOptions);
  sim_ = task.get();
  task_ = std::move(task);
  buildWorker(recordingMetadata(scenario, parameters_, options_.scenarioFile));
}

LiveRun::LiveRun(std::unique_ptr<HardwareRigTask> rig, const HardwareProfile& profile,
                 const core::ControlParameters& parameters, LiveRunOptions options)
    : parameters_(parameters), options_(std::move(options)), taskKind_(rigTaskKind(profile)) {
  if (rig == nullptr) throw std::invalid_argument("LiveRun: no hardware rig");
  options_.speed = RunSpeed::RealTime;  // the devices' clock: no lockstep on a rig
  robotCount_ = std::min(rig->robotCount(), kMaxRobots);
  rig_ = rig.get();
  task_ = std::move(rig);
  buildWorker(rigRecordingMetadata(profile, parameters_));
}

void LiveRun::buildWorker(const RunMetadata& recording) {
  const bool realTime = options_.speed == RunSpeed::RealTime;
  WorkerOptions worker;
  worker.rate = parameters_.loopRate;
  worker.mode = realTime ? LoopMode::RealTime : LoopMode::Lockstep;
  worker.lockstepSpeed = lockstepSpeedOf(options_.speed);
  worker.lockstepBackpressure = true;  // lockstep: the plots and the recording lose nothing
  // A lockstep worker runs flat out: at SCHED_FIFO it would starve the window on a small machine.
  worker.realtimePriority = realTime && options_.realtimePriority;
  worker.consumers = options_.recordPath.isEmpty() ? 1 : 2;
  worker.telemetryCapacity = options_.telemetryCapacity;
  worker_ = std::make_unique<Worker>(*task_, worker);
  if (worker.consumers == 2) {
    recorder_ = std::make_unique<Recorder>(options_.recordPath, recording, worker_->telemetry(1),
                                           worker_->events(1));
  }
  worker_->publishParameters(parameters_, version_);
}

LiveRun::~LiveRun() {
  try {
    finish(false);
  } catch (...) {
    // A destructor must not throw; finish() reports errors to callers that call it.
  }
}

void LiveRun::start() {
  if (started_ || finished_) return;
  started_ = true;
  if (recorder_ != nullptr) recorder_->start();
  worker_->start();
}

void LiveRun::post(OperatorAction::Kind action) {
  worker_->postCommand(operatorCommand(action));
}

std::uint32_t LiveRun::publishParameters(const core::ControlParameters& parameters) {
  parameters_ = parameters;
  worker_->publishParameters(parameters_, ++version_);
  return version_;
}

bool LiveRun::setSpeed(RunSpeed speed) {
  if (speed == RunSpeed::RealTime || options_.speed == RunSpeed::RealTime) return false;
  options_.speed = speed;
  worker_->setLockstepSpeed(lockstepSpeedOf(speed));
  return true;
}

std::optional<std::string> LiveRun::finish(bool endedNormally) {
  if (finished_) return std::nullopt;
  finished_ = true;
  if (started_ && !worker_->finished()) {
    // The safe hold first (grip kept, arm stopped), then Stop: the task's last tick holds.
    post(OperatorAction::Kind::Hold);
    post(OperatorAction::Kind::Stop);
    const auto limit = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (!worker_->finished() && std::chrono::steady_clock::now() < limit) {
      // A lockstep worker may be waiting for room in the owner's ring: make some (only then;
      // the owner drains the rest after this returns).
      SpscRing<TelemetryRecord>& ring = worker_->telemetry(0);
      TelemetryRecord record;
      if (ring.size() + 1 > ring.capacity()) ring.pop(record);
      SpscRing<RuntimeEvent>& events = worker_->events(0);
      RuntimeEvent event;
      if (events.size() + 16 > events.capacity()) events.pop(event);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  worker_->stop();
  if (sim_ != nullptr && sim_->visionThread() != nullptr) sim_->visionThread()->stop();
  if (rig_ != nullptr) rig_->stopDevices();  // free for the next run; its frames written
  if (recorder_ != nullptr) {
    try {
      recorder_->stop(endedNormally);
    } catch (const std::exception& error) {
      return std::string(error.what());
    }
  }
  return std::nullopt;
}

const CameraSnapshot* LiveRun::latestCameraSnapshot() {
  return sim_ != nullptr && sim_->vision() != nullptr ? sim_->vision()->latestSnapshot() : nullptr;
}

std::vector<std::string> LiveRun::deviceReport() const {
  return rig_ != nullptr ? rig_->deviceReport() : std::vector<std::string>{};
}

std::uint64_t LiveRun::recordedRowsDropped() const {
  return recorder_ != nullptr ? recorder_->droppedRows() : 0;
}

}  // namespace handover::app
