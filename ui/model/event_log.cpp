// EventLog: entries from worker events, their one-line texts, the table model.
#include "ui/model/event_log.hpp"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <algorithm>

namespace handover::ui {
namespace {

QString number(double value) {
  return QString::number(value, 'g', 4);
}

}  // namespace

QString LogEntry::summary() const {
  switch (kind) {
    case Kind::Transition:
      return QStringLiteral("%1 %2 → %3").arg(machine, from, to);
    default:
      return text;
  }
}

QString LogEntry::valuesText() const {
  QStringList parts;
  for (const auto& [name, value] : values)
    parts << QStringLiteral("%1 = %2").arg(name, number(value));
  return parts.join(QStringLiteral(", "));
}

EventLog::EventLog(QObject* parent, int maxEntries)
    : QAbstractTableModel(parent), maxEntries_(std::max(1, maxEntries)) {}

void EventLog::clear() {
  beginResetModel();
  entries_.clear();
  endResetModel();
  ++revision_;
}

void EventLog::add(LogEntry entry) {
  if (static_cast<int>(entries_.size()) >= maxEntries_) {
    beginRemoveRows({}, 0, 0);
    entries_.pop_front();
    endRemoveRows();
  }
  const int row = static_cast<int>(entries_.size());
  beginInsertRows({}, row, row);
  entries_.push_back(std::move(entry));
  endInsertRows();
  ++revision_;
}

std::optional<LogEntry> logEntryOf(const app::RecordedEvent& event) {
  LogEntry entry;
  entry.time = event.time;
  entry.robot = event.robot;
  switch (event.kind) {
    case app::RuntimeEvent::Kind::Transition:
      entry.kind = LogEntry::Kind::Transition;
      entry.machine = QString::fromStdString(event.machine);
      entry.from = QString::fromStdString(event.from);
      entry.to = QString::fromStdString(event.to);
      entry.guard = QString::fromStdString(event.guard);
      for (const auto& [name, value] : event.values) {
        entry.values.emplace_back(QString::fromStdString(name), value);
      }
      return entry;
    case app::RuntimeEvent::Kind::HoldEntered: {
      entry.kind = LogEntry::Kind::HoldEntered;
      const std::optional<app::HoldReason> reason = app::holdReasonFromName(event.holdReason);
      const QString rule =
          reason ? QString::fromUtf8(app::holdGripRule(*reason)) + "; " : QString();
      entry.text =
          QStringLiteral("safe hold: %1%2 — %3arm stopped")
              .arg(QString::fromStdString(event.holdReason),
                   event.holdDetail.empty()
                       ? QString()
                       : QStringLiteral(" (%1)").arg(QString::fromStdString(event.holdDetail)),
                   rule);
      return entry;
    }
    case app::RuntimeEvent::Kind::StateOverdue:
      entry.kind = LogEntry::Kind::Message;
      entry.machine = QString::fromStdString(event.machine);
      entry.guard = QString::fromStdString(event.guard);
      for (const auto& [name, value] : event.values) {
        entry.values.emplace_back(QString::fromStdString(name), value);
      }
      entry.text = QStringLiteral(
                       "%1 overdue: the fingers are on the object and its action has "
                       "not completed")
                       .arg(QString::fromStdString(event.from));
      return entry;
    case app::RuntimeEvent::Kind::HoldCleared:
      entry.kind = LogEntry::Kind::HoldCleared;
      entry.text =
          event.holdReason.empty()
              ? QStringLiteral("hold cleared")  // recordings
              : QStringLiteral("hold cleared: %1").arg(QString::fromStdString(event.holdReason));
      return entry;
    case app::RuntimeEvent::Kind::ParametersAdopted:
      if (event.parameterVersion == 0) return std::nullopt;  // the start set
      entry.kind = LogEntry::Kind::ParameterChange;
      entry.robot = -1;
      entry.parameterVersion = event.parameterVersion;
      entry.text = QStringLiteral("parameters v%1 adopted").arg(event.parameterVersion);
      return entry;
    case app::RuntimeEvent::Kind::Finished:
      break;
  }
  return std::nullopt;
}

void EventLog::addRuntimeEvent(const app::RuntimeEvent& event) {
  // ParametersAdopted and Finished are the run controller's to describe.
  if (event.kind == app::RuntimeEvent::Kind::ParametersAdopted ||
      event.kind == app::RuntimeEvent::Kind::Finished) {
    return;
  }
  if (std::optional<LogEntry> entry = logEntryOf(app::recordedEvent(event))) add(std::move(*entry));
}

int EventLog::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(entries_.size());
}

int EventLog::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant EventLog::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(entries_.size())) return {};
  const LogEntry& e = entries_[static_cast<std::size_t>(index.row())];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case TimeColumn:
        return QString::number(e.time, 'f', 3);
      case RobotColumn:
        return e.robot < 0 ? QString() : QString::number(e.robot);
      case MachineColumn:
        return e.machine;
      case EventColumn:
        return e.kind == LogEntry::Kind::Transition ? QStringLiteral("%1 → %2").arg(e.from, e.to)
                                                    : e.text;
      case GuardColumn:
        return e.guard;
      case ValuesColumn:
        return e.valuesText();
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    QString tip = QStringLiteral("t = %1 s").arg(number(e.time));
    if (e.robot >= 0) tip += QStringLiteral(", robot %1").arg(e.robot);
    tip += QStringLiteral("\n") + e.summary();
    if (!e.guard.isEmpty()) tip += QStringLiteral("\nguard: ") + e.guard;
    if (!e.values.empty()) tip += QStringLiteral("\n") + e.valuesText();
    return tip;
  }
  if (role == Qt::ForegroundRole) {
    switch (e.kind) {
      case LogEntry::Kind::HoldEntered:
        return QBrush(QColor(180, 30, 30));
      case LogEntry::Kind::Message:
        if (!e.guard.isEmpty()) return QBrush(QColor(170, 90, 0));  // a watch's warning
        return {};
      case LogEntry::Kind::ParameterChange:
        return QBrush(QColor(0, 90, 160));
      case LogEntry::Kind::RunStarted:
      case LogEntry::Kind::RunEnded:
        return QBrush(QColor(90, 90, 90));
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole && index.column() == TimeColumn) {
    return QVariant(Qt::AlignRight | Qt::AlignVCenter);
  }
  return {};
}

QVariant EventLog::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case TimeColumn:
      return QStringLiteral("t [s]");
    case RobotColumn:
      return QStringLiteral("robot");
    case MachineColumn:
      return QStringLiteral("machine");
    case EventColumn:
      return QStringLiteral("event");
    case GuardColumn:
      return QStringLiteral("guard");
    case ValuesColumn:
      return QStringLiteral("values that fired it");
    default:
      return {};
  }
}

}  // namespace handover::ui
