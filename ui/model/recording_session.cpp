// RecordingSession: reading a recording, feeding the store and log up to the playhead, playback,
// and the what-if re-run thread.
#include "ui/model/recording_session.hpp"

#include <QElapsedTimer>
#include <QMetaObject>
#include <algorithm>
#include <cmath>
#include <exception>

#include "app/recording/recording_format.hpp"
#include "app/runtime/machine_kind.hpp"

namespace handover::ui {

std::vector<StateSpan> stateSpansOf(const std::vector<app::TelemetryRecord>& records, int robot) {
  std::vector<StateSpan> spans;
  for (const app::TelemetryRecord& record : records) {
    if (robot >= record.robotCount) continue;
    extendStateSpans(spans, record.time, record.robots[robot]);
  }
  return spans;
}

RecordingSession::RecordingSession(SignalStore& store, EventLog& log, QObject* parent)
    : QObject(parent), store_(store), log_(log) {
  thread_ = std::thread([this] { rerunLoop(); });
}

RecordingSession::~RecordingSession() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    pending_.reset();
  }
  cancel_ = true;
  wake_.notify_all();
  thread_.join();
}

std::optional<QString> RecordingSession::open(const QString& csvPath) {
  std::shared_ptr<const app::Recording> recording;
  try {
    recording = std::make_shared<const app::Recording>(app::readRecording(csvPath));
  } catch (const std::exception& error) {
    return QString::fromUtf8(error.what());
  }
  if (recording->records.empty()) {
    return QStringLiteral("%1: the recording has no complete row").arg(csvPath);
  }
  clearWhatIf();
  recording_ = std::move(recording);
  playing_ = false;
  store_.setRetention(0.0);  // the whole run stays (a recording is finite)
  store_.reset(recording_->metadata().robotCount);
  log_.clear();
  nextRow_ = 0;
  nextEvent_ = 0;
  playhead_ = startTime();
  feedUpTo(endTime());
  emit opened();
  emit playheadMoved(playhead_);
  return std::nullopt;
}

void RecordingSession::close() {
  if (!isOpen()) return;
  setPlaying(false);
  clearWhatIf();
  recording_.reset();
  emit closed();
}

double RecordingSession::startTime() const {
  return isOpen() ? recording_->records.front().time : 0.0;
}

double RecordingSession::endTime() const {
  return isOpen() ? recording_->records.back().time : 0.0;
}

void RecordingSession::feedUpTo(double time) {
  const auto& records = recording_->records;
  const auto& events = recording_->events();
  while (nextRow_ < records.size() && records[nextRow_].time <= time + 1e-9) {
    const double rowTime = records[nextRow_].time;
    // A tick's events come before its record (as the worker publishes them).
    while (nextEvent_ < events.size() && events[nextEvent_].time <= rowTime + 1e-9) {
      if (const std::optional<LogEntry> entry = logEntryOf(events[nextEvent_])) log_.add(*entry);
      ++nextEvent_;
    }
    store_.append(records[nextRow_]);
    ++nextRow_;
  }
  playhead_ = std::clamp(time, startTime(), endTime());
}

void RecordingSession::seek(double time) {
  if (!isOpen()) return;
  const double target = std::clamp(time, startTime(), endTime());
  if (target < playhead_ - 1e-9) {
    // Back in time: the store and the log are refilled from the start.
    store_.reset(recording_->metadata().robotCount);
    log_.clear();
    nextRow_ = 0;
    nextEvent_ = 0;
  }
  feedUpTo(target);
  emit playheadMoved(playhead_);
  if (playing_ && playhead_ >= endTime()) setPlaying(false);
}

void RecordingSession::setPlaying(bool playing) {
  if (!isOpen()) playing = false;
  if (playing && playhead_ >= endTime()) seek(startTime());  // play again from the start
  if (playing_ == playing) return;
  playing_ = playing;
  emit playingChanged(playing_);
}

