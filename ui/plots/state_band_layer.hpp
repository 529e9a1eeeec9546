// The state band under the time plots: each machine's states over time as coloured spans named
// where they have room, safe holds hatched red; with a what-if ghost, the recorded states in the
// band's upper half and the replay's in its lower half.
#pragma once

#include <qcustomplot.h>

#include <QPoint>
#include <QString>
#include <array>
#include <vector>

#include "ui/model/signal_store.hpp"
#include "ui/plots/item_pool.hpp"
#include "ui/plots/time_plot_grid.hpp"

namespace handover::ui {

class StateBandLayer {
 public:
  StateBandLayer(TimePlotGrid& grid, const SignalStore& store) : grid_(grid), store_(store) {}

  // No columns, no ghost (the grid was reset, its items deleted).
  void reset();
  // The pools of the grid's next column, in its band.
  void addColumn(int index);

  // The what-if replay's states per robot, drawn under the recorded ones. Replaces any.
  void setGhostStates(const std::array<std::vector<StateSpan>, app::kMaxRobots>& states);
  void clearGhost();
  bool hasGhost() const { return ghost_; }

  // Draws every column's spans inside the view's time range.
  void update();
  // The state under a widget position in the column's band (empty: none).
  QString stateTextAt(int index, const QPoint& position) const;

 private:
  struct ColumnBand {
    ItemPool<QCPItemRect> stateRects;
    ItemPool<QCPItemText> stateLabels;
    std::vector<StateSpan> ghostStates;
    ItemPool<QCPItemRect> ghostRects;
    ItemPool<QCPItemText> ghostLabels;
  };

  void updateColumn(int robot);
  // The spans between `top` and `bottom` (band ratio) and their names where they have room.
  template <typename Spans>
  void drawSpanRange(int index, const Spans& spans, double top, double bottom,
                     ItemPool<QCPItemRect>& rects, ItemPool<QCPItemText>& labels, bool ghost);

  TimePlotGrid& grid_;
  const SignalStore& store_;
  std::vector<ColumnBand> columns_;
  bool ghost_ = false;
};

}  // namespace handover::ui
