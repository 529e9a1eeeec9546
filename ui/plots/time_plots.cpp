// TimePlots: the layout of the rows and columns, the graphs bound to the store's containers,
// thresholds, the state band, markers, the cursor, scrolling and export.
#include "ui/plots/time_plots.hpp"

#include <QFontMetricsF>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/plots/plot_export.hpp"
#include "ui/plots/plot_style.hpp"

namespace handover::ui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kTitleRow = 0;
constexpr int kFirstPlotRow = 1;
constexpr int kBandRow = kFirstPlotRow + kPlotRowCount;
constexpr double kMarkerHoverPixels = 5.0;

const QColor kTransitionColour(90, 90, 90);
const QColor kParameterColour(0, 90, 160);
const QColor kHoldColour(200, 30, 30);
const QColor kGhostColour(230, 120, 0);  // the what-if replay's transitions

QString rowAxisLabel(PlotRow row) {
  switch (row) {
    case PlotRow::Forces:
      return QStringLiteral("force [N]");
    case PlotRow::Torque:
      return QStringLiteral("τ_n [N·m]");
    case PlotRow::Slip:
      return QStringLiteral("ω [rad/s]");
    case PlotRow::Servo:
      return QStringLiteral("‖e‖ [mm]");
    case PlotRow::None:
      break;
  }
  return {};
}

double rowStretch(PlotRow row) {
  switch (row) {
    case PlotRow::Forces:
      return 3.0;
    case PlotRow::Torque:
      return 1.4;
    case PlotRow::Slip:
      return 1.6;
    case PlotRow::Servo:
      return 1.2;
    case PlotRow::None:
      break;
  }
  return 1.0;
}

// A colour per state, by the state's index within its machine (the same state always looks
// the same); light enough to read black text on.
QColor stateColour(app::MachineKind machine, int state) {
  static const QColor palette[] = {
      QColor(198, 219, 239), QColor(253, 208, 162), QColor(199, 233, 192), QColor(218, 218, 235),
      QColor(252, 187, 161), QColor(255, 237, 160), QColor(204, 235, 197), QColor(222, 203, 228)};
  const int offset = machine == app::MachineKind::R2H ? 3 : 0;
  return palette[(state + offset) % 8];
}

bool runs(const std::vector<app::MachineKind>& machines, app::MachineKind kind) {
  return std::find(machines.begin(), machines.end(), kind) != machines.end();
}

}  // namespace

const char* thresholdSymbol(ThresholdKind kind) {
  switch (kind) {
    case ThresholdKind::ShareLevel:
      return "ν_s·f_z,i^w";
    case ThresholdKind::WithdrawLevel:
      return "ν_w·f_z,i^w";
    case ThresholdKind::Lift:
      return "ψ_z";
    case ThresholdKind::Pull:
      return "ψ_p";
    case ThresholdKind::PushBack:
      return "−ψ_p";
    case ThresholdKind::VirtualAngle:
      return "±ψ_ϑ";
    case ThresholdKind::SlipVelocity:
      return "±ψ_ω";
    case ThresholdKind::ServoTolerance:
      return "ε_v";
  }
  return "";
}

const char* thresholdParameterKey(ThresholdKind kind) {
  switch (kind) {
    case ThresholdKind::ShareLevel:
      return "fsm.share_ratio";
    case ThresholdKind::WithdrawLevel:
      return "fsm.withdraw_ratio";
    case ThresholdKind::Lift:
      return "fsm.lift_threshold";
    case ThresholdKind::Pull:
    case ThresholdKind::PushBack:
      return "fsm.pull_threshold";
    case ThresholdKind::VirtualAngle:
      return "fsm.virtual_angle_threshold";
    case ThresholdKind::SlipVelocity:
      return "fsm.slip_velocity_threshold";
    case ThresholdKind::ServoTolerance:
      return "servo.tolerance";
  }
  return "";
}

TimePlots::TimePlots(const SignalStore& store, const EventLog& log, QWidget* parent)
    : QCustomPlot(parent), store_(store), log_(log) {
  setNoAntialiasingOnDrag(true);
  setPlottingHint(QCP::phCacheLabels, true);
  // While the view follows the run, the graphs are drawn without antialiasing (it is most of a
  // frame's cost: ≈ 36 ms → 4 ms for two robots' 10 s of 500 Hz, see bench_ui); paused views and
  // exports are antialiased.
  setNotAntialiasedElements(QCP::aePlottables);
  setMouseTracking(true);
  setAutoAddPlottableToLegend(false);
  setMinimumSize(480, 360);
  // Texts and markers above the state rectangles, however many of those the pools create.
  addLayer(QStringLiteral("markers"), layer(QStringLiteral("main")), QCustomPlot::limAbove);
  configure({{app::MachineKind::None}}, {QStringLiteral("robot 0")});
  connect(this, &QCustomPlot::afterLayout, this, &TimePlots::fitTickCounts);
}

