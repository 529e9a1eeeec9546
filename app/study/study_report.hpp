// Running a study (or one shard of it) on worker threads, its JSON report — per grid point the
// docs/method.md §8 summary with 95 % intervals and the success rate with its Wilson interval —,
// the merge of shard reports into the report of the whole study, and the CSV of the points.
#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "app/headless/headless_runner.hpp"
#include "app/study/study_file.hpp"
#include "core/contact/limit_surface.hpp"

namespace handover::app {

struct StudyProgress {
  int finished = 0;  // runs of the shard finished so far
  int total = 0;     // runs in the shard
};

struct StudyRunResult {
  int index = 0;  // the run's number in the whole study
  int point = 0;
  RunResult run;
};

struct StudyResult {
  StudyShard shard;
  int expectedRuns = 0;              // runs of the shard
  std::vector<StudyRunResult> runs;  // the finished runs, by index
  bool cancelled = false;            // a stop kept runs from starting or abandoned some
};

// Runs the shard's runs on `jobs` threads. progress (may be empty) is called after each run,
// never twice at once. Once `stop` is set no new run starts; once `abandon` is set the runs in
// progress stop too and are left out (either may be null).
StudyResult runStudy(const StudySpec& study, StudyShard shard, int jobs,
                     const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
                     const std::function<void(const StudyProgress&)>& progress = {},
                     const std::atomic<bool>* stop = nullptr,
                     const std::atomic<bool>* abandon = nullptr);

// The report of a run study or shard: software, study (studyJson), shard, complete, cancelled,
// summary, points (definition + runs, successes, success_rate, success_rate_ci95, failures,
// metrics) and runs (each with "run" and "point").
QJsonObject studyReport(const StudySpec& study, const StudyResult& result);

class StudyMergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Combines shard reports (already parsed; `files` names them in messages) into the report of
// the whole study: the same summary and points as the study run in one process. Refuses reports
// of another study (fingerprint) or another software version than this program's, a run that
// two reports hold, and a file that is not a study report. `missing` (may be null) receives the
// number of the study's runs no report holds (then "complete" is false).
QJsonObject mergeStudyReports(const std::vector<QJsonObject>& reports, const QStringList& files,
                              int* missing = nullptr);

// The points of a report as CSV: point, scenario, one column per grid key, runs, successes,
// success_rate, success_rate_ci95_low/high, failures_<kind>, then mean, ci95 and n of every
// metric (sorted by key). Numbers in full precision, empty where not defined.
QByteArray studyCsv(const QJsonObject& report);

// This program's version as the reports carry it.
QString studySoftwareVersion();

}  // namespace handover::app
