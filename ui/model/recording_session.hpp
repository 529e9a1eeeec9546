// A recording opened in the window (no widgets): the run as recorded (app::readRecording) fed
// into the signal store and the event log up to a playhead that plays, pauses and seeks, and
// the what-if re-run of its replay with other parameters in a background thread — a new request
// cancels the one in progress — whose states and transitions the plots draw beside the recorded.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/recording/recording_reader.hpp"
#include "app/recording/replay.hpp"
#include "core/params/control_parameters.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/signal_store.hpp"

namespace handover::ui {

// The replay of the open recording with one parameter set (what the plots draw as the ghost).
struct WhatIfResult {
  std::uint64_t generation = 0;  // which request it answers
  QString description;           // the parameter changes it tried ("ψ_z 1 → 1.5")
  std::vector<app::TransitionComparison> comparison;
  std::vector<app::RecordedEvent> replayedTransitions;
  std::array<std::vector<StateSpan>, app::kMaxRobots> states;  // replayed, per robot
  std::vector<std::string> notes;
  int moved = 0;
  int appeared = 0;
  int disappeared = 0;
  double seconds = 0.0;  // wall time of the re-run
};

class RecordingSession : public QObject {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 50.0;

  RecordingSession(SignalStore& store, EventLog& log, QObject* parent = nullptr);
  ~RecordingSession() override;

  // Reads the recording; on failure returns the reader's message (file, line, column) and
  // changes nothing. On success the store and the log hold the whole run (playhead at the end).
  std::optional<QString> open(const QString& csvPath);
  void close();
  bool isOpen() const { return recording_ != nullptr; }
  const app::Recording& recording() const { return *recording_; }
  double startTime() const;
  double endTime() const;

  // The playhead: the store and the log hold the run up to it.
  double playhead() const { return playhead_; }
  void seek(double time);
  void setPlaying(bool playing);
  bool playing() const { return playing_; }
  void setSpeed(double factor);  // clamped to [kMinSpeed, kMaxSpeed]
  double speed() const { return speed_; }
  // Moves a playing playhead by `wallSeconds` × speed (the window's frame calls it).
  void advance(double wallSeconds);

  // Re-runs the replay with `parameters` in the background; a request in progress is
  // cancelled. `description` names the changes (shown with the result).
  void requestWhatIf(const core::ControlParameters& parameters, const QString& description);
  void clearWhatIf();
  bool whatIfRunning() const { return pendingGeneration_ > answeredGeneration_; }
  std::uint64_t requestGeneration() const { return pendingGeneration_; }  // the newest request
  const WhatIfResult* whatIf() const { return whatIf_ ? &*whatIf_ : nullptr; }
  // Requests whose re-run was cancelled by a newer one (for tests and the status).
  std::uint64_t cancelledReruns() const { return cancelled_.load(); }

 signals:
  void opened();
  void closed();
  void playheadMoved(double time);
  void playingChanged(bool playing);
  void whatIfStarted();
  void whatIfFinished();

 private:
  struct Request {
    std::uint64_t generation = 0;
    core::ControlParameters parameters;
    QString description;
  };

  void feedUpTo(double time);
  void rerunLoop();
  void deliver(std::shared_ptr<WhatIfResult> result);

  SignalStore& store_;
  EventLog& log_;
  std::shared_ptr<const app::Recording> recording_;
  std::size_t nextRow_ = 0;    // the first record not yet in the store
  std::size_t nextEvent_ = 0;  // the first event not yet in the log
  double playhead_ = 0.0;
  bool playing_ = false;
  double speed_ = 1.0;

  // The re-run thread: takes the newest request; a newer one sets `cancel_`.
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Request> pending_;                          // guarded by mutex_
  std::shared_ptr<const app::Recording> pendingRecording_;  // guarded by mutex_
  bool quit_ = false;                                       // guarded by mutex_
  std::atomic<bool> cancel_{false};
  std::atomic<std::uint64_t> cancelled_{0};
  std::uint64_t pendingGeneration_ = 0;   // GUI thread
  std::uint64_t answeredGeneration_ = 0;  // GUI thread
  std::optional<WhatIfResult> whatIf_;
};

// The plot columns of a recorded run: each robot's machines and a title ("robot 0 — WSG-50,
// recorded (H2R then R2H)"); what the window and the figures configure the time plots with.
struct RecordedColumns {
  std::vector<std::vector<app::MachineKind>> machines;
  QStringList titles;
};
RecordedColumns recordedColumns(const app::RunMetadata& metadata);

// The state spans of one robot in a list of records (as the store builds them).
std::vector<StateSpan> stateSpansOf(const std::vector<app::TelemetryRecord>& records, int robot);

}  // namespace handover::ui