std::vector<QCPAxisRect*> TimePlots::rectsOf(const Column& column) const {
  std::vector<QCPAxisRect*> rects(column.rects.begin(), column.rects.end());
  rects.push_back(column.band);
  return rects;
}

void TimePlots::configure(const std::vector<std::vector<app::MachineKind>>& machines,
                          const QStringList& titles) {
  clearItems();
  clearGraphs();
  plotLayout()->clear();  // deletes the axis rects, titles and legends
  delete marginGroup_;
  marginGroup_ = new QCPMarginGroup(this);
  columns_.clear();
  columns_.resize(std::max<std::size_t>(1, machines.size()));
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    columns_[i].machines = i < machines.size() ? machines[i] : std::vector<app::MachineKind>{};
    buildColumn(static_cast<int>(i), i < static_cast<std::size_t>(titles.size())
                                         ? titles[static_cast<int>(i)]
                                         : QStringLiteral("robot %1").arg(i));
  }
  for (int r = 0; r < kPlotRowCount; ++r) {
    plotLayout()->setRowStretchFactor(kFirstPlotRow + r, rowStretch(static_cast<PlotRow>(r)));
  }
  plotLayout()->setRowStretchFactor(kTitleRow, 0.01);
  plotLayout()->setRowStretchFactor(kBandRow, 0.75);
  plotLayout()->setRowSpacing(2);
  rowShown_.fill(true);
  cursor_.reset();
  ghost_ = false;
  seenStoreRevision_ = ~0ull;
  seenLogRevision_ = ~0ull;
  dirty_ = true;
  updateThresholds();
  applyTimeRange(QCPRange(0.0, window_));
}

void TimePlots::setVisibleRows(const std::vector<PlotRow>& rows) {
  for (int r = 0; r < kPlotRowCount; ++r) {
    const auto row = static_cast<PlotRow>(r);
    const bool shown = std::find(rows.begin(), rows.end(), row) != rows.end();
    rowShown_[static_cast<std::size_t>(r)] = shown;
    // A hidden row: no margins, no minimum size and (almost) no stretch: it takes no space.
    plotLayout()->setRowStretchFactor(kFirstPlotRow + r, shown ? rowStretch(row) : 1e-6);
    for (Column& column : columns_) {
      QCPAxisRect* rect = column.rects[static_cast<std::size_t>(r)];
      rect->setVisible(shown);
      rect->setAutoMargins(shown ? QCP::msAll : QCP::msNone);
      rect->setMargins(QMargins());
      rect->setMinimumSize(0, 0);
      if (shown) continue;
      for (QCPGraph* graph : column.graphs) {
        if (graph != nullptr && graph->keyAxis()->axisRect() == rect) graph->setVisible(false);
      }
    }
  }
  // The state band in proportion: a fifth of the rows shown, at most its usual 0.75.
  double shownStretch = 0.0;
  for (int r = 0; r < kPlotRowCount; ++r) {
    if (rowShown_[static_cast<std::size_t>(r)]) shownStretch += rowStretch(static_cast<PlotRow>(r));
  }
  plotLayout()->setRowStretchFactor(kBandRow, std::min(0.75, 0.2 * shownStretch));
  dirty_ = true;
}

void TimePlots::showThresholdEverywhere(ThresholdKind kind) {
  for (Column& column : columns_) {
    const bool has = std::any_of(column.thresholds.begin(), column.thresholds.end(),
                                 [kind](const Threshold& t) { return t.kind == kind; });
    if (!has) addThreshold(column, kind);
  }
  updateThresholds();
  dirty_ = true;
}

bool TimePlots::rowVisible(PlotRow row) const {
  return row != PlotRow::None && rowShown_[static_cast<std::size_t>(row)];
}

