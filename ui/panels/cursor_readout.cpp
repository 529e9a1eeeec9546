// CursorReadout: one row per signal (plus the state row), one column per robot.
#include "ui/panels/cursor_readout.hpp"

#include <QHeaderView>
#include <cmath>

namespace handover::ui {
namespace {

constexpr int kStateRow = 0;

}  // namespace

CursorReadout::CursorReadout(const SignalStore& store, QWidget* parent)
    : QTableWidget(parent), store_(store) {
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setAlternatingRowColors(true);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 3);
  verticalHeader()->setVisible(false);
  horizontalHeader()->setStretchLastSection(true);
  setToolTip(QStringLiteral("Every signal at the cursor (click the plots to pause and place it)"));
  configure(1);
}

void CursorReadout::configure(int robots) {
  robots_ = robots;
  clear();
  setColumnCount(1 + robots_);
  setRowCount(1 + kSignalCount);
  QStringList headers{QStringLiteral("signal")};
  for (int r = 0; r < robots_; ++r) headers << QStringLiteral("robot %1").arg(r);
  setHorizontalHeaderLabels(headers);
  setItem(kStateRow, 0, new QTableWidgetItem(QStringLiteral("state")));
  for (const SignalInfo& info : signalTable()) {
    const int row = 1 + static_cast<int>(info.id);
    const QString unit = QString::fromUtf8(info.unit) == QLatin1String("1")
                             ? QString()
                             : QStringLiteral(" [%1]").arg(QString::fromUtf8(info.unit));
    auto* name = new QTableWidgetItem(QString::fromUtf8(info.symbol) + unit);
    name->setToolTip(QString::fromUtf8(info.description));
    setItem(row, 0, name);
  }
  for (int row = 0; row < rowCount(); ++row) {
    for (int r = 0; r < robots_; ++r) {
      auto* cell = new QTableWidgetItem;
      cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(row, 1 + r, cell);
    }
  }
  setColumnWidth(0, 150);
  showAt(std::nullopt);
}

void CursorReadout::showAt(std::optional<double> time) {
  const double t = time.value_or(store_.latestTime());
  for (int r = 0; r < robots_; ++r) {
    const StateSpan* span = store_.stateAt(r, t);
    item(kStateRow, 1 + r)
        ->setText(span == nullptr
                      ? QStringLiteral("—")
                      : QStringLiteral("%1 %2%3").arg(
                            QString::fromUtf8(app::machineKindName(span->machine)),
                            QString::fromUtf8(machineStateName(span->machine, span->state)),
                            span->hold ? QStringLiteral(" (hold)") : QString()));
    for (const SignalInfo& info : signalTable()) {
      const double value = store_.valueAt(info.id, r, t);
      item(1 + static_cast<int>(info.id), 1 + r)
          ->setText(std::isfinite(value) ? QString::number(value, 'g', 5) : QStringLiteral("—"));
    }
  }
  setHorizontalHeaderItem(
      0, new QTableWidgetItem(time ? QStringLiteral("t = %1 s (cursor)").arg(t, 0, 'f', 3)
                                   : QStringLiteral("t = %1 s (newest)").arg(t, 0, 'f', 3)));
}

QString CursorReadout::valueText(SignalId id, int robot) const {
  const QTableWidgetItem* cell = item(1 + static_cast<int>(id), 1 + robot);
  return cell != nullptr ? cell->text() : QString();
}

QString CursorReadout::stateText(int robot) const {
  const QTableWidgetItem* cell = item(kStateRow, 1 + robot);
  return cell != nullptr ? cell->text() : QString();
}

QString CursorReadout::heading() const {
  const QTableWidgetItem* header = horizontalHeaderItem(0);
  return header != nullptr ? header->text() : QString();
}

}  // namespace handover::ui
