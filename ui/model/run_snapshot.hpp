// A finished run kept for comparison (no widgets): every signal's series, the transitions and
// the parameters, taken from the window's store and log after a live run, or from a recording.
// The compare overlay draws it on the current run's axes, aligned at a chosen transition.
#pragma once

#include <QString>
#include <QVector>
#include <array>
#include <optional>
#include <vector>

#include "app/recording/recording_reader.hpp"
#include "core/params/control_parameters.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/signal_store.hpp"

namespace handover::ui {

struct RunSnapshot {
  QString label;  // "last live run (h2r_r2h_object_A)", "recording run.csv"
  int robotCount = 1;
  std::array<std::array<QVector<QCPGraphData>, kSignalCount>, app::kMaxRobots> series;
  std::vector<LogEntry> transitions;  // in time order
  core::ControlParameters parameters;
};

// Deep copies of the store's series and the log's transitions.
RunSnapshot snapshotOf(const SignalStore& store, const EventLog& log,
                       const core::ControlParameters& parameters, const QString& label);
RunSnapshot snapshotOf(const app::Recording& recording, const QString& label);

// "R2H Sharing → Release" of a transition (how the compare chooser names it).
QString transitionKey(const LogEntry& entry);
// The time of the first transition with that key; nullopt when the run has none.
std::optional<double> transitionTime(const std::vector<LogEntry>& transitions, const QString& key);
// The keys both runs have, in the order of `a`.
QStringList commonTransitionKeys(const std::vector<LogEntry>& a, const std::vector<LogEntry>& b);

}  // namespace handover::ui
