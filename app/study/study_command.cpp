// The --study and --merge commands: options, the progress line (runs done, runs per minute, time
// left), SIGINT/SIGTERM as a clean stop (first: no new run; second: abandon the runs in
// progress), the per-point summary and the reports written atomically.
#include "app/study/study_command.hpp"

#include <unistd.h>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <ostream>

#include "app/cli/command_line.hpp"
#include "app/config/json_fields.hpp"
#include "app/study/study_report.hpp"

namespace handover::app {
namespace {

constexpr int kMaxStudyJobs = 256;

std::atomic<bool> gStopRequested{false};
std::atomic<bool> gAbandonRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler sets these");

extern "C" void onStopSignal(int /*signal*/) {
  if (!gStopRequested.exchange(true)) {
    static const char message[] =
        "\nhandover-studio: stopping: no new run starts, the runs in progress finish (again to "
        "abandon them); the report keeps every finished run\n";
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof message - 1);
  } else {
    gAbandonRequested.store(true);
    static const char message[] =
        "\nhandover-studio: abandoning the runs in progress; writing the report\n";
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof message - 1);
  }
}

// SIGINT and SIGTERM (Ctrl-C, scancel, a Slurm time limit) stop the study while it lives.
class StopSignals {
 public:
  StopSignals() {
    gStopRequested = false;
    gAbandonRequested = false;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    action.sa_flags = SA_RESTART;  // the progress line's writes go on after a signal
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previousInt_);
    sigaction(SIGTERM, &action, &previousTerm_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &previousInt_, nullptr);
    sigaction(SIGTERM, &previousTerm_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previousInt_ {};
  struct sigaction previousTerm_ {};
};

std::string duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "—";
  const long s = std::lround(seconds);
  char text[48];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld s", s);
  }
  return text;
}

// "[######------] 12/40 runs · 28.3 runs/min · 1 min 00 s left": one redrawn line on a terminal,
// otherwise a line at every 2 % (a Slurm log stays short).
class ProgressLine {
 public:
  ProgressLine(std::ostream& err, int total, bool terminal)
      : err_(err), total_(total), terminal_(terminal), start_(std::chrono::steady_clock::now()) {}

  void update(int finished) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double perMinute = elapsed > 0.0 ? 60.0 * finished / elapsed : 0.0;
    const double left = perMinute > 0.0 ? 60.0 * (total_ - finished) / perMinute : -1.0;
    char line[160];
    constexpr int kBar = 24;
    const int filled = total_ > 0 ? kBar * finished / total_ : kBar;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBar, '-');
    std::snprintf(line, sizeof line, "[%s] %d/%d runs · %.1f runs/min · %s left", bar.c_str(),
                  finished, total_, perMinute, duration(left).c_str());
    if (terminal_) {
      err_ << '\r' << line << "\x1b[K" << (finished == total_ ? "\n" : "") << std::flush;
      return;
    }
    const int step = std::max(1, total_ / 50);
    if (finished % step == 0 || finished == total_) err_ << line << '\n' << std::flush;
  }

 private:
  std::ostream& err_;
  int total_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

std::string percent(const QJsonValue& value) {
  if (!value.isDouble()) return "—";
  char text[16];
  std::snprintf(text, sizeof text, "%.0f %%", 100.0 * value.toDouble());
  return text;
}

// One line per point: its values and its success rate with the Wilson interval.
void printPoints(const QJsonObject& report, std::ostream& out) {
  for (const QJsonValue& value : report.value(QStringLiteral("points")).toArray()) {
    const QJsonObject point = value.toObject();
    QStringList values;
    const QJsonObject v = point.value(QStringLiteral("values")).toObject();
    for (auto it = v.begin(); it != v.end(); ++it) {
      values << it.key() + QLatin1Char('=') + formatNumber(it.value().toDouble());
    }
    const QJsonArray ci = point.value(QStringLiteral("success_rate_ci95")).toArray();
    out << "point " << point.value(QStringLiteral("point")).toInt() << "  "
        << point.value(QStringLiteral("scenario")).toString().toStdString();
    if (!values.isEmpty()) out << "  " << values.join(QStringLiteral(" ")).toStdString();
    out << ": " << point.value(QStringLiteral("successes")).toInt() << "/"
        << point.value(QStringLiteral("runs")).toInt() << " successes ("
        << percent(point.value(QStringLiteral("success_rate"))) << ", 95 % " << percent(ci[0])
        << "–" << percent(ci[1]) << ")\n";
  }
}

