// EventLogView: column widths, follow-the-newest scrolling, activation.
#include "panels/event_log_view.hpp"

#include <QHeaderView>
#include <QScrollBar>

namespace handover::ui {

EventLogView::EventLogView(EventLog& log, QWidget* parent) : QTableView(parent), log_(log) {
  setModel(&log_);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setAlternatingRowColors(true);
  setWordWrap(false);
  verticalHeader()->setVisible(false);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
  horizontalHeader()->setStretchLastSection(true);
  horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  setColumnWidth(EventLog::TimeColumn, 70);
  setColumnWidth(EventLog::RobotColumn, 48);
  setColumnWidth(EventLog::MachineColumn, 96);
  setColumnWidth(EventLog::EventColumn, 300);
  setColumnWidth(EventLog::GuardColumn, 190);
  setToolTip(QStringLiteral("Click an entry to pause the plots with the cursor at its time"));
  connect(&log_, &QAbstractItemModel::rowsInserted, this, [this] {
    QScrollBar* bar = verticalScrollBar();
    if (bar->value() >= bar->maximum() - 2) scrollToBottom();
  });
  const auto activate = [this](const QModelIndex& index) {
    if (index.isValid() && index.row() < log_.size())
      emit entryActivated(log_.entry(index.row()).time);
  };
  connect(this, &QTableView::clicked, this, activate);
  connect(this, &QTableView::activated, this, activate);
}

}  // namespace handover::ui
