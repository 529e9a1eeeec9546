// The window's data (no widgets): per robot and signal a time series the plots draw directly
// (QCustomPlot's sorted data container, shared with the graphs, so nothing is copied per frame),
// and each robot's state spans for the state band. Filled from the worker's telemetry ring by
// the run controller (or, later, from a recording); bounded: in live use everything older than
// the retention is dropped, so memory stays flat however long a run goes.
#pragma once

#include <qcustomplot.h>
#include <QSharedPointer>
#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "app/runtime/telemetry.hpp"
#include "ui/model/signal_catalog.hpp"

namespace handover::ui {

// A stretch of time one robot's machine spent in one state.
struct StateSpan {
  double start = 0.0;  // s
  double end = 0.0;    // s (the latest sample while the state lasts)
  app::MachineKind machine = app::MachineKind::None;
  int state = 0;
  bool hold = false;  // a safe hold was active (hold reason ≠ None)
};

// Extends a robot's list of state spans (oldest first) by one sample at `time`.
template <typename Spans>
void extendStateSpans(Spans& spans, double time, const app::RobotTelemetry& robot) {
  const auto machine = static_cast<app::MachineKind>(robot.machine);
  const bool hold = robot.holdReason != 0;
  if (spans.empty() || spans.back().machine != machine || spans.back().state != robot.fsmState ||
      spans.back().hold != hold) {
    if (!spans.empty()) spans.back().end = time;
    spans.push_back({time, time, machine, robot.fsmState, hold});
  } else {
    spans.back().end = time;
  }
}

class SignalStore {
 public:
  using Series = QSharedPointer<QCPGraphDataContainer>;

  explicit SignalStore(int robotCount = 1);

  // Clears everything and sets the robot count (1 … kMaxRobots).
  void reset(int robotCount);
  int robotCount() const { return robotCount_; }

  // Data older than latestTime() − retention is dropped on append (≤ 0: keep everything), in
  // steps of kTrimStep: a series holds at most retention + kTrimStep of data.
  static constexpr double kTrimStep = 2.0;  // s
  // Live runs keep the longest plot window (60 s) and a second: a full window, no more.
  static constexpr double kLiveRetention = 61.0;  // s
  void setRetention(double seconds) { retention_ = seconds; }
  double retention() const { return retention_; }

  void append(const app::TelemetryRecord& record);

  // The series of one robot's signal (the same container for the life of the store).
  const Series& series(SignalId id, int robot) const;
  // The newest record appended (a copy); its robots' fields give the latest values.
  const app::TelemetryRecord& latest() const { return latest_; }
  bool empty() const { return samples_ == 0; }
  double firstTime() const;  // s, oldest kept sample (0 when empty)
  double latestTime() const { return latest_.time; }
  std::uint64_t samples() const { return samples_; }  // appended since reset
  // Increases with every append: a plot that saw this revision has nothing new to draw.
  std::uint64_t revision() const { return revision_; }

  // The value of a series at time t (the last sample at or before t); NaN outside the data.
  double valueAt(SignalId id, int robot, double t) const;
  // One robot's state spans, oldest first (trimmed with the data).
  const std::deque<StateSpan>& states(int robot) const;
  // The span at time t, or nullptr.
  const StateSpan* stateAt(int robot, double t) const;

 private:
  void trim();

  int robotCount_ = 1;
  double retention_ = kLiveRetention;
  std::array<std::array<Series, kSignalCount>, app::kMaxRobots> series_;
  std::array<std::deque<StateSpan>, app::kMaxRobots> states_;
  app::TelemetryRecord latest_;
  std::uint64_t samples_ = 0;
  std::uint64_t revision_ = 0;
  double trimmedUpTo_ = 0.0;
};

}  // namespace handover::ui
