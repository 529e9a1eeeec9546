// One live run as the window drives it: the task — on the simulated world, or on a hardware rig
// whose devices a profile names — the worker thread that ticks it (real time at its deadlines, or,
// on the simulated world, lockstep paced at 2×/5× or as fast as possible), the camera (its own
// thread in real time, between ticks in lockstep), and optionally the threaded recorder on a
// second pair of the worker's rings. The owner (the GUI thread) drains consumer 0,
// sends operator commands and parameter snapshots, and ends the run with finish(), which holds
// the object safely, stops the worker and completes the recording. No call here blocks on the
// worker's tick.
#pragma once

#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/hardware/hardware_rig.hpp"
#include "app/recording/recorder.hpp"
#include "app/runtime/worker.hpp"
#include "app/session/operator_script.hpp"
#include "app/task/sim_handover_task.hpp"
#include "core/contact/limit_surface.hpp"
#include "core/params/control_parameters.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

// How fast the run goes. RealTime: the worker at its deadlines, the camera in its own thread.
// The others tick in lockstep (the camera between ticks, results reproducible per seed), paced
// to 2× or 5× the wall clock or unpaced.
enum class RunSpeed : std::uint8_t { RealTime, Double, Quintuple, AsFastAsPossible };
const char* runSpeedName(RunSpeed speed);  // "real time", "2×", "5×", "as fast as possible"
double lockstepSpeedOf(RunSpeed speed);    // 2, 5, 0 (unpaced); 1 for RealTime

struct LiveRunOptions {
  RunSpeed speed = RunSpeed::RealTime;
  QString recordPath;             // empty: not recorded; else CSV path (sidecar beside it)
  QString scenarioFile;           // for the recording's sidecar
  std::string targetDirectory;    // the objects' target images; empty: the build's
  bool cameraSnapshots = true;    // publish frames for the camera view
  bool realtimePriority = false;  // real-time runs: ask for SCHED_FIFO / mlockall (lockstep never)
  std::size_t telemetryCapacity = 4096;  // the owner's ring (≈ 8 s at 500 Hz)
  std::size_t recorderCapacity = 8192;   // the recorder's ring
};

class LiveRun {
 public:
  // Builds the task and the worker (not started). Throws ConfigError / std::invalid_argument /
  // RecordingError with a message naming what is wrong (scenario, target image, record path).
  LiveRun(const drivers::sim::ScenarioSpec& scenario, const core::ControlParameters& parameters,
          std::shared_ptr<const core::LimitSurfaceCurves> curves, LiveRunOptions options);
  // A run on a hardware rig, its devices already connected (HardwareRigTask::connect): always
  // in real time (the devices' clock); recorded with the profile in the sidecar.
  LiveRun(std::unique_ptr<HardwareRigTask> rig, const HardwareProfile& profile,
          const core::ControlParameters& parameters, LiveRunOptions options);
  ~LiveRun();  // finish() if still running
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  void start();
  bool started() const { return started_; }
  // The task ended on its own (duration, drop) or after finish(); the rings may still hold data.
  bool workerFinished() const { return worker_->finished(); }

  // Operator commands (queued to the next tick boundary): the same commands a headless operator
  // script plays (session/operator_script.hpp).
  void hold() { post(OperatorAction::Kind::Hold); }
  void resume() { post(OperatorAction::Kind::Resume); }
  void emergencyStop() { post(OperatorAction::Kind::EmergencyStop); }

  // A validated parameter snapshot; returns the version the worker will echo.
  std::uint32_t publishParameters(const core::ControlParameters& parameters);
  std::uint32_t publishedVersion() const { return version_; }
  const core::ControlParameters& parameters() const { return parameters_; }

  // Lockstep speeds only (2×, 5×, unpaced) while running; false for RealTime either way.
  bool setSpeed(RunSpeed speed);
  RunSpeed speed() const { return options_.speed; }

  // Ends the run: the safe hold, then Stop, the worker joined (it stops within a tick; a
  // lockstep worker waiting for room in a ring is stopped too), the recording completed.
  // `endedNormally` is recorded in the sidecar. Returns the recording's error message, if any.
  // Idempotent.
  std::optional<std::string> finish(bool endedNormally);
  bool finishedRun() const { return finished_; }

  SpscRing<TelemetryRecord>& telemetry() { return worker_->telemetry(0); }
  SpscRing<RuntimeEvent>& events() { return worker_->events(0); }
  LoopStatistics statistics() const { return worker_->statistics(); }
  const RealtimeReport& realtimeReport() const { return worker_->realtimeReport(); }
  // The camera view's newest frame (nullptr without a camera or snapshots); reader: one thread.
  const CameraSnapshot* latestCameraSnapshot();
  drivers::sim::TaskKind taskKind() const { return taskKind_; }
  int robotCount() const { return robotCount_; }
  // The rig's devices, one line each (empty on the simulated world).
  std::vector<std::string> deviceReport() const;
  bool onHardware() const { return rig_ != nullptr; }
  const QString& recordPath() const { return options_.recordPath; }
  std::uint64_t recordedRowsDropped() const;

 private:
  void post(OperatorAction::Kind action);
  void buildWorker(const RunMetadata& recording);

  core::ControlParameters parameters_;
  LiveRunOptions options_;
  drivers::sim::TaskKind taskKind_ = drivers::sim::TaskKind::H2R;
  int robotCount_ = 1;
  std::unique_ptr<TickTask> task_;
  SimHandoverTask* sim_ = nullptr;  // task_ on the simulated world, or
  HardwareRigTask* rig_ = nullptr;  // task_ on a hardware rig
  std::unique_ptr<Worker> worker_;
  std::unique_ptr<Recorder>
      recorder_;  // after worker_: destroyed first (its rings are the worker's)
  std::uint32_t version_ = 0;
  bool started_ = false;
  bool finished_ = false;
};

}  // namespace handover::app
