// The markers on the time plots: the event log's transitions, parameter changes and safe holds
// as vertical lines through a robot's rows and band (hover: what happened), and a what-if
// replay's transitions as dotted ones.
#pragma once

#include <qcustomplot.h>

#include <QColor>
#include <QString>
#include <vector>

#include "ui/model/event_log.hpp"
#include "ui/plots/time_plot_grid.hpp"

namespace handover::ui {

class MarkerLayer {
 public:
  MarkerLayer(TimePlotGrid& grid, const EventLog& log) : grid_(grid), log_(log) {}

  // No columns, no ghost (the grid was reset, its items deleted).
  void reset();
  // The line pools of the grid's next column.
  void addColumn(int index);

  // Shows the what-if replay's transitions (none yet; addGhostTransition adds them) in place of
  // any before.
  void showGhost();
  // One of the replay's transitions, in the robot's column (ignored without such a column).
  void addGhostTransition(double time, int robot, QString text);
  void clearGhost();

  // Reads the log's markers and draws those inside the view's time range, then the ghost's.
  void update();
  int markerCount(int robot) const;       // markers drawn in the column
  int ghostMarkerCount(int robot) const;  // ghost markers drawn in the column
  // The hover text of the marker nearest to widget x in the column, within a few pixels;
  // nullptr: none that close.
  const QString* markerTextAt(int index, double x) const;

 private:
  struct Marker {
    double time = 0.0;
    QString text;
    QColor color;
  };
  struct ColumnMarkers {
    std::vector<Marker> markers;
    RowPools<QCPItemStraightLine> markerLines;
    std::vector<Marker> ghostMarkers;
    RowPools<QCPItemStraightLine> ghostLines;
  };

  // One line per row for each marker inside `range`; the pool's other lines hidden.
  static void drawMarkerLines(RowPools<QCPItemStraightLine>& pools,
                              const std::vector<Marker>& markers, const QCPRange& range,
                              double width, Qt::PenStyle style);

  TimePlotGrid& grid_;
  const EventLog& log_;
  std::vector<ColumnMarkers> columns_;
  bool ghost_ = false;
};

}  // namespace handover::ui
