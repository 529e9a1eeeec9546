// StateBandLayer: the state spans and their labels in each column's band, recorded and what-if,
// and the hover text of a span.
#include "ui/plots/state_band_layer.hpp"

#include <QFontMetricsF>
#include <algorithm>

#include "ui/plots/plot_style.hpp"

namespace handover::ui {
namespace {

// A colour per state, by the state's index within its machine (the same state always looks
// the same); light enough to read black text on.
QColor machineStateColour(app::MachineKind machine, int state) {
  static const QColor palette[] = {
      QColor(198, 219, 239), QColor(253, 208, 162), QColor(199, 233, 192), QColor(218, 218, 235),
      QColor(252, 187, 161), QColor(255, 237, 160), QColor(204, 235, 197), QColor(222, 203, 228)};
  const int offset = machine == app::MachineKind::R2H ? 3 : 0;
  return palette[(state + offset) % 8];
}

}  // namespace

void StateBandLayer::reset() {
  columns_.clear();
  ghost_ = false;
}

void StateBandLayer::addColumn(int index) {
  QCustomPlot* plot = &grid_.plot();
  QCPAxisRect* band = grid_.column(index).band;
  QCPLayer* markers = grid_.markerLayer();
  ColumnBand& column = columns_.emplace_back();
  column.stateRects = ItemPool<QCPItemRect>(plot, band);
  column.stateLabels = ItemPool<QCPItemText>(plot, band, markers);
  column.ghostRects = ItemPool<QCPItemRect>(plot, band);
  column.ghostLabels = ItemPool<QCPItemText>(plot, band, markers);
}

void StateBandLayer::setGhostStates(
    const std::array<std::vector<StateSpan>, app::kMaxRobots>& states) {
  ghost_ = true;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    columns_[c].ghostStates = c < states.size() ? states[c] : std::vector<StateSpan>{};
  }
}

void StateBandLayer::clearGhost() {
  ghost_ = false;
  for (ColumnBand& column : columns_) column.ghostStates.clear();
}

void StateBandLayer::update() {
  for (std::size_t c = 0; c < columns_.size(); ++c) updateColumn(static_cast<int>(c));
}

void StateBandLayer::updateColumn(int robot) {
  ColumnBand& column = columns_[static_cast<std::size_t>(robot)];
  column.stateRects.begin();
  column.stateLabels.begin();
  column.ghostRects.begin();
  column.ghostLabels.begin();
  if (ghost_) {
    drawSpanRange(robot, store_.states(robot), 1.0, 0.52, column.stateRects, column.stateLabels,
                  false);
    drawSpanRange(robot, column.ghostStates, 0.48, 0.0, column.ghostRects, column.ghostLabels,
                  true);
  } else {
    drawSpanRange(robot, store_.states(robot), 1.0, 0.0, column.stateRects, column.stateLabels,
                  false);
  }
  column.stateRects.end();
  column.stateLabels.end();
  column.ghostRects.end();
  column.ghostLabels.end();
}

template <typename Spans>
void StateBandLayer::drawSpanRange(int index, const Spans& spans, double top, double bottom,
                                   ItemPool<QCPItemRect>& rects, ItemPool<QCPItemText>& labels,
                                   bool ghost) {
  const QCPRange range = grid_.timeRange();
  const double pixelsPerSecond = grid_.column(index).band->width() / std::max(1e-9, range.size());
  const QFont font = smallFont(7.5);
  const QFontMetricsF metrics(font);
  for (const StateSpan& span : spans) {
    if (span.end < range.lower || span.start > range.upper) continue;
    QCPItemRect* rect = rects.next();
    rect->topLeft->setCoords(span.start, top);
    rect->bottomRight->setCoords(span.end, bottom);
    const QColor colour = machineStateColour(span.machine, span.state);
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

QString StateBandLayer::stateTextAt(int index, const QPoint& position) const {
  const QCPAxisRect* band = grid_.column(index).band;
  if (!band->rect().contains(position)) return {};
  const double t = band->axis(QCPAxis::atBottom)->pixelToCoord(position.x());
  if (const StateSpan* span = store_.stateAt(index, t)) {
    return QStringLiteral("%1 %2%3\n%4 s → %5 s (%6 s)")
        .arg(QString::fromUtf8(app::machineKindName(span->machine)),
             QString::fromUtf8(machineStateName(span->machine, span->state)),
             span->hold ? QStringLiteral(" — safe hold") : QString(),
             QString::number(span->start, 'f', 3), QString::number(span->end, 'f', 3),
             QString::number(span->end - span->start, 'f', 3));
  }
  return {};
}

}  // namespace handover::ui
