// TimeSeriesLayer: the rows' graphs and legends, the compare overlay, the value axes' ranges and
// tick counts.
#include "ui/plots/time_series_layer.hpp"

#include <algorithm>
#include <cmath>

#include "ui/plots/plot_style.hpp"

namespace handover::ui {

void TimeSeriesLayer::addRow(int index, PlotRow row) {
  QCustomPlot* plot = &grid_.plot();
  const TimePlotColumn& column = grid_.column(index);
  ColumnGraphs& graphs = columns_[static_cast<std::size_t>(index)];
  QCPAxisRect* rect = column.rects[static_cast<std::size_t>(row)];
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignLeft);
  legend->setLayer(QStringLiteral("legend"));
  legend->setFont(smallFont(7.5));
  legend->setBrush(QColor(255, 255, 255, 200));
  legend->setBorderPen(QPen(QColor(200, 200, 200)));
  legend->setRowSpacing(0);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setWrap(3);
  if (row == PlotRow::Slip && column.runs(app::MachineKind::R2RGiver)) {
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
    QCPGraph* graph = plot->addGraph(rect->axis(QCPAxis::atBottom), valueAxis);
    graph->setData(store_.series(info.id, index));
    graph->setPen(QPen(info.color, 1.0, info.style));
    graph->setName(QStringLiteral("%1%2").arg(
        QString::fromUtf8(info.symbol), info.rightAxis ? QStringLiteral(" (right)") : QString()));
    graph->setAdaptiveSampling(true);
    graph->addToLegend(legend);
    graphs.graphs[static_cast<std::size_t>(info.id)] = graph;
    any = true;
  }
  if (!any) {
    legend->setVisible(false);
    auto* note = new QCPItemText(plot);
    note->setClipAxisRect(rect);
    note->position->setAxisRect(rect);
    note->position->setType(QCPItemPosition::ptAxisRectRatio);
    note->position->setCoords(0.5, 0.5);
    note->setText(QStringLiteral("this robot does not servo"));
    note->setColor(QColor(140, 140, 140));
    note->setFont(smallFont(8));
  }
}

void TimeSeriesLayer::hideGraphsOfHiddenRows() {
  for (int r = 0; r < kPlotRowCount; ++r) {
    if (grid_.rowShown(r)) continue;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const QCPAxisRect* rect =
          grid_.column(static_cast<int>(c)).rects[static_cast<std::size_t>(r)];
      for (QCPGraph* graph : columns_[c].graphs) {
        if (graph != nullptr && graph->keyAxis()->axisRect() == rect) graph->setVisible(false);
      }
    }
  }
}

QCPGraph* TimeSeriesLayer::graph(SignalId id, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return nullptr;
  return columns_[static_cast<std::size_t>(robot)].graphs[static_cast<std::size_t>(id)];
}

void TimeSeriesLayer::setOverlay(const RunSnapshot& run, double offset) {
  clearOverlay();
  QCustomPlot& plot = grid_.plot();
  for (std::size_t c = 0; c < columns_.size() && static_cast<int>(c) < run.robotCount; ++c) {
    ColumnGraphs& column = columns_[c];
    for (int s = 0; s < kSignalCount; ++s) {
      QCPGraph* mine = column.graphs[static_cast<std::size_t>(s)];
      if (mine == nullptr) continue;
      QVector<QCPGraphData> data = run.series[c][static_cast<std::size_t>(s)];
      for (QCPGraphData& d : data) d.key += offset;
      QCPGraph* graph = plot.addGraph(mine->keyAxis(), mine->valueAxis());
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
}

void TimeSeriesLayer::clearOverlay() {
  QCustomPlot& plot = grid_.plot();
  for (ColumnGraphs& column : columns_) {
    for (QCPGraph*& graph : column.overlayGraphs) {
      if (graph != nullptr) plot.removeGraph(graph);
      graph = nullptr;
    }
  }
}

int TimeSeriesLayer::overlayGraphCount() const {
  int count = 0;
  for (const ColumnGraphs& column : columns_) {
    for (const QCPGraph* graph : column.overlayGraphs) count += graph != nullptr ? 1 : 0;
  }
  return count;
}

QCPGraph* TimeSeriesLayer::overlayGraph(SignalId id, int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return nullptr;
  return columns_[static_cast<std::size_t>(robot)].overlayGraphs[static_cast<std::size_t>(id)];
}

void TimeSeriesLayer::rescaleValues(const ThresholdLayer& thresholds) {
  const QCPRange range = grid_.timeRange();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    ColumnGraphs& column = columns_[c];
    for (int r = 0; r < kPlotRowCount; ++r) {
      QCPAxisRect* rect = grid_.column(static_cast<int>(c)).rects[static_cast<std::size_t>(r)];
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
        thresholds.extendValueRange(static_cast<int>(c), rect, side == QCPAxis::atRight, values,
                                    found);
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

// As many value ticks as each plot's height has room for (about 32 px a label, 2 to 5), so that
// a short row — ‖e‖ beside the force row — does not stack its labels. Runs after each layout
// (resize, rows shown or hidden, a new layout): the ticks of this pass were made before it, so a
// changed count asks for one more replot.
void TimeSeriesLayer::fitTickCounts() {
  QCustomPlot& plot = grid_.plot();
  bool changed = false;
  for (QCPAxisRect* rect : plot.axisRects()) {
    for (QCPAxis* axis : rect->axes(QCPAxis::atLeft | QCPAxis::atRight)) {
      const int count = std::clamp(rect->height() / 32, 2, 5);
      if (axis->ticker()->tickCount() == count) continue;
      axis->ticker()->setTickCount(count);
      changed = true;
    }
  }
  if (changed) plot.replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace handover::ui
