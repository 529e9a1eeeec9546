// The window's run control (no widgets): starts a live run (app/session/live_run) of a scenario
// or on a hardware rig (its devices connected on a helper thread first, the window responsive),
// drains the worker's telemetry and event rings at 60 Hz into the signal store and the event
// log (no Qt signal per sample; the worker never waits on it in real time), forwards operator
// commands and parameter changes, scores the run (docs/method.md §8) as it goes, and ends it safely
// (hold, stop, complete the recording) on Stop, when the task ends, or when the window closes.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/headless/run_metrics.hpp"
#include "app/session/live_run.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/model/signal_store.hpp"

namespace handover::ui {

class RunController : public QObject {
  Q_OBJECT

 public:
  enum class State : std::uint8_t { Idle, Connecting, Running, Finished };

  RunController(SignalStore& store, EventLog& log, ParameterSet& parameters,
                QObject* parent = nullptr);
  ~RunController() override;

  // Starts a run of `scenario` with the current parameters. Returns the refusal message (the
  // scenario's, the target image's, the record path's …) when it cannot start; the previous
  // run's data stay then. `label` names the scenario in the log and the sidecar.
  std::optional<QString> start(const drivers::sim::ScenarioSpec& scenario, const QString& label,
                               const app::LiveRunOptions& options);
  // Starts a run on the hardware rig of `profile` with the current parameters: loads its
  // calibration files (a refusal names one that does not load), then connects every device on a
  // helper thread, waiting up to `connectTimeout` s for each (state Connecting). When all have
  // answered the run starts in real time and the log lists the devices; otherwise message()
  // names each device that did not and why, the log keeps the lines, and nothing starts.
  std::optional<QString> startHardware(const app::HardwareProfile& profile, const QString& label,
                                       const app::LiveRunOptions& options, double connectTimeout);
  // Stop (the safe hold, then the end; the recording completed). Nothing when not running; while
  // connecting, the run will not start once the devices have answered.
  void stop();
  void hold();
  void resume();
  void emergencyStop();
  // Lockstep speeds can change while running; false (unchanged) otherwise.
  bool setSpeed(app::RunSpeed speed);

  State state() const { return state_; }
  bool running() const { return state_ == State::Running; }
  bool connecting() const { return state_ == State::Connecting; }
  bool holdRequested() const { return holdRequested_; }
  bool emergencyStopped() const { return emergencyStopped_; }
  app::RunSpeed speed() const { return speed_; }
  const app::LiveRun* run() const { return run_.get(); }

  // Status: the task's clock, the real-time factor over the last second, the worker's
  // statistics and the parameter version it echoes.
  double simulatedTime() const { return store_.latestTime(); }
  double realTimeFactor() const { return realTimeFactor_; }
  app::LoopStatistics statistics() const;
  std::uint32_t workerParameterVersion() const;
  std::uint32_t publishedParameterVersion() const;
  // Camera frames per second of task time and the newest output's age when first read (s).
  double cameraFrameRate() const { return cameraFrameRate_; }
  double cameraLatency() const { return cameraLatency_; }
  // The newest camera frame (nullptr: none); the GUI thread only.
  const app::CameraSnapshot* cameraSnapshot();
  // What the last run scored (valid once finished).
  const app::RunMetrics* score() const { return score_.get(); }
  QString recordingPath() const { return recordingPath_; }

  // Drains the rings now (the timer calls it at 60 Hz); public for tests and benchmarks.
  void drain();

 signals:
  void stateChanged();
  void dataArrived();  // after a drain that brought records or events
  void message(const QString& text);

 private:
  void begin(std::unique_ptr<app::LiveRun> run, drivers::sim::TaskKind task, const QString& label,
             const app::LiveRunOptions& options);
  void onRigConnected(const std::vector<std::string>& problems);
  void onParametersChanged(const std::vector<ParameterDifference>& changes);
  void feed(const app::RuntimeEvent& event);
  void finishRun(bool endedNormally);
  void logScore();

  SignalStore& store_;
  EventLog& log_;
  ParameterSet& parameters_;
  QTimer timer_;
  std::unique_ptr<app::LiveRun> run_;
  // A rig being connected: the task, its profile and options, the helper thread.
  std::unique_ptr<app::HardwareRigTask> pendingRig_;
  app::HardwareProfile pendingProfile_;
  app::LiveRunOptions pendingOptions_;
  QString pendingLabel_;
  std::thread connectThread_;
  bool connectCancelled_ = false;
  std::atomic<bool> connectCancel_{false};  // read by connect() on the helper thread
  std::unique_ptr<app::RunMetrics> score_;
  std::shared_ptr<const core::LimitSurfaceCurves> curves_;
  double curvesExponent_ = 0.0;
  State state_ = State::Idle;
  app::RunSpeed speed_ = app::RunSpeed::RealTime;
  bool finishing_ = false;
  bool holdRequested_ = false;
  bool emergencyStopped_ = false;
  QString recordingPath_;
  QString label_;
  std::map<std::uint32_t, QString> versionChanges_;  // what each published version changed
  std::deque<app::RuntimeEvent> pendingEvents_;      // events whose tick's record is not drained
  // Real-time factor: task time and wall time at the start of the current second.
  QElapsedTimer wall_;
  double rateWindowSim_ = 0.0;
  qint64 rateWindowWall_ = 0;
  double realTimeFactor_ = 0.0;
  // Camera rate/latency from the telemetry (frames counted on the task's clock).
  std::uint32_t lastVisionFrames_ = 0;
  double visionWindowStart_ = -1.0;
  std::uint32_t visionWindowFrames_ = 0;
  double cameraFrameRate_ = 0.0;
  double cameraLatency_ = 0.0;
};

}  // namespace handover::ui