void TimePlots::buildColumn(int index, const QString& title) {
  Column& column = columns_[static_cast<std::size_t>(index)];
  auto* heading = new QCPTextElement(this, title, [] {
    QFont font;
    font.setBold(true);
    return font;
  }());
  plotLayout()->addElement(kTitleRow, index, heading);

  const auto setUpRect = [&](QCPAxisRect* rect) {
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, marginGroup_);
    rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    x->setTickLabels(false);
    x->grid()->setPen(QPen(QColor(225, 225, 225), 0, Qt::DotLine));
    rect->axis(QCPAxis::atLeft)->grid()->setPen(QPen(QColor(225, 225, 225), 0, Qt::DotLine));
    rect->axis(QCPAxis::atLeft)->setLabelFont(smallFont(8.5));
    rect->axis(QCPAxis::atLeft)->setTickLabelFont(smallFont(8));
    connect(x, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            &TimePlots::onTimeRangeChanged);
  };

  for (int r = 0; r < kPlotRowCount; ++r) {
    const auto row = static_cast<PlotRow>(r);
    auto* rect = new QCPAxisRect(this, true);
    column.rects[static_cast<std::size_t>(r)] = rect;
    plotLayout()->addElement(kFirstPlotRow + r, index, rect);
    setUpRect(rect);
    rect->axis(QCPAxis::atLeft)->setLabel(rowAxisLabel(row));
    auto* legend = new QCPLegend;
    rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignLeft);
    legend->setLayer(QStringLiteral("legend"));
    legend->setFont(smallFont(7.5));
    legend->setBrush(QColor(255, 255, 255, 200));
    legend->setBorderPen(QPen(QColor(200, 200, 200)));
    legend->setRowSpacing(0);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setWrap(3);
    if (row == PlotRow::Slip && runs(column.machines, app::MachineKind::R2RGiver)) {
      QCPAxis* right = rect->axis(QCPAxis::atRight);
      right->setVisible(true);
      right->setLabel(QStringLiteral("ϑ_g [rad]"));
      right->setLabelFont(smallFont(8.5));
      right->setTickLabelFont(smallFont(8));
    }
    bool any = false;
    for (const SignalInfo& info : signalTable()) {
      if (info.row != row || !signalShownFor(info.id, column.machines)) continue;
      QCPAxis* valueAxis = rect->axis(info.rightAxis ? QCPAxis::atRight : QCPAxis::atLeft);
      QCPGraph* graph = addGraph(rect->axis(QCPAxis::atBottom), valueAxis);
      graph->setData(store_.series(info.id, index));
      graph->setPen(QPen(info.color, 1.0, info.style));
      graph->setName(QStringLiteral("%1%2").arg(
          QString::fromUtf8(info.symbol), info.rightAxis ? QStringLiteral(" (right)") : QString()));
      graph->setAdaptiveSampling(true);
      graph->addToLegend(legend);
      column.graphs[static_cast<std::size_t>(info.id)] = graph;
      any = true;
    }
    if (!any) {
      legend->setVisible(false);
      auto* note = new QCPItemText(this);
      note->setClipAxisRect(rect);
      note->position->setAxisRect(rect);
      note->position->setType(QCPItemPosition::ptAxisRectRatio);
      note->position->setCoords(0.5, 0.5);
      note->setText(QStringLiteral("this robot does not servo"));
      note->setColor(QColor(140, 140, 140));
      note->setFont(smallFont(8));
    }
  }
  column.band = new QCPAxisRect(this, true);
  plotLayout()->addElement(kBandRow, index, column.band);
  setUpRect(column.band);
  column.band->setRangeDrag(Qt::Horizontal);
  column.band->setRangeZoom(Qt::Horizontal);
  QCPAxis* bandX = column.band->axis(QCPAxis::atBottom);
  bandX->setTickLabels(true);
  bandX->setTickLabelFont(smallFont(8));
  bandX->setLabel(QStringLiteral("t [s]"));
  bandX->setLabelFont(smallFont(8.5));
  QCPAxis* bandY = column.band->axis(QCPAxis::atLeft);
  bandY->setRange(0.0, 1.0);
  bandY->setTicks(false);
  bandY->setTickLabels(false);
  bandY->grid()->setVisible(false);
  bandY->setLabel(QStringLiteral("state"));
  bandY->setLabelFont(smallFont(8.5));

  QCPLayer* markers = layer(QStringLiteral("markers"));
  for (int r = 0; r < kPlotRowCount; ++r) {
    column.markerLines[static_cast<std::size_t>(r)] =
        ItemPool<QCPItemStraightLine>(this, column.rects[static_cast<std::size_t>(r)], markers);
    column.cursorLines[static_cast<std::size_t>(r)] =
        ItemPool<QCPItemStraightLine>(this, column.rects[static_cast<std::size_t>(r)], markers);
  }
  column.markerLines[kPlotRowCount] = ItemPool<QCPItemStraightLine>(this, column.band, markers);
  column.cursorLines[kPlotRowCount] = ItemPool<QCPItemStraightLine>(this, column.band, markers);
  column.stateRects = ItemPool<QCPItemRect>(this, column.band);
  column.stateLabels = ItemPool<QCPItemText>(this, column.band, markers);
  for (int r = 0; r < kPlotRowCount; ++r) {
    column.ghostLines[static_cast<std::size_t>(r)] =
        ItemPool<QCPItemStraightLine>(this, column.rects[static_cast<std::size_t>(r)], markers);
  }
  column.ghostLines[kPlotRowCount] = ItemPool<QCPItemStraightLine>(this, column.band, markers);
  column.ghostRects = ItemPool<QCPItemRect>(this, column.band);
  column.ghostLabels = ItemPool<QCPItemText>(this, column.band, markers);

  // Thresholds of the machines this robot runs.
  const auto& m = column.machines;
  if (runs(m, app::MachineKind::R2H)) {
    addThreshold(column, ThresholdKind::ShareLevel);
    addThreshold(column, ThresholdKind::WithdrawLevel);
    addThreshold(column, ThresholdKind::Lift);
    addThreshold(column, ThresholdKind::Pull);
  }
  if (runs(m, app::MachineKind::R2RGiver)) {
    addThreshold(column, ThresholdKind::Pull);
    addThreshold(column, ThresholdKind::VirtualAngle);
  }
  if (runs(m, app::MachineKind::R2RReceiver)) {
    addThreshold(column, ThresholdKind::PushBack);
    addThreshold(column, ThresholdKind::SlipVelocity);
  }
  if (runs(m, app::MachineKind::H2R) || runs(m, app::MachineKind::R2RReceiver)) {
    addThreshold(column, ThresholdKind::ServoTolerance);
  }
}

