// The study commands: `handover-studio --study FILE [--shard I/N] [--jobs N] [--report F]
// [--csv F]` runs a study (or one deterministic shard of it) with a progress bar and a clean
// stop on Ctrl-C / SIGTERM; `handover-studio --merge OUT.json SHARD.json… [--csv F]` combines
// shard reports into the study's report.
#pragma once

#include <QString>
#include <QStringList>
#include <iosfwd>

namespace handover::app {

void printStudyUsage(std::ostream& out);

// 0 when the study ran to its end (or its shard), 130 when a signal stopped it (the report of
// the finished runs is still written), 2 for a usage or configuration error (nothing written).
// `terminal`: err is a terminal (the progress bar redraws one line).
int runStudyCommand(const QStringList& arguments, const QString& defaultResources,
                    std::ostream& out, std::ostream& err, bool terminal = false);
// 0 merged (a warning on err when runs are missing: the report says "complete": false), 2 for a
// usage error or a refused shard (nothing written).
int runMergeCommand(const QStringList& arguments, std::ostream& out, std::ostream& err);

}  // namespace handover::app
