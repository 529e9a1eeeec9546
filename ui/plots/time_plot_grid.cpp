// TimePlotGrid: the layout of the time plots' rows and columns, the rows shown, the shared time
// axis.
#include "ui/plots/time_plot_grid.hpp"

#include <algorithm>

#include "ui/plots/plot_style.hpp"

namespace handover::ui {
namespace {

// The plot layout's rows: the column titles, the plot rows, the state band.
constexpr int kGridTitleRow = 0;
constexpr int kGridFirstPlotRow = 1;
constexpr int kGridBandRow = kGridFirstPlotRow + kPlotRowCount;

QString plotRowAxisLabel(PlotRow row) {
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

double plotRowStretch(PlotRow row) {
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

// What the rows and the band share: the margin group, drag and zoom, dotted grids, small fonts.
void setUpTimePlotRect(QCPAxisRect* rect, QCPMarginGroup* marginGroup) {
  rect->setMarginGroup(QCP::msLeft | QCP::msRight, marginGroup);
  rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  x->setTickLabels(false);
  x->grid()->setPen(QPen(QColor(225, 225, 225), 0, Qt::DotLine));
  rect->axis(QCPAxis::atLeft)->grid()->setPen(QPen(QColor(225, 225, 225), 0, Qt::DotLine));
  rect->axis(QCPAxis::atLeft)->setLabelFont(smallFont(8.5));
  rect->axis(QCPAxis::atLeft)->setTickLabelFont(smallFont(8));
}

}  // namespace

bool TimePlotColumn::runs(app::MachineKind kind) const {
  return std::find(machines.begin(), machines.end(), kind) != machines.end();
}

QCPLayer* TimePlotGrid::markerLayer() const {
  return plot_.layer(QStringLiteral("markers"));
}

void TimePlotGrid::reset(const std::vector<std::vector<app::MachineKind>>& machines) {
  plot_.clearItems();
  plot_.clearGraphs();
  plot_.plotLayout()->clear();  // deletes the axis rects, titles and legends
  delete marginGroup_;
  marginGroup_ = new QCPMarginGroup(&plot_);
  columns_.clear();
  columns_.resize(std::max<std::size_t>(1, machines.size()));
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    columns_[i].machines = i < machines.size() ? machines[i] : std::vector<app::MachineKind>{};
  }
}

void TimePlotGrid::addTitle(int index, const QString& title) {
  auto* heading = new QCPTextElement(&plot_, title, [] {
    QFont font;
    font.setBold(true);
    return font;
  }());
  plot_.plotLayout()->addElement(kGridTitleRow, index, heading);
}

QCPAxisRect* TimePlotGrid::addRowRect(int index, PlotRow row) {
  const int r = static_cast<int>(row);
  auto* rect = new QCPAxisRect(&plot_, true);
  column(index).rects[static_cast<std::size_t>(r)] = rect;
  plot_.plotLayout()->addElement(kGridFirstPlotRow + r, index, rect);
  setUpTimePlotRect(rect, marginGroup_);
  rect->axis(QCPAxis::atLeft)->setLabel(plotRowAxisLabel(row));
  return rect;
}

QCPAxisRect* TimePlotGrid::addBand(int index) {
  auto* band = new QCPAxisRect(&plot_, true);
  column(index).band = band;
  plot_.plotLayout()->addElement(kGridBandRow, index, band);
  setUpTimePlotRect(band, marginGroup_);
  band->setRangeDrag(Qt::Horizontal);
  band->setRangeZoom(Qt::Horizontal);
  QCPAxis* bandX = band->axis(QCPAxis::atBottom);
  bandX->setTickLabels(true);
  bandX->setTickLabelFont(smallFont(8));
  bandX->setLabel(QStringLiteral("t [s]"));
  bandX->setLabelFont(smallFont(8.5));
  QCPAxis* bandY = band->axis(QCPAxis::atLeft);
  bandY->setRange(0.0, 1.0);
  bandY->setTicks(false);
  bandY->setTickLabels(false);
  bandY->grid()->setVisible(false);
  bandY->setLabel(QStringLiteral("state"));
  bandY->setLabelFont(smallFont(8.5));
  return band;
}

void TimePlotGrid::finishLayout() {
  QCPLayoutGrid* layout = plot_.plotLayout();
  for (int r = 0; r < kPlotRowCount; ++r) {
    layout->setRowStretchFactor(kGridFirstPlotRow + r, plotRowStretch(static_cast<PlotRow>(r)));
  }
  layout->setRowStretchFactor(kGridTitleRow, 0.01);
  layout->setRowStretchFactor(kGridBandRow, 0.75);
  layout->setRowSpacing(2);
  rowShown_.fill(true);
}

void TimePlotGrid::setVisibleRows(const std::vector<PlotRow>& rows) {
  QCPLayoutGrid* layout = plot_.plotLayout();
  for (int r = 0; r < kPlotRowCount; ++r) {
    const auto row = static_cast<PlotRow>(r);
    const bool shown = std::find(rows.begin(), rows.end(), row) != rows.end();
    rowShown_[static_cast<std::size_t>(r)] = shown;
    // A hidden row: no margins, no minimum size and (almost) no stretch: it takes no space.
    layout->setRowStretchFactor(kGridFirstPlotRow + r, shown ? plotRowStretch(row) : 1e-6);
    for (TimePlotColumn& column : columns_) {
      QCPAxisRect* rect = column.rects[static_cast<std::size_t>(r)];
      rect->setVisible(shown);
      rect->setAutoMargins(shown ? QCP::msAll : QCP::msNone);
      rect->setMargins(QMargins());
      rect->setMinimumSize(0, 0);
    }
  }
  // The state band in proportion: a fifth of the rows shown, at most its usual 0.75.
  double shownStretch = 0.0;
  for (int r = 0; r < kPlotRowCount; ++r) {
    if (rowShown_[static_cast<std::size_t>(r)]) {
      shownStretch += plotRowStretch(static_cast<PlotRow>(r));
    }
  }
  layout->setRowStretchFactor(kGridBandRow, std::min(0.75, 0.2 * shownStretch));
}

std::vector<QCPAxisRect*> TimePlotGrid::rectsOf(const TimePlotColumn& column) const {
  std::vector<QCPAxisRect*> rects(column.rects.begin(), column.rects.end());
  rects.push_back(column.band);
  return rects;
}

int TimePlotGrid::columnAt(const QPointF& position) const {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    for (QCPAxisRect* rect : rectsOf(columns_[c])) {
      if (rect->rect().contains(position.toPoint())) return static_cast<int>(c);
    }
  }
  return -1;
}

QCPRange TimePlotGrid::timeRange() const {
  return columns_.front().band->axis(QCPAxis::atBottom)->range();
}

void TimePlotGrid::applyTimeRange(const QCPRange& range) {
  settingRange_ = true;
  for (const TimePlotColumn& column : columns_) {
    for (QCPAxisRect* rect : rectsOf(column)) rect->axis(QCPAxis::atBottom)->setRange(range);
  }
  settingRange_ = false;
}

}  // namespace handover::ui