void TimePlots::addThreshold(Column& column, ThresholdKind kind) {
  Threshold t;
  t.kind = kind;
  switch (kind) {
    case ThresholdKind::ShareLevel:
    case ThresholdKind::WithdrawLevel:
    case ThresholdKind::Lift:
      t.row = PlotRow::Forces;
      t.color = signalInfo(SignalId::VerticalForce).color;
      break;
    case ThresholdKind::Pull:
    case ThresholdKind::PushBack:
      t.row = PlotRow::Forces;
      t.color = signalInfo(SignalId::PullForce).color;
      break;
    case ThresholdKind::VirtualAngle:
      t.row = PlotRow::Slip;
      t.rightAxis = true;
      t.mirrored = true;
      t.color = signalInfo(SignalId::VirtualAngle).color;
      break;
    case ThresholdKind::SlipVelocity:
      t.row = PlotRow::Slip;
      t.mirrored = true;
      t.color = signalInfo(SignalId::SlipVelocity).color;
      break;
    case ThresholdKind::ServoTolerance:
      t.row = PlotRow::Servo;
      t.color = signalInfo(SignalId::ServoError).color;
      break;
  }
  QCPAxisRect* rect = column.rects[static_cast<std::size_t>(t.row)];
  QCPAxis* valueAxis = rect->axis(t.rightAxis ? QCPAxis::atRight : QCPAxis::atLeft);
  const Qt::PenStyle style =
      kind == ThresholdKind::ShareLevel || kind == ThresholdKind::WithdrawLevel ? Qt::DotLine
                                                                                : Qt::DashLine;
  for (int i = 0; i < (t.mirrored ? 2 : 1); ++i) {
    auto* line = new QCPItemStraightLine(this);
    line->setClipAxisRect(rect);
    line->setPen(QPen(t.color, 1.2, style));
    for (QCPItemPosition* p : {line->point1, line->point2}) {
      p->setAxes(rect->axis(QCPAxis::atBottom), valueAxis);
    }
    line->setSelectable(false);
    t.lines[i] = line;
  }
  t.label = new QCPItemText(this);
  t.label->setClipAxisRect(rect);
  t.label->position->setAxes(rect->axis(QCPAxis::atBottom), valueAxis);
  t.label->position->setAxisRect(rect);
  t.label->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
  t.label->position->setTypeY(QCPItemPosition::ptPlotCoords);
  // ν_s·f_z,i^w sits below ν_w·f_z,i^w (both negative): its label goes under its line.
  t.label->setPositionAlignment(
      Qt::AlignRight | (kind == ThresholdKind::ShareLevel ? Qt::AlignTop : Qt::AlignBottom));
  t.label->setColor(t.color.darker(130));
  t.label->setFont(smallFont(7.5));
  t.label->setText(QString::fromUtf8(thresholdSymbol(kind)));
  t.value = kNaN;
  // Labels of one row step leftwards, so that close thresholds do not print over each other.
  int sameRow = 0;
  for (const Threshold& other : column.thresholds) sameRow += other.row == t.row ? 1 : 0;
  t.labelX = 0.995 - 0.07 * sameRow;
  column.thresholds.push_back(t);
}

void TimePlots::setWindow(double seconds) {
  window_ = std::clamp(seconds, kMinWindow, kMaxWindow);
  dirty_ = true;
  if (following_) {
    const double end = std::max(store_.latestTime(), window_);
    applyTimeRange(QCPRange(end - window_, end));
  }
}