// The commands' options (--help is generated from them).
const CommandSpec& studyCommand() {
  static const CommandSpec spec{
      QStringLiteral("--study"),
      {QStringLiteral("--study FILE [--shard I/N] [--jobs N] [--report FILE] [--csv FILE]"),
       QStringLiteral("    [--resources DIR] [--quiet] [--check]"),
       QStringLiteral("--merge OUT.json SHARD.json... [--csv FILE]")},
      QString(),
      {{QStringLiteral("study"), QStringLiteral("FILE"),
        QStringLiteral("a study: scenarios, a parameter grid and seeds per point "
                       "(docs/studies.md); a bare name is also looked up in resources/studies/")},
       {QStringLiteral("shard"), QStringLiteral("I/N"),
        QStringLiteral("run only shard I of N (1 <= I <= N): the runs whose number is I-1 modulo "
                       "N, the same on every machine")},
       {QStringLiteral("jobs"), QStringLiteral("N"),
        QStringLiteral("runs in parallel (default 1)")},
       {QStringLiteral("report"), QStringLiteral("FILE"),
        QStringLiteral("the JSON report (written atomically, also after Ctrl-C)")},
       {QStringLiteral("csv"), QStringLiteral("FILE"),
        QStringLiteral("the points' summaries as CSV")},
       {QStringLiteral("resources"), QStringLiteral("DIR"),
        QStringLiteral("folder with parameters.json, objects.json, scenarios/ and studies/")},
       {QStringLiteral("quiet"), QString(), QStringLiteral("no progress line")},
       {QStringLiteral("check"), QString(),
        QStringLiteral("check the study file (and the shard), run nothing")}},
      0,
      QStringLiteral(
          "--merge OUT SHARD...: combine shard reports of one study into OUT (refuses shards of\n"
          "another study or software version, and a run held twice).\n"
          "Ctrl-C (or SIGTERM) stops: no new run starts and the runs in progress finish; a second\n"
          "one abandons them. The report then holds the finished runs (\"complete\": false).\n"
          "exit status: 0 ran, 130 stopped by a signal, 2 usage or configuration error\n")};
  return spec;
}

const CommandSpec& mergeCommand() {
  static const CommandSpec spec{
      QStringLiteral("--merge"),
      {QStringLiteral("--merge OUT.json SHARD.json... [--csv FILE]")},
      QStringLiteral("Combines the shard reports of one study (--study --shard I/N) into one "
                     "report; refuses shards of another study or software version, and a run "
                     "held twice."),
      {{QStringLiteral("merge"), QStringLiteral("OUT.json"),
        QStringLiteral("the merged report (written atomically)")},
       {QStringLiteral("csv"), QStringLiteral("FILE"),
        QStringLiteral("the points' summaries as CSV")}},
      -1,
      QStringLiteral("exit status: 0 merged, 2 usage error or a shard refused\n")};
  return spec;
}

}  // namespace

void printStudyUsage(std::ostream& out) {
  printCommandHelp(studyCommand(), out);
}

