// Studies run and reported: the shard's runs on the pool of parallel_runs.hpp, the per-point
// summaries (one function for a run study and a merge, so both give the same numbers), the
// checks of a merge, the CSV.
#include "app/study/study_report.hpp"

#include <QJsonArray>
#include <QLocale>
#include <map>
#include <mutex>
#include <set>

#include "app/headless/parallel_runs.hpp"
#include "app/headless/seed_batch.hpp"

#ifndef HANDOVER_VERSION
#define HANDOVER_VERSION "unknown"
#endif

namespace handover::app {
namespace {

const QString kReportKind = QStringLiteral("handover-studio study report");

struct ReportRun {
  int index = 0;
  int point = 0;
  RunResult run;     // what the summaries are computed from
  QJsonObject json;  // what the report lists
};

QJsonObject softwareJson() {
  return QJsonObject{{QStringLiteral("name"), QStringLiteral("handover-studio")},
                     {QStringLiteral("version"), studySoftwareVersion()}};
}

QJsonArray wilsonJson(int successes, int n) {
  return QJsonArray{wilsonLow(successes, n), wilsonHigh(successes, n)};
}

// runs, successes, success_rate (null without runs), success_rate_ci95, failures of `runs`.
QJsonObject outcomeJson(const std::vector<const RunResult*>& runs) {
  int successes = 0;
  std::map<std::string, int> failures;
  for (const RunResult* run : runs) {
    if (run->success) {
      ++successes;
    } else {
      ++failures[failureKindName(run->failure)];
    }
  }
  QJsonObject failureCounts;
  for (const auto& [kind, count] : failures) failureCounts[QString::fromStdString(kind)] = count;
  const int n = static_cast<int>(runs.size());
  return QJsonObject{
      {QStringLiteral("runs"), n},
      {QStringLiteral("successes"), successes},
      {QStringLiteral("success_rate"),
       n > 0 ? QJsonValue(static_cast<double>(successes) / n) : QJsonValue(QJsonValue::Null)},
      {QStringLiteral("success_rate_ci95"), wilsonJson(successes, n)},
      {QStringLiteral("failures"), failureCounts}};
}

// The report from its parts; `runs` sorted by index.
QJsonObject assembleReport(const QJsonObject& study, const std::vector<QJsonObject>& points,
                           const QJsonObject& shard, int expectedRuns, bool cancelled,
                           const std::vector<ReportRun>& runs) {
  std::vector<std::vector<RunResult>> byPoint(points.size());
  std::vector<const RunResult*> all;
  QJsonArray runArray;
  for (const ReportRun& r : runs) {
    byPoint[static_cast<std::size_t>(r.point)].push_back(r.run);
    all.push_back(&r.run);
    runArray.append(r.json);
  }
  QJsonArray pointArray;
  for (std::size_t p = 0; p < points.size(); ++p) {
    QJsonObject entry = points[p];
    std::vector<const RunResult*> mine;
    for (const RunResult& run : byPoint[p]) mine.push_back(&run);
    const QJsonObject outcome = outcomeJson(mine);
    for (auto it = outcome.begin(); it != outcome.end(); ++it) entry[it.key()] = it.value();
    QJsonObject metrics;
    for (const MetricSummary& s : summarizeMetrics(byPoint[p])) {
      metrics[QString::fromStdString(s.key)] = metricSummaryJson(s);
    }
    entry[QStringLiteral("metrics")] = metrics;
    pointArray.append(entry);
  }
  QJsonObject summary = outcomeJson(all);
  summary[QStringLiteral("expected_runs")] = expectedRuns;
  const bool complete = static_cast<int>(runs.size()) == expectedRuns;
  return QJsonObject{
      {QStringLiteral("report"), kReportKind}, {QStringLiteral("software"), softwareJson()},
      {QStringLiteral("study"), study},        {QStringLiteral("shard"), shard},
      {QStringLiteral("complete"), complete},  {QStringLiteral("cancelled"), cancelled},
      {QStringLiteral("summary"), summary},    {QStringLiteral("points"), pointArray},
      {QStringLiteral("runs"), runArray}};
}

QJsonObject shardJson(StudyShard shard) {
  return QJsonObject{{QStringLiteral("index"), shard.index},
                     {QStringLiteral("count"), shard.count}};
}

[[noreturn]] void refuse(const QString& file, const QString& what) {
  throw StudyMergeError((file + QStringLiteral(": ") + what).toStdString());
}

QByteArray csvNumber(const QJsonValue& value) {
  if (!value.isDouble()) return {};
  return QByteArray::number(value.toDouble(), 'g', QLocale::FloatingPointShortest);
}

QByteArray csvText(const QString& text) {
  QByteArray bytes = text.toUtf8();
  if (bytes.contains(',') || bytes.contains('"') || bytes.contains('\n')) {
    bytes.replace("\"", "\"\"");
    bytes = '"' + bytes + '"';
  }
  return bytes;
}

}  // namespace

QString studySoftwareVersion() {
  return QStringLiteral(HANDOVER_VERSION);
}

StudyResult runStudy(const StudySpec& study, StudyShard shard, int jobs,
                     const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
                     const std::function<void(const StudyProgress&)>& progress,
                     const std::atomic<bool>* stop, const std::atomic<bool>* abandon) {
  std::vector<int> indices;
  for (int r = 0; r < study.runCount(); ++r) {
    if (shard.holds(r)) indices.push_back(r);
  }
  const int total = static_cast<int>(indices.size());
  std::vector<StudyRunResult> finishedRuns(indices.size());
  std::vector<bool> kept(indices.size(), false);
  std::mutex lock;  // guards kept, finished and the progress calls
  int finished = 0;
  bool cut = false;
  runIndicesInParallel(
      total, jobs,
      [&](int i) {
        const auto at = static_cast<std::size_t>(i);
        const StudyRun run = studyRun(study, indices[at]);
        const StudyPoint& point = study.points[static_cast<std::size_t>(run.point)];
        RunResult result = runScenarioOnce(run.spec, point.parameters, curves, nullptr, abandon);
        const std::lock_guard<std::mutex> guard(lock);
        if (result.abandoned) {
          cut = true;
          return;
        }
        finishedRuns[at] = {run.index, run.point, std::move(result)};
        kept[at] = true;
        ++finished;
        if (progress) progress({finished, total});
      },
      [stop, abandon] {
        return (stop != nullptr && stop->load(std::memory_order_relaxed)) ||
               (abandon != nullptr && abandon->load(std::memory_order_relaxed));
      });
  StudyResult result;
  result.shard = shard;
  result.expectedRuns = total;
  for (std::size_t i = 0; i < finishedRuns.size(); ++i) {
    if (kept[i]) result.runs.push_back(std::move(finishedRuns[i]));
  }
  result.cancelled = cut || static_cast<int>(result.runs.size()) < total;
  return result;
}

QJsonObject studyReport(const StudySpec& study, const StudyResult& result) {
  std::vector<QJsonObject> points;
  for (std::size_t p = 0; p < study.points.size(); ++p) {
    points.push_back(studyPointJson(study, static_cast<int>(p)));
  }
  std::vector<ReportRun> runs;
  for (const StudyRunResult& r : result.runs) {
    QJsonObject json = runResultJson(r.run, false);
    json[QStringLiteral("run")] = r.index;
    json[QStringLiteral("point")] = r.point;
    runs.push_back({r.index, r.point, r.run, json});
  }
  return assembleReport(studyJson(study), points, shardJson(result.shard), result.expectedRuns,
                        result.cancelled, runs);
}

QJsonObject mergeStudyReports(const std::vector<QJsonObject>& reports, const QStringList& files,
                              int* missing) {
  if (reports.empty()) throw StudyMergeError("--merge needs at least one shard report");
  const auto fileOf = [&files](std::size_t i) {
    return i < static_cast<std::size_t>(files.size()) ? files[static_cast<int>(i)]
                                                      : QStringLiteral("report %1").arg(i + 1);
  };
  const QJsonObject study = reports.front().value(QStringLiteral("study")).toObject();
  const QString fingerprint = study.value(QStringLiteral("fingerprint")).toString();
  const int studyRuns = study.value(QStringLiteral("runs")).toInt(-1);
  const int seeds = study.value(QStringLiteral("seeds")).toInt(-1);
  const QJsonArray pointArray = reports.front().value(QStringLiteral("points")).toArray();

  std::map<int, std::size_t> holder;  // run → report that holds it
  std::vector<ReportRun> runs;
  bool cancelled = false;
  QJsonArray mergedFrom;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const QJsonObject& report = reports[i];
    const QString file = fileOf(i);
    if (report.value(QStringLiteral("report")).toString() != kReportKind) {
      refuse(file, QStringLiteral("not a study report (handover-studio --study … --report FILE "
                                  "writes them)"));
    }
    const QString version = report.value(QStringLiteral("software"))
                                .toObject()
                                .value(QStringLiteral("version"))
                                .toString();
    if (version != studySoftwareVersion()) {
      refuse(file, QStringLiteral("written by handover-studio %1, this is %2: merge shards with "
                                  "the version that ran them")
                       .arg(version.isEmpty() ? QStringLiteral("(no version)") : version,
                            studySoftwareVersion()));
    }
    const QJsonObject mine = report.value(QStringLiteral("study")).toObject();
    if (mine.value(QStringLiteral("fingerprint")).toString() != fingerprint ||
        fingerprint.isEmpty()) {
      refuse(file, QStringLiteral("a shard of another study (fingerprint %1…, %2 has %3…): the "
                                  "study file, a scenario or the resources differ")
                       .arg(mine.value(QStringLiteral("fingerprint")).toString().left(12),
                            fileOf(0), fingerprint.left(12)));
    }
    if (studyRuns < 0 || seeds < 1 || pointArray.size() * seeds != studyRuns) {
      refuse(file, QStringLiteral("its study has no consistent point, seed and run counts"));
    }
    cancelled = cancelled || report.value(QStringLiteral("cancelled")).toBool();
    const QJsonObject shard = report.value(QStringLiteral("shard")).toObject();
    const QJsonArray list = report.value(QStringLiteral("runs")).toArray();
    mergedFrom.append(QJsonObject{{QStringLiteral("file"), file},
                                  {QStringLiteral("index"), shard.value(QStringLiteral("index"))},
                                  {QStringLiteral("count"), shard.value(QStringLiteral("count"))},
                                  {QStringLiteral("runs"), list.size()}});
    for (const QJsonValue& value : list) {
      const QJsonObject json = value.toObject();
      const int index = json.value(QStringLiteral("run")).toInt(-1);
      if (index < 0 || index >= studyRuns ||
          json.value(QStringLiteral("point")).toInt(-1) != index / seeds) {
        refuse(file, QStringLiteral("a run entry with run %1 and point %2 does not belong to a "
                                    "study of %3 runs")
                         .arg(index)
                         .arg(json.value(QStringLiteral("point")).toInt(-1))
                         .arg(studyRuns));
      }
      const RunResult parsed = runResultFromJson(json);
      if (!parsed.success && parsed.failure == FailureKind::None) {
        QStringList kinds;
        for (const FailureKind kind : kFailureKinds) {
          kinds << QString::fromUtf8(failureKindName(kind));
        }
        refuse(file, QStringLiteral("run %1 failed without a failure kind (allowed: %2)")
                         .arg(index)
                         .arg(kinds.join(QStringLiteral(", "))));
      }
      const auto [at, inserted] = holder.emplace(index, i);
      if (!inserted) {
        refuse(file, QStringLiteral("run %1 is also in %2 (the same shard twice, or shards of two "
                                    "different slicings)")
                         .arg(index)
                         .arg(fileOf(at->second)));
      }
      runs.push_back({index, index / seeds, parsed, json});
    }
  }
  std::sort(runs.begin(), runs.end(),
            [](const ReportRun& a, const ReportRun& b) { return a.index < b.index; });
  std::vector<QJsonObject> points;
  for (const QJsonValue& value : pointArray) {
    const QJsonObject entry = value.toObject();
    QJsonObject definition;
    for (const char* key : {"point", "scenario", "scenario_name", "values"}) {
      definition[QLatin1String(key)] = entry.value(QLatin1String(key));
    }
    points.push_back(definition);
  }
  if (missing != nullptr) *missing = studyRuns - static_cast<int>(runs.size());
  QJsonObject merged = assembleReport(study, points, shardJson({1, 1}), studyRuns, cancelled, runs);
  merged[QStringLiteral("merged_from")] = mergedFrom;
  return merged;
}