void TimePlots::setFollowing(bool following) {
  if (following_ == following) return;
  following_ = following;
  setInteractions(following_ ? QCP::Interactions() : QCP::iRangeDrag | QCP::iRangeZoom);
  setNotAntialiasedElements(following_ ? QCP::aePlottables : QCP::aeNone);
  if (following_) cursor_.reset();
  dirty_ = true;
  emit followingChanged(following_);
}

void TimePlots::setParameters(const core::ControlParameters& parameters) {
  parameters_ = parameters;
  updateThresholds();
  dirty_ = true;
}

void TimePlots::setCursorTime(std::optional<double> time) {
  cursor_ = time;
  dirty_ = true;
  if (time) emit cursorMoved(*time);
}

void TimePlots::centreOn(double time) {
  const QCPRange range = timeRange();
  const double half = 0.5 * range.size();
  applyTimeRange(QCPRange(time - half, time + half));
  rescaleValues();  // the values there, whatever the view showed before
  dirty_ = true;
}

void TimePlots::showRange(double lower, double upper) {
  setFollowing(false);
  if (!(upper > lower)) upper = lower + window_;
  applyTimeRange(QCPRange(lower, upper));
  rescaleValues();
  dirty_ = true;
}

void TimePlots::setGhost(const std::array<std::vector<StateSpan>, app::kMaxRobots>& states,
                         std::vector<GhostTransition> transitions) {
  ghost_ = true;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    Column& column = columns_[c];
    column.ghostStates = c < states.size() ? states[c] : std::vector<StateSpan>{};
    column.ghostMarkers.clear();
  }
  for (GhostTransition& t : transitions) {
    if (t.robot < 0 || t.robot >= static_cast<int>(columns_.size())) continue;
    columns_[static_cast<std::size_t>(t.robot)].ghostMarkers.push_back(
        {t.time, std::move(t.text), kGhostColour});
  }
  dirty_ = true;
}

void TimePlots::clearGhost() {
  ghost_ = false;
  for (Column& column : columns_) {
    column.ghostStates.clear();
    column.ghostMarkers.clear();
  }
  dirty_ = true;
}

int TimePlots::ghostMarkerCount(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return 0;
  return static_cast<int>(columns_[static_cast<std::size_t>(robot)].ghostLines[0].used());
}

void TimePlots::setOverlay(const RunSnapshot& run, double offset) {
  clearOverlay();
  for (std::size_t c = 0; c < columns_.size() && static_cast<int>(c) < run.robotCount; ++c) {
    Column& column = columns_[c];
    for (int s = 0; s < kSignalCount; ++s) {
      QCPGraph* mine = column.graphs[static_cast<std::size_t>(s)];
      if (mine == nullptr) continue;
      QVector<QCPGraphData> data = run.series[c][static_cast<std::size_t>(s)];
      for (QCPGraphData& d : data) d.key += offset;
      QCPGraph* graph = addGraph(mine->keyAxis(), mine->valueAxis());
      graph->data()->set(data, true);
      QColor colour = mine->pen().color();
      colour.setAlpha(110);
      graph->setPen(QPen(colour, 1.0, Qt::DashLine));
      graph->setName(mine->name() + QStringLiteral(" (") + run.label + QStringLiteral(")"));
      graph->setAdaptiveSampling(true);
      graph->setSelectable(QCP::stNone);
      column.overlayGraphs[static_cast<std::size_t>(s)] = graph;
    }
  }
  dirty_ = true;
}

void TimePlots::clearOverlay() {
  for (Column& column : columns_) {
    for (QCPGraph*& graph : column.overlayGraphs) {
      if (graph != nullptr) removeGraph(graph);
      graph = nullptr;
    }
  }
  dirty_ = true;
}

int TimePlots::overlayGraphCount() const {
  int count = 0;
  for (const Column& column : columns_) {
    for (const QCPGraph* graph : column.overlayGraphs) count += graph != nullptr ? 1 : 0;
  }
  return count;
}

QCPGraph* TimePlots::overlayGraph(SignalId id, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return nullptr;
  return columns_[static_cast<std::size_t>(robot)].overlayGraphs[static_cast<std::size_t>(id)];
}

QCPRange TimePlots::timeRange() const {
  return columns_.front().band->axis(QCPAxis::atBottom)->range();
}

void TimePlots::applyTimeRange(const QCPRange& range) {
  settingRange_ = true;
  for (const Column& column : columns_) {
    for (QCPAxisRect* rect : rectsOf(column)) rect->axis(QCPAxis::atBottom)->setRange(range);
  }
  settingRange_ = false;
}

void TimePlots::onTimeRangeChanged(const QCPRange& range) {
  if (settingRange_) return;
  applyTimeRange(range);  // a drag or zoom in one plot moves them all
  dirty_ = true;
}

