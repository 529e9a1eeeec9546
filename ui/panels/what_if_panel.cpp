// WhatIfPanel: the summary line and the comparison table.
#include "ui/panels/what_if_panel.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

namespace handover::ui {
namespace {

QString timeText(double t) {
  return std::isfinite(t) ? QString::number(t, 'f', 3) : QStringLiteral("—");
}

}  // namespace

WhatIfPanel::WhatIfPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("whatIfSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_ = new QTableWidget(0, 7, this);
  table_->setObjectName(QStringLiteral("whatIfTable"));
  table_->setHorizontalHeaderLabels({QStringLiteral("status"), QStringLiteral("robot"),
                                     QStringLiteral("machine"), QStringLiteral("transition"),
                                     QStringLiteral("recorded t [s]"),
                                     QStringLiteral("what-if t [s]"), QStringLiteral("shift [s]")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(QStringLiteral("Double-click: show that time in the plots"));
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    const QTableWidgetItem* item = table_->item(row, 0);
    if (item != nullptr) emit transitionActivated(item->data(Qt::UserRole).toDouble());
  });
  showIdle(
      QStringLiteral("Open a recording (File ▸ Open recording) and move any parameter: the "
                     "replay with the changed set is drawn beside the recorded run."));
}

void WhatIfPanel::showIdle(const QString& text) {
  summary_->setText(text);
  table_->setRowCount(0);
}

void WhatIfPanel::showRunning(const QString& description) {
  summary_->setText(QStringLiteral("re-running the replay with %1 …").arg(description));
}

void WhatIfPanel::showResult(const WhatIfResult& result) {
  QString text = QStringLiteral(
                     "<b>%1</b>: %2 moved, %3 appeared, %4 disappeared (replayed in "
                     "%5 ms)")
                     .arg(result.description.toHtmlEscaped())
                     .arg(result.moved)
                     .arg(result.appeared)
                     .arg(result.disappeared)
                     .arg(result.seconds * 1e3, 0, 'f', 0);
  for (const std::string& note : result.notes) {
    text +=
        QStringLiteral("<br><small>%1</small>").arg(QString::fromStdString(note).toHtmlEscaped());
  }
  summary_->setText(text);
  table_->setRowCount(static_cast<int>(result.comparison.size()));
  int row = 0;
  for (const app::TransitionComparison& c : result.comparison) {
    const double at = std::isfinite(c.replayedTime) ? c.replayedTime : c.recordedTime;
    auto* status = new QTableWidgetItem(QString::fromLatin1(app::comparisonStatusName(c.status)));
    status->setData(Qt::UserRole, at);
    if (c.status != app::TransitionComparison::Status::Same) {
      status->setForeground(QBrush(QColor(200, 100, 0)));
    }
    table_->setItem(row, 0, status);
    table_->setItem(row, 1, new QTableWidgetItem(QString::number(c.robot)));
    table_->setItem(row, 2, new QTableWidgetItem(QString::fromStdString(c.machine)));
    table_->setItem(
        row, 3,
        new QTableWidgetItem(QStringLiteral("%1 → %2 (%3)")
                                 .arg(QString::fromStdString(c.from), QString::fromStdString(c.to),
                                      QString::fromStdString(c.guard))));
    table_->setItem(row, 4, new QTableWidgetItem(timeText(c.recordedTime)));
    table_->setItem(row, 5, new QTableWidgetItem(timeText(c.replayedTime)));
    table_->setItem(
        row, 6,
        new QTableWidgetItem(std::isfinite(c.shift) ? QString::asprintf("%+.3f", c.shift)
                                                    : QStringLiteral("—")));
    ++row;
  }
  table_->resizeColumnsToContents();
}

QString WhatIfPanel::summaryText() const {
  return summary_->text();
}

}  // namespace handover::ui