int runStudyCommand(const QStringList& arguments, const QString& defaultResources,
                    std::ostream& out, std::ostream& err, bool terminal) {
  if (asksForHelp(arguments)) {
    printStudyUsage(out);
    return 0;
  }
  StudySpec study;
  StudyShard shard;
  int jobs = 1;
  bool quiet = false;
  bool checkOnly = false;
  std::unique_ptr<QSaveFile> report;
  std::unique_ptr<QSaveFile> csv;
  try {
    QString studyPath;
    QString resources = defaultResources;
    QString reportPath;
    QString csvPath;
    const ParsedCommand command = parseCommand(studyCommand(), arguments);
    studyPath = command.text(QStringLiteral("study"));
    if (command.isSet(QStringLiteral("shard"))) {
      shard = parseStudyShard(command.text(QStringLiteral("shard")), QStringLiteral("--shard"));
    }
    jobs = static_cast<int>(command.integer(QStringLiteral("jobs"), 1, 1, kMaxStudyJobs));
    reportPath = command.text(QStringLiteral("report"));
    csvPath = command.text(QStringLiteral("csv"));
    resources = command.text(QStringLiteral("resources"), defaultResources);
    quiet = command.isSet(QStringLiteral("quiet"));
    checkOnly = command.isSet(QStringLiteral("check"));
    if (studyPath.isEmpty()) usageError(QStringLiteral("--study needs a study file"));
    // A bare name is also looked up among the shipped studies.
    const QString shipped = QDir(resources).filePath(QStringLiteral("studies/") + studyPath);
    if (!QFileInfo::exists(studyPath) && QFileInfo::exists(shipped)) studyPath = shipped;
    study = loadStudy(studyPath, resources);
    if (!reportPath.isEmpty()) report = openOutputFile(reportPath, QStringLiteral("--report"));
    if (!csvPath.isEmpty()) csv = openOutputFile(csvPath, QStringLiteral("--csv"));
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }

  // From here until the report is written a signal stops the study, never the program (the
  // start line below is what a caller may answer with a signal).
  const StopSignals stopSignals;
  const int total = shard.size(study.runCount());
  err << "study " << study.name << ": " << study.points.size() << " points × " << study.seeds
      << " seeds = " << study.runCount() << " runs";
  if (shard.count > 1) err << "; shard " << shard.index << "/" << shard.count << ": " << total;
  if (checkOnly) {
    err << ": the study is valid\n" << std::flush;
    return 0;
  }
  err << ", on " << jobs << (jobs == 1 ? " thread\n" : " threads\n") << std::flush;

  // Shared by the runs whose k is the first point's; a point with another
  // contact.pressure_exponent builds its own (RobotController).
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(
      study.points.empty() ? core::ControlParameters{}.pressureExponent
                           : study.points.front().parameters.pressureExponent);
  ProgressLine line(err, total, terminal);
  StudyResult result;
  {
    try {
      result = runStudy(
          study, shard, jobs, curves,
          [&](const StudyProgress& progress) {
            if (!quiet) line.update(progress.finished);
          },
          &gStopRequested, &gAbandonRequested);
    } catch (const std::exception& error) {
      err << "handover-studio: " << error.what() << "\n";
      return 2;
    }
  }

  const QJsonObject json = studyReport(study, result);
  printPoints(json, out);
  out << result.runs.size() << " of " << total << " runs finished";
  if (result.cancelled) out << " (stopped: the report says \"complete\": false)";
  out << "\n" << std::flush;
  bool written = true;
  if (report) {
    written = commitOutputFile(*report, QJsonDocument(json).toJson(QJsonDocument::Indented),
                               QStringLiteral("--report"), err) &&
              written;
  }
  if (csv)
    written = commitOutputFile(*csv, studyCsv(json), QStringLiteral("--csv"), err) && written;
  if (!written) return 2;
  // 130 when the stop cost runs (a signal after the last run changes nothing).
  return result.cancelled ? 130 : 0;
}

int runMergeCommand(const QStringList& arguments, std::ostream& out, std::ostream& err) {
  if (asksForHelp(arguments)) {
    printCommandHelp(mergeCommand(), out);
    return 0;
  }
  QJsonObject merged;
  std::unique_ptr<QSaveFile> output;
  std::unique_ptr<QSaveFile> csv;
  int missing = 0;
  try {
    QString outputPath;
    QString csvPath;
    QStringList shards;
    const ParsedCommand command = parseCommand(mergeCommand(), arguments);
    outputPath = command.text(QStringLiteral("merge"));
    csvPath = command.text(QStringLiteral("csv"));
    shards = command.positionals();
    if (outputPath.isEmpty() || shards.isEmpty()) {
      usageError(QStringLiteral("--merge needs OUT.json and at least one shard report"));
    }
    std::vector<QJsonObject> reports;
    for (const QString& file : shards) reports.push_back(readJsonObjectFile(file));
    merged = mergeStudyReports(reports, shards, &missing);
    output = openOutputFile(outputPath, QStringLiteral("--merge"));
    if (!csvPath.isEmpty()) csv = openOutputFile(csvPath, QStringLiteral("--csv"));
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }
  if (missing > 0) {
    err << "handover-studio: --merge: " << missing << " of "
        << merged.value(QStringLiteral("summary"))
               .toObject()
               .value(QStringLiteral("expected_runs"))
               .toInt()
        << " runs of the study are in none of the shards; the report says \"complete\": false\n";
  }
  printPoints(merged, out);
  bool written = commitOutputFile(*output, QJsonDocument(merged).toJson(QJsonDocument::Indented),
                                  QStringLiteral("--merge"), err);
  if (csv)
    written = commitOutputFile(*csv, studyCsv(merged), QStringLiteral("--csv"), err) && written;
  return written ? 0 : 2;
}

}  // namespace handover::app
