// MarkerLayer: the log's markers and the what-if ghost's, their lines in every row and the
// band, and their hover texts.
#include "ui/plots/marker_layer.hpp"

#include <cmath>
#include <utility>

#include "ui/plots/plot_style.hpp"

namespace handover::ui {
namespace {

constexpr double kMarkerHoverPixels = 5.0;

const QColor kTransitionColour(90, 90, 90);
const QColor kParameterColour(0, 90, 160);
const QColor kGhostColour(230, 120, 0);  // the what-if replay's transitions

}  // namespace

void MarkerLayer::reset() {
  columns_.clear();
  ghost_ = false;
}

void MarkerLayer::addColumn(int index) {
  ColumnMarkers& column = columns_.emplace_back();
  column.markerLines = grid_.rowPools<QCPItemStraightLine>(index);
  column.ghostLines = grid_.rowPools<QCPItemStraightLine>(index);
}

void MarkerLayer::showGhost() {
  ghost_ = true;
  for (ColumnMarkers& column : columns_) column.ghostMarkers.clear();
}

void MarkerLayer::addGhostTransition(double time, int robot, QString text) {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return;
  columns_[static_cast<std::size_t>(robot)].ghostMarkers.push_back(
      {time, std::move(text), kGhostColour});
}

void MarkerLayer::clearGhost() {
  ghost_ = false;
  for (ColumnMarkers& column : columns_) column.ghostMarkers.clear();
}

void MarkerLayer::update() {
  for (ColumnMarkers& column : columns_) column.markers.clear();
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
      for (ColumnMarkers& column : columns_) column.markers.push_back(marker);
    }
  }
  const QCPRange range = grid_.timeRange();
  for (ColumnMarkers& column : columns_) {
    drawMarkerLines(column.markerLines, column.markers, range, 1.0, Qt::DashDotLine);
    drawMarkerLines(column.ghostLines, ghost_ ? column.ghostMarkers : std::vector<Marker>{}, range,
                    1.3, Qt::DotLine);
  }
}

void MarkerLayer::drawMarkerLines(RowPools<QCPItemStraightLine>& pools,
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

int MarkerLayer::markerCount(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return 0;
  return static_cast<int>(columns_[static_cast<std::size_t>(robot)].markerLines[0].used());
}

int MarkerLayer::ghostMarkerCount(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(columns_.size())) return 0;
  return static_cast<int>(columns_[static_cast<std::size_t>(robot)].ghostLines[0].used());
}

const QString* MarkerLayer::markerTextAt(int index, double x) const {
  const ColumnMarkers& column = columns_[static_cast<std::size_t>(index)];
  const QCPAxis* time = grid_.column(index).band->axis(QCPAxis::atBottom);
  // The nearest marker within a few pixels.
  const Marker* nearest = nullptr;
  double best = kMarkerHoverPixels;
  for (const Marker& marker : column.markers) {
    const double distance = std::abs(time->coordToPixel(marker.time) - x);
    if (distance <= best) {
      best = distance;
      nearest = &marker;
    }
  }
  if (ghost_) {
    for (const Marker& marker : column.ghostMarkers) {
      const double distance = std::abs(time->coordToPixel(marker.time) - x);
      if (distance <= best) {
        best = distance;
        nearest = &marker;
      }
    }
  }
  return nearest != nullptr ? &nearest->text : nullptr;
}

}  // namespace handover::ui
