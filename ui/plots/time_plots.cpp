// TimePlots: composes the grid and its layers (series, thresholds, state band, markers, cursor);
// the view's window and following, scrolling, redraws, export, hover and clicks.
#include "ui/plots/time_plots.hpp"

#include <QToolTip>
#include <algorithm>
#include <utility>

#include "ui/plots/plot_export.hpp"

namespace handover::ui {

TimePlots::TimePlots(const SignalStore& store, const EventLog& log, QWidget* parent)
    : QCustomPlot(parent),
      store_(store),
      log_(log),
      grid_(*this),
      series_(grid_, store),
      thresholds_(grid_, store),
      band_(grid_, store),
      markers_(grid_, log),
      cursor_(grid_) {
  setNoAntialiasingOnDrag(true);
  setPlottingHint(QCP::phCacheLabels, true);
  // While the view follows the run, the graphs are drawn without antialiasing, which is most of
  // a frame's cost (bench_ui measures it); paused views and exports are antialiased.
  setNotAntialiasedElements(QCP::aePlottables);
  setMouseTracking(true);
  setAutoAddPlottableToLegend(false);
  setMinimumSize(480, 360);
  // Texts and markers above the state rectangles, however many of those the pools create.
  addLayer(QStringLiteral("markers"), layer(QStringLiteral("main")), QCustomPlot::limAbove);
  configure({{app::MachineKind::None}}, {QStringLiteral("robot 0")});
  connect(this, &QCustomPlot::afterLayout, this, [this] { series_.fitTickCounts(); });
}

void TimePlots::configure(const std::vector<std::vector<app::MachineKind>>& machines,
                          const QStringList& titles) {
  grid_.reset(machines);
  series_.reset();
  thresholds_.reset();
  band_.reset();
  markers_.reset();
  cursor_.reset();
  // Column by column, in the order the plot stacks their items: the rows with their graphs, the
  // band, then the thresholds.
  for (int c = 0; c < grid_.columnCount(); ++c) {
    grid_.addTitle(c, c < titles.size() ? titles[c] : QStringLiteral("robot %1").arg(c));
    series_.addColumn();
    for (int r = 0; r < kPlotRowCount; ++r) {
      grid_.addRowRect(c, static_cast<PlotRow>(r));
      series_.addRow(c, static_cast<PlotRow>(r));
    }
    grid_.addBand(c);
    for (QCPAxisRect* rect : grid_.rectsOf(grid_.column(c))) {
      connect(rect->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
              this, &TimePlots::onTimeRangeChanged);
    }
    markers_.addColumn(c);
    band_.addColumn(c);
    cursor_.addColumn(c);
    thresholds_.addColumn(c);
  }
  grid_.finishLayout();
  seenStoreRevision_ = ~0ull;
  seenLogRevision_ = ~0ull;
  dirty_ = true;
  thresholds_.update();
  grid_.applyTimeRange(QCPRange(0.0, window_));
}

void TimePlots::setVisibleRows(const std::vector<PlotRow>& rows) {
  grid_.setVisibleRows(rows);
  series_.hideGraphsOfHiddenRows();
  dirty_ = true;
}

void TimePlots::showThresholdEverywhere(ThresholdKind kind) {
  thresholds_.showEverywhere(kind);
  dirty_ = true;
}

bool TimePlots::rowVisible(PlotRow row) const {
  return row != PlotRow::None && grid_.rowShown(static_cast<int>(row));
}

void TimePlots::setWindow(double seconds) {
  window_ = std::clamp(seconds, kMinWindow, kMaxWindow);
  dirty_ = true;
  if (following_) {
    const double end = std::max(store_.latestTime(), window_);
    grid_.applyTimeRange(QCPRange(end - window_, end));
  }
}

void TimePlots::setFollowing(bool following) {
  if (following_ == following) return;
  following_ = following;
  setInteractions(following_ ? QCP::Interactions() : QCP::iRangeDrag | QCP::iRangeZoom);
  setNotAntialiasedElements(following_ ? QCP::aePlottables : QCP::aeNone);
  if (following_) cursor_.setTime(std::nullopt);
  dirty_ = true;
  emit followingChanged(following_);
}

void TimePlots::setParameters(const core::ControlParameters& parameters) {
  thresholds_.setParameters(parameters);
  dirty_ = true;
}

void TimePlots::setCursorTime(std::optional<double> time) {
  cursor_.setTime(time);
  dirty_ = true;
  if (time) emit cursorMoved(*time);
}

void TimePlots::centreOn(double time) {
  const QCPRange range = grid_.timeRange();
  const double half = 0.5 * range.size();
  grid_.applyTimeRange(QCPRange(time - half, time + half));
  series_.rescaleValues(thresholds_);  // the values there, whatever the view showed before
  dirty_ = true;
}

void TimePlots::showRange(double lower, double upper) {
  setFollowing(false);
  if (!(upper > lower)) upper = lower + window_;
  grid_.applyTimeRange(QCPRange(lower, upper));
  series_.rescaleValues(thresholds_);
  dirty_ = true;
}

void TimePlots::setGhost(const std::array<std::vector<StateSpan>, app::kMaxRobots>& states,
                         std::vector<GhostTransition> transitions) {
  band_.setGhostStates(states);
  markers_.showGhost();
  for (GhostTransition& t : transitions) {
    markers_.addGhostTransition(t.time, t.robot, std::move(t.text));
  }
  dirty_ = true;
}

void TimePlots::clearGhost() {
  band_.clearGhost();
  markers_.clearGhost();
  dirty_ = true;
}

int TimePlots::ghostMarkerCount(int robot) const {
  return markers_.ghostMarkerCount(robot);
}

void TimePlots::setOverlay(const RunSnapshot& run, double offset) {
  series_.setOverlay(run, offset);
  dirty_ = true;
}

void TimePlots::clearOverlay() {
  series_.clearOverlay();
  dirty_ = true;
}

int TimePlots::overlayGraphCount() const {
  return series_.overlayGraphCount();
}

QCPGraph* TimePlots::overlayGraph(SignalId id, int robot) const {
  return series_.overlayGraph(id, robot);
}

QCPRange TimePlots::timeRange() const {
  return grid_.timeRange();
}

void TimePlots::onTimeRangeChanged(const QCPRange& range) {
  if (grid_.settingRange()) return;
  grid_.applyTimeRange(range);  // a drag or zoom in one plot moves them all
  dirty_ = true;
}

void TimePlots::refresh() {
  const bool storeChanged = store_.revision() != seenStoreRevision_;
  const bool logChanged = log_.revision() != seenLogRevision_;
  if (!storeChanged && !logChanged && !dirty_) return;
  seenStoreRevision_ = store_.revision();
  seenLogRevision_ = log_.revision();
  dirty_ = false;
  if (following_) {
    const double end = std::max(store_.latestTime(), window_);
    grid_.applyTimeRange(QCPRange(end - window_, end));
  }
  if (storeChanged) thresholds_.update();  // f_z,i^w may have been captured
  markers_.update();
  band_.update();
  cursor_.update();
  if (following_) series_.rescaleValues(thresholds_);
  ++redraws_;
  replot(QCustomPlot::rpQueuedReplot);
}

void TimePlots::redrawNow() {
  // Lay out first: which states the band names and how many ticks a row gets depend on the
  // rows' sizes now (a figure's widget is laid out for the first time here).
  updateLayout();
  dirty_ = true;
  refresh();
  replot(QCustomPlot::rpImmediateRefresh);
}

bool TimePlots::exportTo(const QString& path, QString* error) {
  const QCP::AntialiasedElements liveNotAntialiased = notAntialiasedElements();
  setNotAntialiasedElements(QCP::aeNone);  // exports are drawn at full quality
  redrawNow();
  const bool ok = exportPlot(*this, path, QStringLiteral("Handover Studio plots"), error);
  setNotAntialiasedElements(liveNotAntialiased);
  return ok;
}

QCPGraph* TimePlots::graph(SignalId id, int robot) const {
  return series_.graph(id, robot);
}

double TimePlots::thresholdValue(ThresholdKind kind, int robot) const {
  return thresholds_.value(kind, robot);
}

bool TimePlots::thresholdVisible(ThresholdKind kind, int robot) const {
  return thresholds_.visible(kind, robot);
}

QCPAxisRect* TimePlots::rowRect(PlotRow row, int robot) const {
  if (!grid_.hasColumn(robot) || row == PlotRow::None) return nullptr;
  return grid_.column(robot).rects[static_cast<std::size_t>(row)];
}

QCPAxisRect* TimePlots::bandRect(int robot) const {
  if (!grid_.hasColumn(robot)) return nullptr;
  return grid_.column(robot).band;
}

int TimePlots::markerCount(int robot) const {
  return markers_.markerCount(robot);
}

QString TimePlots::toolTipAt(const QPoint& position) const {
  const int c = grid_.columnAt(position);
  if (c < 0) return {};
  if (const QString* text = markers_.markerTextAt(c, position.x())) return *text;
  return band_.stateTextAt(c, position);
}

void TimePlots::mousePressEvent(QMouseEvent* event) {
  const int c = grid_.columnAt(event->position());
  if (event->button() == Qt::LeftButton && c >= 0) {
    // A click pauses the view and reads every signal at that time.
    const double t =
        grid_.column(c).band->axis(QCPAxis::atBottom)->pixelToCoord(event->position().x());
    setFollowing(false);
    setCursorTime(t);
    refresh();
  }
  QCustomPlot::mousePressEvent(event);
}

void TimePlots::mouseMoveEvent(QMouseEvent* event) {
  QCustomPlot::mouseMoveEvent(event);
  if (event->buttons() != Qt::NoButton) return;
  const QString tip = toolTipAt(event->position().toPoint());
  if (tip.isEmpty()) {
    QToolTip::hideText();
  } else {
    QToolTip::showText(event->globalPosition().toPoint(), tip, this);
  }
}

void TimePlots::leaveEvent(QEvent* event) {
  QToolTip::hideText();
  QCustomPlot::leaveEvent(event);
}

}  // namespace handover::ui
