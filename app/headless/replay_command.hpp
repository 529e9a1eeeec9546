// `handover-studio --replay RECORDING.csv [--set key=value …] [--report FILE]`: feeds a
// recording's sensor signals through the estimators and state machines with other parameters and
// reports where the transitions move ("what would ψ_p = 0.8 have done?").
#pragma once

#include <QString>
#include <QStringList>
#include <ostream>
#include <string>
#include <vector>

namespace handover::app {

struct ReplayCommandOptions {
  QString recordingPath;  // the CSV (its sidecar is found next to it)
  QString resources;      // parameters.json: the schema the --set values are checked against
  std::vector<std::string> assignments;
  QString reportPath;  // JSON report, written atomically; empty: none
};

// Parses the arguments after the program name (--replay FILE among them). Throws ConfigError for
// an unknown option or a missing value.
ReplayCommandOptions parseReplayArguments(const QStringList& arguments,
                                          const QString& defaultResources);
void printReplayUsage(std::ostream& out);

// 0 when the replay ran; 2 for a usage error, an unreadable or corrupt recording, or a parameter
// out of range (then no report is written).
int runReplayCommand(const QStringList& arguments, const QString& defaultResources,
                     std::ostream& out, std::ostream& err);

}  // namespace handover::app
