// The cursor on the time plots: a vertical line at one time through every robot's rows and
// band (the cursor readout panel lists the signals' values there).
#pragma once

#include <qcustomplot.h>

#include <optional>
#include <vector>

#include "ui/plots/time_plot_grid.hpp"

namespace handover::ui {

class CursorLayer {
 public:
  explicit CursorLayer(TimePlotGrid& grid) : grid_(grid) {}

  // No columns, no cursor (the grid was reset, its items deleted).
  void reset();
  // The line pools of the grid's next column.
  void addColumn(int index);

  void setTime(std::optional<double> time) { time_ = time; }  // nullopt hides it
  std::optional<double> time() const { return time_; }

  // Draws the line in every row and band, or hides it.
  void update();

 private:
  TimePlotGrid& grid_;
  std::vector<RowPools<QCPItemStraightLine>> columns_;  // per column
  std::optional<double> time_;
};

}  // namespace handover::ui
