// The grid the time plots' layers draw in: one column per robot with an axis rect per plot row
// and the state band under them, the rows shown, and the one time axis every rect shares.
#pragma once

#include <qcustomplot.h>

#include <QString>
#include <array>
#include <vector>

#include "app/runtime/machine_kind.hpp"
#include "ui/model/signal_catalog.hpp"
#include "ui/plots/item_pool.hpp"

namespace handover::ui {

// One robot's column: the machines it runs, the axis rect of each plot row, the state band.
struct TimePlotColumn {
  std::vector<app::MachineKind> machines;
  std::array<QCPAxisRect*, kPlotRowCount> rects{};
  QCPAxisRect* band = nullptr;

  bool runs(app::MachineKind kind) const;
};

// An item pool per plot row of a column and one for its state band (the last).
template <typename Item>
using RowPools = std::array<ItemPool<Item>, kPlotRowCount + 1>;

class TimePlotGrid {
 public:
  explicit TimePlotGrid(QCustomPlot& plot) : plot_(plot) {}

  QCustomPlot& plot() const { return plot_; }
  // The layer of the markers, the cursor and the labels: above the state rectangles.
  QCPLayer* markerLayer() const;

  // Empties the plot (items, graphs, layout) and starts one column per entry of `machines` (at
  // least one); the columns' rects follow from addTitle, addRowRect and addBand.
  void reset(const std::vector<std::vector<app::MachineKind>>& machines);
  void addTitle(int index, const QString& title);
  // The axis rect of `row` in the column: its value axis labelled, dotted grids, drag and zoom.
  QCPAxisRect* addRowRect(int index, PlotRow row);
  // The state band under the column's rows: the time axis's tick labels, no value ticks.
  QCPAxisRect* addBand(int index);
  // The rows' stretch and spacing once every column is built; every row shown.
  void finishLayout();

  // Shows only these rows (the state band stays); the others take no space.
  void setVisibleRows(const std::vector<PlotRow>& rows);
  bool rowShown(int row) const { return rowShown_[static_cast<std::size_t>(row)]; }

  int columnCount() const { return static_cast<int>(columns_.size()); }
  bool hasColumn(int index) const { return index >= 0 && index < columnCount(); }
  TimePlotColumn& column(int index) { return columns_[static_cast<std::size_t>(index)]; }
  const TimePlotColumn& column(int index) const {
    return columns_[static_cast<std::size_t>(index)];
  }
  // The column's rects: its rows', then its band.
  std::vector<QCPAxisRect*> rectsOf(const TimePlotColumn& column) const;
  // The column whose rects hold a widget position; -1: none.
  int columnAt(const QPointF& position) const;

  // Pools of items on the marker layer, one per row of the column and one for its band.
  template <typename Item>
  RowPools<Item> rowPools(int index) const {
    const TimePlotColumn& c = column(index);
    RowPools<Item> pools;
    for (int r = 0; r < kPlotRowCount; ++r) {
      pools[static_cast<std::size_t>(r)] =
          ItemPool<Item>(&plot_, c.rects[static_cast<std::size_t>(r)], markerLayer());
    }
    pools[kPlotRowCount] = ItemPool<Item>(&plot_, c.band, markerLayer());
    return pools;
  }

  QCPRange timeRange() const;
  // Sets every rect's time axis; settingRange() is true meanwhile (their rangeChanged signals
  // are the plots' own, not a drag or zoom).
  void applyTimeRange(const QCPRange& range);
  bool settingRange() const { return settingRange_; }

 private:
  QCustomPlot& plot_;
  std::vector<TimePlotColumn> columns_;
  std::array<bool, kPlotRowCount> rowShown_{true, true, true, true};
  QCPMarginGroup* marginGroup_ = nullptr;
  bool settingRange_ = false;
};

}  // namespace handover::ui