void RecordingSession::setSpeed(double factor) {
  speed_ = std::clamp(std::isfinite(factor) ? factor : 1.0, kMinSpeed, kMaxSpeed);
}

void RecordingSession::advance(double wallSeconds) {
  if (!playing_ || !isOpen()) return;
  seek(playhead_ + std::max(0.0, wallSeconds) * speed_);
}

void RecordingSession::requestWhatIf(const core::ControlParameters& parameters,
                                     const QString& description) {
  if (!isOpen()) return;
  Request request;
  request.generation = ++pendingGeneration_;
  request.parameters = parameters;
  request.description = description;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(request);
    pendingRecording_ = recording_;
    cancel_ = true;  // the re-run in progress (if any) stops at its next row
  }
  wake_.notify_all();
  emit whatIfStarted();
}

void RecordingSession::clearWhatIf() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_.reset();
    cancel_ = true;
  }
  answeredGeneration_ = ++pendingGeneration_;  // whatever is still running is stale
  if (whatIf_) {
    whatIf_.reset();
    emit whatIfFinished();
  }
}

void RecordingSession::rerunLoop() {
  for (;;) {
    Request request;
    std::shared_ptr<const app::Recording> recording;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      request = std::move(*pending_);
      pending_.reset();
      recording = pendingRecording_;
      cancel_ = false;
    }
    auto result = std::make_shared<WhatIfResult>();
    result->generation = request.generation;
    result->description = request.description;
    QElapsedTimer timer;
    timer.start();
    try {
      app::ReplayOptions options;
      options.parameters = request.parameters;
      options.cancel = &cancel_;
      app::ReplayResult replay = app::replayRecording(*recording, options);
      if (replay.cancelled) {
        ++cancelled_;
        continue;  // a newer request is waiting
      }
      for (int r = 0; r < recording->metadata().robotCount && r < app::kMaxRobots; ++r) {
        result->states[static_cast<std::size_t>(r)] = stateSpansOf(replay.records, r);
      }
      result->comparison = std::move(replay.comparison);
      result->replayedTransitions = std::move(replay.replayedTransitions);
      result->notes = std::move(replay.notes);
      result->moved = replay.moved;
      result->appeared = replay.appeared;
      result->disappeared = replay.disappeared;
    } catch (const std::exception& error) {
      result->notes.push_back(std::string("the replay failed: ") + error.what());
    }
    result->seconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    QMetaObject::invokeMethod(
        this, [this, result] { deliver(result); }, Qt::QueuedConnection);
  }
}

void RecordingSession::deliver(std::shared_ptr<WhatIfResult> result) {
  // Only the answer to the newest request counts; an older one finished before its cancel.
  if (result->generation != pendingGeneration_) return;
  answeredGeneration_ = result->generation;
  whatIf_ = std::move(*result);
  emit whatIfFinished();
}

RecordedColumns recordedColumns(const app::RunMetadata& meta) {
  const int robots = std::clamp(meta.robotCount, 1, app::kMaxRobots);
  RecordedColumns columns;
  columns.machines.resize(static_cast<std::size_t>(robots));
  for (int r = 0; r < robots; ++r) {
    QStringList names;
    if (r < static_cast<int>(meta.robots.size())) {
      for (const std::string& m : meta.robots[static_cast<std::size_t>(r)].machines) {
        columns.machines[static_cast<std::size_t>(r)].push_back(app::machineKindFromName(m));
        names << QString::fromStdString(m);
      }
    }
    columns.titles << QStringLiteral("robot %1 — %2, recorded (%3)")
                          .arg(r)
                          .arg(r < static_cast<int>(meta.robots.size())
                                   ? QString::fromStdString(
                                         meta.robots[static_cast<std::size_t>(r)].robot)
                                   : QStringLiteral("?"),
                               names.join(QStringLiteral(" then ")));
  }
  return columns;
}

}  // namespace handover::ui