void TimePlots::updateThresholds() {
  const core::ControlParameters& p = parameters_;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const app::RobotTelemetry& latest = store_.latest().robots[c];
    const double captured = latest.initialVerticalForce;  // f_z,i^w, NaN before
    for (Threshold& t : columns_[c].thresholds) {
      double value = kNaN;
      switch (t.kind) {
        case ThresholdKind::ShareLevel:
          value = p.shareRatio * captured;
          break;
        case ThresholdKind::WithdrawLevel:
          value = p.withdrawRatio * captured;
          break;
        case ThresholdKind::Lift:
          value = p.liftThreshold;
          break;
        case ThresholdKind::Pull:
          value = p.pullThreshold;
          break;
        case ThresholdKind::PushBack:
          value = -p.pullThreshold;
          break;
        case ThresholdKind::VirtualAngle:
          value = p.virtualAngleThreshold;
          break;
        case ThresholdKind::SlipVelocity:
          value = p.slipVelocityThreshold;
          break;
        case ThresholdKind::ServoTolerance:
          value = p.servoTolerance * signalInfo(SignalId::ServoError).scale;
          break;
      }
      t.value = std::isfinite(value) ? value : kNaN;
      const bool visible = std::isfinite(t.value);
      for (int i = 0; i < 2; ++i) {
        QCPItemStraightLine* line = t.lines[i];
        if (line == nullptr) continue;
        const double y = i == 0 ? t.value : -t.value;
        line->setVisible(visible);
        if (visible) {
          line->point1->setCoords(0.0, y);
          line->point2->setCoords(1.0, y);
        }
      }
      t.label->setVisible(visible);
      if (visible) t.label->position->setCoords(t.labelX, t.value);
    }
  }
}

void TimePlots::updateMarkers() {
  for (Column& column : columns_) column.markers.clear();
  for (const LogEntry& e : log_.entries()) {
    Marker marker;
    marker.time = e.time;
    switch (e.kind) {
      case LogEntry::Kind::Transition:
        marker.color = kTransitionColour;
        marker.text =
            QStringLiteral("t = %1 s  robot %2\n%3\nguard: %4%5")
                .arg(QString::number(e.time, 'f', 3))
                .arg(e.robot)
                .arg(e.summary(), e.guard,
                     e.values.empty() ? QString() : QStringLiteral("\n") + e.valuesText());
        break;
      case LogEntry::Kind::ParameterChange:
        marker.color = kParameterColour;
        marker.text = QStringLiteral("t = %1 s\n%2").arg(QString::number(e.time, 'f', 3), e.text);
        break;
      case LogEntry::Kind::HoldEntered:
      case LogEntry::Kind::HoldCleared:
        marker.color = kHoldColour;
        marker.text = QStringLiteral("t = %1 s  robot %2\n%3")
                          .arg(QString::number(e.time, 'f', 3))
                          .arg(e.robot)
                          .arg(e.text);
        break;
      default:
        continue;
    }
    if (e.robot >= 0 && e.robot < static_cast<int>(columns_.size())) {
      columns_[static_cast<std::size_t>(e.robot)].markers.push_back(marker);
    } else {
      for (Column& column : columns_) column.markers.push_back(marker);
    }
  }
  const QCPRange range = timeRange();
  for (Column& column : columns_) {
    drawMarkerLines(column.markerLines, column.markers, range, 1.0, Qt::DashDotLine);
    drawMarkerLines(column.ghostLines, ghost_ ? column.ghostMarkers : std::vector<Marker>{}, range,
                    1.3, Qt::DotLine);
  }
}

void TimePlots::drawMarkerLines(std::array<ItemPool<QCPItemStraightLine>, kPlotRowCount + 1>& pools,
                                const std::vector<Marker>& markers, const QCPRange& range,
                                double width, Qt::PenStyle style) {
  for (auto& pool : pools) pool.begin();
  for (const Marker& marker : markers) {
    if (marker.time < range.lower || marker.time > range.upper) continue;
    for (auto& pool : pools) {
      QCPItemStraightLine* line = pool.next();
      line->setPen(QPen(marker.color, width, style));
      line->point1->setCoords(marker.time, 0.0);
      line->point2->setCoords(marker.time, 1.0);
    }
  }
  for (auto& pool : pools) pool.end();
}

void TimePlots::updateStateBand(Column& column, int robot) {
  column.stateRects.begin();
  column.stateLabels.begin();
  column.ghostRects.begin();
  column.ghostLabels.begin();
  if (ghost_) {
    drawSpanRange(column, store_.states(robot), 1.0, 0.52, column.stateRects, column.stateLabels,
                  false);
    drawSpanRange(column, column.ghostStates, 0.48, 0.0, column.ghostRects, column.ghostLabels,
                  true);
  } else {
    drawSpanRange(column, store_.states(robot), 1.0, 0.0, column.stateRects, column.stateLabels,
                  false);
  }
  column.stateRects.end();
  column.stateLabels.end();
  column.ghostRects.end();
  column.ghostLabels.end();
}

