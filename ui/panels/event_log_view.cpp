// EventLogView: column widths, follow-the-newest scrolling, activation.
#include "ui/panels/event_log_view.hpp"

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
  // An entry that is only text (run started, a device, a score) spans the guard and value
  // columns, which it leaves empty, so that it reads whole.
  connect(&log_, &QAbstractItemModel::rowsInserted, this,
          [this](const QModelIndex&, int first, int last) {
            for (int row = first; row <= last && row < log_.size(); ++row) {
              const LogEntry& entry = log_.entry(row);
              if (entry.kind != LogEntry::Kind::Transition && entry.guard.isEmpty() &&
                  entry.values.empty()) {
                setSpan(row, EventLog::EventColumn, 1,
                        EventLog::ColumnCount - EventLog::EventColumn);
              }
            }
          });
  connect(&log_, &QAbstractItemModel::modelReset, this, [this] { clearSpans(); });  // (the view
  // moves its spans itself when the oldest rows go)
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
