// The live time plots (paper Figures 6–14 as they happen): one column per robot, rows for the
// forces, the torsional moment, the slip velocity (and the R2R giver's ω_g, ϑ_g) and the servo
// error on one shared, scrolling time axis, a band under them with each machine's state over
// time, every threshold as a line (bound to its parameter), transitions and parameter changes as
// markers (hover: guard and values; old → new value), and a cursor. Draws straight from the
// signal store's containers; redraws only when the store, the log or the view changed. A grid
// (the rows and columns) and a layer for each kind of thing drawn in it make it up.
#pragma once

#include <qcustomplot.h>

#include <QString>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/params/control_parameters.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/run_snapshot.hpp"
#include "ui/model/signal_store.hpp"
#include "ui/plots/cursor_layer.hpp"
#include "ui/plots/marker_layer.hpp"
#include "ui/plots/state_band_layer.hpp"
#include "ui/plots/threshold_layer.hpp"
#include "ui/plots/time_plot_grid.hpp"
#include "ui/plots/time_series_layer.hpp"

namespace handover::ui {

class TimePlots : public QCustomPlot {
  Q_OBJECT

 public:
  static constexpr double kMinWindow = 2.0;   // s
  static constexpr double kMaxWindow = 60.0;  // s

  TimePlots(const SignalStore& store, const EventLog& log, QWidget* parent = nullptr);

  // One column per robot with the machines it runs (they decide which signals and thresholds it
  // shows); `titles` heads the columns. Clears the markers and the cursor.
  void configure(const std::vector<std::vector<app::MachineKind>>& machines,
                 const QStringList& titles);
  int columns() const { return grid_.columnCount(); }

  // Shows only these rows (and the state band); the others take no space. For figures (e.g. the
  // paper's forces-and-torque panels); configure() shows every row again.
  void setVisibleRows(const std::vector<PlotRow>& rows);
  bool rowVisible(PlotRow row) const;
  // Draws a threshold in every column that does not have it yet (figures: ±ψ_ω on any robot's
  // slip velocity, not only the R2R receiver's, whose guard it is).
  void showThresholdEverywhere(ThresholdKind kind);

  void setWindow(double seconds);  // clamped to [kMinWindow, kMaxWindow]
  double window() const { return window_; }
  // Following: the time axis scrolls with the newest data. Not following (paused): the view
  // stays, zoom and pan are on, a click places the cursor.
  void setFollowing(bool following);
  bool following() const { return following_; }

  void setParameters(const core::ControlParameters& parameters);
  // The cursor (a vertical line through every plot); nullopt hides it.
  void setCursorTime(std::optional<double> time);
  std::optional<double> cursorTime() const { return cursor_.time(); }
  // Centres the (paused) view on t.
  void centreOn(double time);
  // Pauses the view and shows [lower, upper] (a whole recording).
  void showRange(double lower, double upper);

  // The what-if ghost: a replay's states, drawn in the lower half of each robot's band (the
  // recorded ones in the upper half), and its transitions as dotted markers. Replaces any.
  struct GhostTransition {
    double time = 0.0;
    int robot = 0;
    QString text;  // the hover text
  };
  void setGhost(const std::array<std::vector<StateSpan>, app::kMaxRobots>& states,
                std::vector<GhostTransition> transitions);
  void clearGhost();
  bool hasGhost() const { return band_.hasGhost(); }
  int ghostMarkerCount(int robot) const;  // ghost markers drawn in the column

  // Another run's signals as fainter lines on the same axes, shifted by `offset` seconds (its
  // t + offset is drawn at t + offset). Replaces any overlay.
  void setOverlay(const RunSnapshot& run, double offset);
  void clearOverlay();
  int overlayGraphCount() const;
  // The overlay's graph of a signal (nullptr: none), for tests.
  QCPGraph* overlayGraph(SignalId id, int robot) const;

  // Called by the window's frame timer: scrolls, rescales, re-draws what changed.
  void refresh();
  // Forces a full redraw now (exports, tests).
  void redrawNow();

  // Export of the whole figure by suffix: .png, .pdf or .svg. False with a message on failure.
  bool exportTo(const QString& path, QString* error = nullptr);

  // For tests and the legend: the graph of a signal (nullptr when that robot does not show it),
  // a threshold's displayed value (NaN when hidden), the axis rect of a row.
  QCPGraph* graph(SignalId id, int robot) const;
  double thresholdValue(ThresholdKind kind, int robot) const;
  bool thresholdVisible(ThresholdKind kind, int robot) const;
  QCPAxisRect* rowRect(PlotRow row, int robot) const;
  QCPAxisRect* bandRect(int robot) const;
  QCPRange timeRange() const;
  int markerCount(int robot) const;  // markers drawn in the column
  std::uint64_t redraws() const { return redraws_; }

  // The tooltip text at a widget position (empty: none); used on hover.
  QString toolTipAt(const QPoint& position) const;

 signals:
  void followingChanged(bool following);
  void cursorMoved(double time);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  // A drag or zoom in one rect: every rect shows the new time range.
  void onTimeRangeChanged(const QCPRange& range);

  const SignalStore& store_;
  const EventLog& log_;
  // The rows and columns, and a layer for each kind of thing drawn in them; refresh() updates
  // the layers in a fixed order after setting the time range.
  TimePlotGrid grid_;
  TimeSeriesLayer series_;
  ThresholdLayer thresholds_;
  StateBandLayer band_;
  MarkerLayer markers_;
  CursorLayer cursor_;
  double window_ = 10.0;
  bool following_ = true;
  std::uint64_t seenStoreRevision_ = ~0ull;
  std::uint64_t seenLogRevision_ = ~0ull;
  bool dirty_ = true;
  std::uint64_t redraws_ = 0;
};

}  // namespace handover::ui