template <typename Spans>
void TimePlots::drawSpanRange(Column& column, const Spans& spans, double top, double bottom,
                              ItemPool<QCPItemRect>& rects, ItemPool<QCPItemText>& labels,
                              bool ghost) {
  const QCPRange range = timeRange();
  const double pixelsPerSecond = column.band->width() / std::max(1e-9, range.size());
  const QFont font = smallFont(7.5);
  const QFontMetricsF metrics(font);
  for (const StateSpan& span : spans) {
    if (span.end < range.lower || span.start > range.upper) continue;
    QCPItemRect* rect = rects.next();
    rect->topLeft->setCoords(span.start, top);
    rect->bottomRight->setCoords(span.end, bottom);
    const QColor colour = stateColour(span.machine, span.state);
    if (span.hold) {
      rect->setBrush(QBrush(kHoldColour.lighter(160), Qt::BDiagPattern));
    } else if (ghost) {
      rect->setBrush(QBrush(colour, Qt::Dense3Pattern));  // the replay: hatched, same colour
    } else {
      rect->setBrush(QBrush(colour));
    }
    rect->setPen(QPen(colour.darker(ghost ? 170 : 140), 0.8, ghost ? Qt::DashLine : Qt::SolidLine));
    const double visibleStart = std::max(span.start, range.lower);
    const double visibleEnd = std::min(span.end, range.upper);
    // The machine and the state ("H2R MoveBack"), else the state alone where a short state has
    // no room for both, else no label (the cursor readout names it).
    const QString state = QString::fromUtf8(machineStateName(span.machine, span.state));
    const QString suffix = span.hold ? QStringLiteral(" (hold)") : QString();
    const QString prefix = ghost ? QStringLiteral("what-if: ") : QString();
    const QString full = prefix + QString::fromUtf8(app::machineKindName(span.machine)) +
                         QLatin1Char(' ') + state + suffix;
    const double room = (visibleEnd - visibleStart) * pixelsPerSecond - 6.0;
    QString name;
    if (metrics.horizontalAdvance(full) <= room) {
      name = full;
    } else if (metrics.horizontalAdvance(prefix + state + suffix) <= room) {
      name = prefix + state + suffix;
    }
    if (!name.isEmpty()) {
      QCPItemText* label = labels.next();
      label->position->setCoords(0.5 * (visibleStart + visibleEnd), 0.5 * (top + bottom));
      label->setText(name);
      label->setFont(font);
    }
  }
}

void TimePlots::updateCursor() {
  for (Column& column : columns_) {
    for (auto& pool : column.cursorLines) {
      pool.begin();
      if (cursor_) {
        QCPItemStraightLine* line = pool.next();
        line->setPen(QPen(QColor(220, 0, 60), 1.2));
        line->point1->setCoords(*cursor_, 0.0);
        line->point2->setCoords(*cursor_, 1.0);
      }
      pool.end();
    }
  }
}

void TimePlots::rescaleValues() {
  const QCPRange range = timeRange();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    Column& column = columns_[c];
    for (int r = 0; r < kPlotRowCount; ++r) {
      QCPAxisRect* rect = column.rects[static_cast<std::size_t>(r)];
      for (const QCPAxis::AxisType side : {QCPAxis::atLeft, QCPAxis::atRight}) {
        QCPAxis* axis = rect->axis(side);
        if (!axis->visible()) continue;
        bool found = false;
        QCPRange values;
        for (const auto* graphs : {&column.graphs, &column.overlayGraphs}) {
          for (QCPGraph* graph : *graphs) {
            if (graph == nullptr || graph->valueAxis() != axis) continue;
            bool foundHere = false;
            const QCPRange r2 = graph->getValueRange(foundHere, QCP::sdBoth, range);
            if (!foundHere) continue;
            values =
                found ? QCPRange(std::min(values.lower, r2.lower), std::max(values.upper, r2.upper))
                      : r2;
            found = true;
          }
        }
        for (const Threshold& t : column.thresholds) {
          if (!std::isfinite(t.value) || (t.rightAxis != (side == QCPAxis::atRight)) ||
              column.rects[static_cast<std::size_t>(t.row)] != rect) {
            continue;
          }
          const double low = t.mirrored ? -std::abs(t.value) : t.value;
          const double high = t.mirrored ? std::abs(t.value) : t.value;
          values = found ? QCPRange(std::min(values.lower, low), std::max(values.upper, high))
                         : QCPRange(low, high);
          found = true;
        }
        if (!found) {
          axis->setRange(-1.0, 1.0);
          continue;
        }
        double span = values.size();
        if (span < 1e-9) span = std::max(1e-3, std::abs(values.center()) * 0.2);
        axis->setRange(values.lower - 0.08 * span, values.upper + 0.12 * span);
      }
    }
  }
}

