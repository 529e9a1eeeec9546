// The window's event log (no widgets): every transition with time, robot, machine, from → to,
// guard (equation) and the values that fired it; safe holds; parameter changes (old → new
// value, the version the worker adopted); run start and end. A table model for the log view and
// the source of the plots' markers; bounded (the oldest entries go first).
#pragma once

#include <QAbstractTableModel>
#include <QString>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "app/recording/recording_format.hpp"
#include "app/runtime/tick_task.hpp"

namespace handover::ui {

struct LogEntry {
  enum class Kind : std::uint8_t {
    Transition,
    HoldEntered,
    HoldCleared,
    ParameterChange,
    RunStarted,
    RunEnded,
    Message,
  };
  Kind kind = Kind::Message;
  double time = 0.0;  // s, the task's clock
  int robot = -1;     // −1: not about one robot
  QString machine;    // "H2R" …
  QString from;
  QString to;
  QString guard;                                   // "Eq. 16", "grasp reached" …
  std::vector<std::pair<QString, double>> values;  // what fired the guard
  QString text;  // holds, parameter changes, messages: the whole description
  std::uint32_t parameterVersion = 0;

  QString summary() const;     // one line: "R2H Sharing → Release (Eq. 16)"
  QString valuesText() const;  // "f_pull = 0.71, ψ_p = 0.6"
};

// The entry for a recorded event (transitions, holds, parameter versions adopted; nullopt for the
// start set's version and Finished). Live events go through it too (app::recordedEvent).
std::optional<LogEntry> logEntryOf(const app::RecordedEvent& event);

class EventLog : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    TimeColumn = 0,
    RobotColumn,
    MachineColumn,
    EventColumn,
    GuardColumn,
    ValuesColumn,
    ColumnCount
  };

  explicit EventLog(QObject* parent = nullptr, int maxEntries = 20000);

  void clear();
  void add(LogEntry entry);
  // A worker event (transition, hold). ParametersAdopted and Finished are the controller's to
  // describe (it knows what changed); they are ignored here.
  void addRuntimeEvent(const app::RuntimeEvent& event);

  int size() const { return static_cast<int>(entries_.size()); }
  const LogEntry& entry(int row) const { return entries_[static_cast<std::size_t>(row)]; }
  const std::deque<LogEntry>& entries() const { return entries_; }
  // Increases with every change (the plots redraw their markers when it moves).
  std::uint64_t revision() const { return revision_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::deque<LogEntry> entries_;
  int maxEntries_;
  std::uint64_t revision_ = 0;
};

}  // namespace handover::ui
