// The signals on the time plots: each row's graphs drawn straight from the signal store's
// series, with their legend; another run's series as fainter overlay graphs (compare); the value
// axes fitted to what the view shows, and as many value ticks as a row has room for.
#pragma once

#include <qcustomplot.h>

#include <array>
#include <vector>

#include "ui/model/run_snapshot.hpp"
#include "ui/model/signal_store.hpp"
#include "ui/plots/threshold_layer.hpp"
#include "ui/plots/time_plot_grid.hpp"

namespace handover::ui {

class TimeSeriesLayer {
 public:
  TimeSeriesLayer(TimePlotGrid& grid, const SignalStore& store) : grid_(grid), store_(store) {}

  // No columns (the grid was reset, its graphs deleted).
  void reset() { columns_.clear(); }
  // Starts the grid's next column, whose rows addRow fills.
  void addColumn() { columns_.emplace_back(); }
  // The legend and the graphs of the signals the column's machines show in a row the grid has
  // just built (a note instead when it shows none).
  void addRow(int index, PlotRow row);
  // Hides the graphs of the rows the grid does not show.
  void hideGraphsOfHiddenRows();

  QCPGraph* graph(SignalId id, int robot) const;  // nullptr: that robot does not show it

  // Another run's signals as fainter dashed graphs on the same axes, its keys shifted by
  // `offset` seconds. Replaces any overlay.
  void setOverlay(const RunSnapshot& run, double offset);
  void clearOverlay();
  int overlayGraphCount() const;
  QCPGraph* overlayGraph(SignalId id, int robot) const;  // nullptr: none

  // Fits each shown value axis to the graphs (overlay included) and thresholds inside the view's
  // time range, with a little room above and below.
  void rescaleValues(const ThresholdLayer& thresholds);
  // As many value ticks as each rect's height has room for; replots when a count changed.
  void fitTickCounts();

 private:
  struct ColumnGraphs {
    std::array<QCPGraph*, kSignalCount> graphs{};
    std::array<QCPGraph*, kSignalCount> overlayGraphs{};
  };

  TimePlotGrid& grid_;
  const SignalStore& store_;
  std::vector<ColumnGraphs> columns_;
};

}  // namespace handover::ui
