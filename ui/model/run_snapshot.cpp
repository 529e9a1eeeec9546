// RunSnapshot: copying a run out of the store and log, or out of a recording; transition keys.
#include "ui/model/run_snapshot.hpp"

namespace handover::ui {

RunSnapshot snapshotOf(const SignalStore& store, const EventLog& log,
                       const core::ControlParameters& parameters, const QString& label) {
  RunSnapshot snapshot;
  snapshot.label = label;
  snapshot.robotCount = store.robotCount();
  snapshot.parameters = parameters;
  for (int r = 0; r < snapshot.robotCount; ++r) {
    for (int s = 0; s < kSignalCount; ++s) {
      const SignalStore::Series& series = store.series(static_cast<SignalId>(s), r);
      QVector<QCPGraphData>& copy =
          snapshot.series[static_cast<std::size_t>(r)][static_cast<std::size_t>(s)];
      copy.reserve(series->size());
      for (auto it = series->constBegin(); it != series->constEnd(); ++it) copy.push_back(*it);
    }
  }
  for (const LogEntry& entry : log.entries()) {
    if (entry.kind == LogEntry::Kind::Transition) snapshot.transitions.push_back(entry);
  }
  return snapshot;
}

RunSnapshot snapshotOf(const app::Recording& recording, const QString& label) {
  SignalStore store(recording.metadata().robotCount);
  store.setRetention(0.0);
  EventLog log(nullptr, 1 << 20);
  for (const app::TelemetryRecord& record : recording.records) store.append(record);
  for (const app::RecordedEvent& event : recording.events()) {
    if (const std::optional<LogEntry> entry = logEntryOf(event)) log.add(*entry);
  }
  return snapshotOf(store, log, recording.parameters(), label);
}

QString transitionKey(const LogEntry& entry) {
  return QStringLiteral("%1 %2 → %3").arg(entry.machine, entry.from, entry.to);
}

std::optional<double> transitionTime(const std::vector<LogEntry>& transitions, const QString& key) {
  for (const LogEntry& entry : transitions) {
    if (transitionKey(entry) == key) return entry.time;
  }
  return std::nullopt;
}

QStringList commonTransitionKeys(const std::vector<LogEntry>& a, const std::vector<LogEntry>& b) {
  QStringList keys;
  for (const LogEntry& entry : a) {
    const QString key = transitionKey(entry);
    if (!keys.contains(key) && transitionTime(b, key)) keys << key;
  }
  return keys;
}

}  // namespace handover::ui