// As many value ticks as each plot's height has room for (≈ 32 px a label, 2 to 5), so a short
// row — ‖e‖ beside the force row — does not stack its labels. Run after each layout (resize, rows
// shown or hidden, a new layout): the ticks of this pass were made before it, so a changed count
// asks for one more replot.
void TimePlots::fitTickCounts() {
  bool changed = false;
  for (QCPAxisRect* rect : axisRects()) {
    for (QCPAxis* axis : rect->axes(QCPAxis::atLeft | QCPAxis::atRight)) {
      const int count = std::clamp(rect->height() / 32, 2, 5);
      if (axis->ticker()->tickCount() == count) continue;
      axis->ticker()->setTickCount(count);
      changed = true;
    }
  }
  if (changed) replot(QCustomPlot::rpQueuedReplot);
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
    applyTimeRange(QCPRange(end - window_, end));
  }
  if (storeChanged) updateThresholds();  // f_z,i^w may have been captured
  updateMarkers();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    updateStateBand(columns_[c], static_cast<int>(c));
  }
  updateCursor();
  if (following_) rescaleValues();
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
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return nullptr;
  return columns_[static_cast<std::size_t>(robot)].graphs[static_cast<std::size_t>(id)];
}

double TimePlots::thresholdValue(ThresholdKind kind, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return kNaN;
  for (const Threshold& t : columns_[static_cast<std::size_t>(robot)].thresholds) {
    if (t.kind == kind) return t.value;
  }
  return kNaN;
}

bool TimePlots::thresholdVisible(ThresholdKind kind, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return false;
  for (const Threshold& t : columns_[static_cast<std::size_t>(robot)].thresholds) {
    if (t.kind == kind) return t.lines[0]->visible();
  }
  return false;
}

QCPAxisRect* TimePlots::rowRect(PlotRow row, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size()) || row == PlotRow::None) {
    return nullptr;
  }
  return columns_[static_cast<std::size_t>(robot)].rects[static_cast<std::size_t>(row)];
}

QCPAxisRect* TimePlots::bandRect(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return nullptr;
  return columns_[static_cast<std::size_t>(robot)].band;
}

int TimePlots::markerCount(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return 0;
  return static_cast<int>(columns_[static_cast<std::size_t>(robot)].markerLines[0].used());
}

int TimePlots::columnAt(const QPointF& position) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    for (QCPAxisRect* rect : rectsOf(columns_[c])) {
      if (rect->rect().contains(position.toPoint())) return static_cast<int>(c);
    }
  }
  return -1;
}

QString TimePlots::toolTipAt(const QPoint& position) const {
  const int c = columnAt(position);
  if (c < 0) return {};
  const Column& column = columns_[static_cast<std::size_t>(c)];
  QCPAxis* time = column.band->axis(QCPAxis::atBottom);
  // The nearest marker within a few pixels.
  const Marker* nearest = nullptr;
  double best = kMarkerHoverPixels;
  for (const Marker& marker : column.markers) {
    const double distance = std::abs(time->coordToPixel(marker.time) - position.x());
    if (distance <= best) {
      best = distance;
      nearest = &marker;
    }
  }
  if (ghost_) {
    for (const Marker& marker : column.ghostMarkers) {
      const double distance = std::abs(time->coordToPixel(marker.time) - position.x());
      if (distance <= best) {
        best = distance;
        nearest = &marker;
      }
    }
  }
  if (nearest != nullptr) return nearest->text;
  if (column.band->rect().contains(position)) {
    const double t = time->pixelToCoord(position.x());
    if (const StateSpan* span = store_.stateAt(c, t)) {
      return QStringLiteral("%1 %2%3\n%4 s → %5 s (%6 s)")
          .arg(QString::fromUtf8(app::machineKindName(span->machine)),
               QString::fromUtf8(machineStateName(span->machine, span->state)),
               span->hold ? QStringLiteral(" — safe hold") : QString(),
               QString::number(span->start, 'f', 3), QString::number(span->end, 'f', 3),
               QString::number(span->end - span->start, 'f', 3));
    }
  }
  return {};
}

void TimePlots::mousePressEvent(QMouseEvent* event) {
  const int c = columnAt(event->position());
  if (event->button() == Qt::LeftButton && c >= 0) {
    // A click pauses the view and reads every signal at that time.
    const double t = columns_[static_cast<std::size_t>(c)]
                         .band->axis(QCPAxis::atBottom)
                         ->pixelToCoord(event->position().x());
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