QByteArray studyCsv(const QJsonObject& report) {
  std::vector<QString> gridKeys;
  for (const QJsonValue& axis :
       report.value(QStringLiteral("study")).toObject().value(QStringLiteral("axes")).toArray()) {
    for (const QJsonValue& key : axis.toObject().value(QStringLiteral("keys")).toArray()) {
      gridKeys.push_back(key.toString());
    }
  }
  const QJsonArray points = report.value(QStringLiteral("points")).toArray();
  std::set<QString> metricKeys;
  for (const QJsonValue& point : points) {
    for (const QString& key : point.toObject().value(QStringLiteral("metrics")).toObject().keys()) {
      metricKeys.insert(key);
    }
  }
  QByteArray csv = "point,scenario";
  for (const QString& key : gridKeys) csv += ',' + csvText(key);
  csv += ",runs,successes,success_rate,success_rate_ci95_low,success_rate_ci95_high";
  for (const FailureKind kind : kFailureKinds) {
    csv += QByteArray(",failures_") + failureKindName(kind);
  }
  for (const QString& key : metricKeys) {
    const QByteArray k = csvText(key);
    csv += ',' + k + ".mean," + k + ".ci95," + k + ".n";
  }
  csv += '\n';
  for (const QJsonValue& value : points) {
    const QJsonObject point = value.toObject();
    csv += QByteArray::number(point.value(QStringLiteral("point")).toInt()) + ',' +
           csvText(point.value(QStringLiteral("scenario")).toString());
    const QJsonObject values = point.value(QStringLiteral("values")).toObject();
    for (const QString& key : gridKeys) csv += ',' + csvNumber(values.value(key));
    const QJsonArray interval = point.value(QStringLiteral("success_rate_ci95")).toArray();
    csv += ',' + csvNumber(point.value(QStringLiteral("runs"))) + ',' +
           csvNumber(point.value(QStringLiteral("successes"))) + ',' +
           csvNumber(point.value(QStringLiteral("success_rate"))) + ',' + csvNumber(interval[0]) +
           ',' + csvNumber(interval[1]);
    const QJsonObject failures = point.value(QStringLiteral("failures")).toObject();
    for (const FailureKind kind : kFailureKinds) {
      csv +=
          ',' + QByteArray::number(failures.value(QLatin1String(failureKindName(kind))).toInt(0));
    }
    const QJsonObject metrics = point.value(QStringLiteral("metrics")).toObject();
    for (const QString& key : metricKeys) {
      const QJsonObject m = metrics.value(key).toObject();
      csv += ',' + csvNumber(m.value(QStringLiteral("mean"))) + ',' +
             csvNumber(m.value(QStringLiteral("ci95"))) + ',' +
             csvNumber(m.value(QStringLiteral("n")));
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace handover::app
