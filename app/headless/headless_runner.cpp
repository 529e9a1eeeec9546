// The headless runner: options, the lockstep run loop, batch statistics, the summary on stdout
// and the JSON report (the batch and its report from seed_batch.hpp; the report is written to a
// temporary file and renamed, so it is never half-written).
#include "app/headless/headless_runner.hpp"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <ostream>

#include "app/cli/command_line.hpp"
#include "app/config/json_fields.hpp"
#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/headless/recording_observer.hpp"
#include "app/headless/seed_batch.hpp"
#include "app/recording/recording_format.hpp"
#include "app/runtime/lockstep_loop.hpp"
#include "app/task/sim_handover_task.hpp"

namespace handover::app {
namespace {

constexpr int kMaxSeeds = 100000;
constexpr int kMaxJobs = 2;

RunObserverFactory& observerFactory() {
  static RunObserverFactory factory = recordingObserverFactory();
  return factory;
}

// Student t quantile t_{0.975, df}.
double studentT975(int df) {
  static constexpr double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                     2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                     2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                     2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return kNaN;
  if (df <= 30) return table[df - 1];
  if (df <= 40) return 2.021;
  if (df <= 60) return 2.000;
  if (df <= 120) return 1.980;
  return 1.960;
}

std::string formatValue(double value) {
  if (!std::isfinite(value)) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string outcome(const RunResult& run) {
  if (run.success) return "success";
  std::string text = std::string("failed: ") + failureKindName(run.failure);
  for (const PhaseScore& phase : run.phases) {
    if (!phase.success) {
      text += std::string(" (") + handoverPhaseName(phase.phase) + ")";
      break;
    }
  }
  return text;
}

}  // namespace

QString resolveScenario(const QString& path, const QString& resources) {
  if (QFileInfo::exists(path)) return path;
  const QString shipped = QDir(resources).filePath(QStringLiteral("scenarios/") + path);
  return QFileInfo::exists(shipped) ? shipped : path;
}

void setRunObserverFactory(RunObserverFactory factory) {
  observerFactory() = std::move(factory);
}

bool runObserverAvailable() {
  return static_cast<bool>(observerFactory());
}

RunResult runScenarioOnce(const drivers::sim::ScenarioSpec& scenario,
                          const core::ControlParameters& parameters,
                          const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
                          RunObserver* observer, const std::atomic<bool>* abandon,
                          const OperatorScript* script) {
  const auto wallStart = std::chrono::steady_clock::now();
  RunMetrics metrics(scenario.task, scoreThresholdsFor(scenario, parameters));
  SimHandoverTask task(scenario, parameters, curves);
  struct Sink {
    RunMetrics* metrics;
    RunObserver* observer;
  } sink{&metrics, observer};
  task.setEventSink(
      [](void* context, const RuntimeEvent& event) {
        auto* s = static_cast<Sink*>(context);
        s->metrics->onEvent(event);
        if (s->observer != nullptr) s->observer->onEvent(event);
        return true;
      },
      &sink);
  if (observer != nullptr) observer->onRunStart(scenario, parameters);
  // Abandoned before the first tick: no tick at all; after one: before the next.
  bool abandoned = abandon != nullptr && abandon->load(std::memory_order_relaxed);
  LockstepLoop loop(task, 1.0 / parameters.loopRate);
  OperatorScriptPlayer player(script);
  const auto onOperatorEvent = [&sink](const RuntimeEvent& event) {
    sink.metrics->onEvent(event);
    if (sink.observer != nullptr) sink.observer->onEvent(event);
  };
  if (script != nullptr) player.beforeTick(task, onOperatorEvent);
  if (!abandoned) {
    loop.run([&](const TelemetryRecord& record) {
      metrics.onRecord(record);
      if (observer != nullptr) observer->onRecord(record);
      abandoned =
          abandon != nullptr && abandon->load(std::memory_order_relaxed) && !task.finished();
      // The next tick's operator actions (the loop ticks at the task's new time).
      if (script != nullptr) player.beforeTick(task, onOperatorEvent);
      return !abandoned;
    });
  }
  metrics.finish(task.stoppedByOperator());
  if (observer != nullptr) observer->onRunEnd(metrics);

  RunResult result;
  result.scenario = scenario.name;
  result.seed = scenario.seed;
  result.success = metrics.success();
  result.failure = metrics.failure();
  for (int i = 0; i < metrics.phaseCount(); ++i) result.phases.push_back(metrics.phase(i));
  result.metrics = metrics.metrics();
  result.transitions = metrics.transitions();
  result.droppedTransitions = metrics.droppedTransitions();
  result.simulatedTime = task.time();
  result.abandoned = abandoned;
  if (script != nullptr) result.operatorScript = script->text();
  const drivers::sim::GraspPlant& plant = task.world().plant();
  if (const std::uint64_t unconverged = plant.unconvergedSteps(); unconverged > 0) {
    // The simulated world's own health: an implicit step that stopped at the iteration limit,
    // with how far from converged (the last update of the object's velocity).
    char largest[96];
    std::snprintf(largest, sizeof largest, "%.2g m/s and %.2g rad/s",
                  plant.largestUnconvergedLinearUpdate(), plant.largestUnconvergedAngularUpdate());
    result.notes.push_back("the simulated plant's Newton iteration stopped unconverged in " +
                           std::to_string(unconverged) + " step(s) (at " +
                           std::to_string(drivers::sim::GraspPlant::kMaxNewtonIterations) +
                           " iterations; the run went on with the last iterate, whose last "
                           "updates of the object's velocity were at most " +
                           largest + ")");
  }
  for (int r = 0; r < static_cast<int>(scenario.robots.size()); ++r) {
    for (std::string note :
         {task.forceNoiseMessage(r), task.unsettledInitMessage(r), task.overdueStateMessage(r)}) {
      if (!note.empty()) result.notes.push_back(std::move(note));
    }
  }
  result.wallTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

std::vector<MetricSummary> summarizeMetrics(const std::vector<RunResult>& runs) {
  std::vector<MetricSummary> summaries;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<double>> values;
  for (const RunResult& run : runs) {
    for (const MetricValue& metric : run.metrics) {
      auto found = index.find(metric.key);
      if (found == index.end()) {
        found = index.emplace(metric.key, summaries.size()).first;
        MetricSummary summary;
        summary.key = metric.key;
        summaries.push_back(summary);
        values.emplace_back();
      }
      if (std::isfinite(metric.value)) values[found->second].push_back(metric.value);
    }
  }
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    MetricSummary& s = summaries[k];
    const std::vector<double>& v = values[k];
    s.n = static_cast<int>(v.size());
    if (v.empty()) {
      s.mean = s.std = s.ci95 = s.min = s.max = kNaN;
      continue;
    }
    // Scaled by the largest magnitude, so that no sum or square can overflow whatever a run
    // reported (the figures are finite here).
    double scale = 0.0;
    for (const double x : v) scale = std::max(scale, std::abs(x));
    if (!(scale > 0.0)) scale = 1.0;
    double sum = 0.0;
    for (const double x : v) sum += x / scale;
    const double mean = sum / s.n;
    double squares = 0.0;
    for (const double x : v) squares += (x / scale - mean) * (x / scale - mean);
    s.mean = mean * scale;
    s.std = s.n > 1 ? std::sqrt(squares / (s.n - 1)) * scale : 0.0;
    s.ci95 = s.n > 1 ? studentT975(s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n)) : kNaN;
    s.min = *std::min_element(v.begin(), v.end());
    s.max = *std::max_element(v.begin(), v.end());
  }
  return summaries;
}

namespace {

// The command's options (--help is generated from them).
const CommandSpec& headlessCommand() {
  static const CommandSpec spec{
      QStringLiteral("--headless"),
      {QStringLiteral("--headless --scenario FILE [--set key=value ...] [--seeds N] [--seed S]"),
       QStringLiteral("    [--record FILE] [--report FILE] [--fail-on-failure] [--jobs N]"),
       QStringLiteral("    [--operator TEXT | --operator-random] [--resources DIR]")},
      QStringLiteral("Runs a scenario on the simulated world without the window, once or over "
                     "seeds, and prints each run's score and the batch's summary."),
      {{QStringLiteral("headless"), QString(), QStringLiteral("run without the window")},
       {QStringLiteral("scenario"), QStringLiteral("FILE"),
        QStringLiteral("scenario JSON (a bare name is also looked up in resources/scenarios/)")},
       {QStringLiteral("set"), QStringLiteral("key=value"),
        QStringLiteral("override a parameter of resources/parameters.json (repeatable)")},
       {QStringLiteral("seeds"), QStringLiteral("N"),
        QStringLiteral("run N times with seeds S, S+1, ... (partner timing randomised: receiver "
                       "timing_jitter 0.2 s when the scenario has none)")},
       {QStringLiteral("seed"), QStringLiteral("S"),
        QStringLiteral("first seed (default: the scenario's)")},
       {QStringLiteral("record"), QStringLiteral("FILE"),
        QStringLiteral("record each run (CSV + JSON sidecar; a batch writes FILE_seed<S>.csv per "
                       "run)")},
       {QStringLiteral("report"), QStringLiteral("FILE"),
        QStringLiteral("write the JSON report (atomically)")},
       {QStringLiteral("fail-on-failure"), QString(),
        QStringLiteral("exit 1 when any handover failed")},
       {QStringLiteral("jobs"), QStringLiteral("N"),
        QStringLiteral("runs in parallel (1 or 2; default 1)")},
       {QStringLiteral("resources"), QStringLiteral("DIR"),
        QStringLiteral("folder with parameters.json, objects.json and scenarios/")},
       {QStringLiteral("operator"), QStringLiteral("TEXT"),
        QStringLiteral("an operator's actions at times of the run, comma separated: hold@T, "
                       "resume@T, estop@T (nothing resumes), stop@T and set:KEY=VALUE@T (a live "
                       "parameter, as a slider), e.g. "
                       "\"hold@7.5,resume@11,set:fsm.lift_threshold=1.5@9\"")},
       {QStringLiteral("operator-random"), QString(),
        QStringLiteral("a random operator per run, drawn from its seed: holds and resumes, "
                       "sometimes an e-stop or a stop, threshold sliders moved by up to 25 % (the "
                       "report gives each run's script)")}},
      0,
      QStringLiteral(
          "exit status: 0 ran, 1 a handover failed (with --fail-on-failure), 2 usage or\n"
          "configuration error\n")};
  return spec;
}

}  // namespace

void printHeadlessUsage(std::ostream& out) {
  printCommandHelp(headlessCommand(), out);
}

HeadlessOptions parseHeadlessArguments(const QStringList& arguments,
                                       const QString& defaultResources) {
  const ParsedCommand command = parseCommand(headlessCommand(), arguments);
  HeadlessOptions options;
  options.resources = command.text(QStringLiteral("resources"), defaultResources);
  options.scenarioPath = command.text(QStringLiteral("scenario"));
  for (const QString& assignment : command.texts(QStringLiteral("set"))) {
    options.assignments.push_back(assignment.toStdString());
  }
  options.seeds = static_cast<int>(command.integer(QStringLiteral("seeds"), 1, 1, kMaxSeeds));
  if (command.isSet(QStringLiteral("seed"))) {
    options.seed =
        static_cast<std::uint64_t>(command.integer(QStringLiteral("seed"), 0, 0, 4294967295LL));
  }
  options.recordPath = command.text(QStringLiteral("record"));
  options.reportPath = command.text(QStringLiteral("report"));
  options.failOnFailure = command.isSet(QStringLiteral("fail-on-failure"));
  options.jobs = static_cast<int>(command.integer(QStringLiteral("jobs"), 1, 1, kMaxJobs));
  options.operatorScript = command.text(QStringLiteral("operator"));
  options.randomOperator = command.isSet(QStringLiteral("operator-random"));
  if (options.scenarioPath.isEmpty()) {
    usageError(QStringLiteral("--headless needs --scenario FILE; try --headless --help"));
  }
  if (options.randomOperator && !options.operatorScript.isEmpty()) {
    usageError(QStringLiteral("--operator and --operator-random exclude each other"));
  }
  return options;
}

int runHeadless(const QStringList& arguments, const QString& defaultResources, std::ostream& out,
                std::ostream& err) {
  if (asksForHelp(arguments)) {
    printHeadlessUsage(out);
    return 0;
  }
  // Everything that can be wrong with the command is checked before the first run.
  HeadlessOptions options;
  drivers::sim::ScenarioSpec base;
  core::ControlParameters parameters;
  QJsonObject parameterJson;
  QString scenarioFile;
  std::unique_ptr<QSaveFile> report;
  std::shared_ptr<const ParameterSchema> schemaShared;
  std::shared_ptr<const OperatorScript> operatorScript;
  try {
    options = parseHeadlessArguments(arguments, defaultResources);
    const QDir resources(options.resources);
    schemaShared = std::make_shared<const ParameterSchema>(
        ParameterSchema::load(resources.filePath(QStringLiteral("parameters.json"))));
    const ParameterSchema& schema = *schemaShared;
    const ObjectDatabase objects =
        ObjectDatabase::load(resources.filePath(QStringLiteral("objects.json")));
    scenarioFile = resolveScenario(options.scenarioPath, options.resources);
    base = loadScenario(scenarioFile, objects);
    parameters = schema.defaults();
    schema.applyAssignments(parameters, options.assignments, QStringLiteral("--set"));
    parameterJson = schema.toJson(parameters);
    if (!options.operatorScript.isEmpty()) {
      operatorScript = std::make_shared<const OperatorScript>(
          OperatorScript::parse(options.operatorScript.toStdString(), schema, parameters));
    }
    if (!options.recordPath.isEmpty() &&
        !QFileInfo(QFileInfo(options.recordPath).absolutePath()).isDir()) {
      usageError(QStringLiteral("--record: the folder of \"") + options.recordPath +
                 QStringLiteral("\" does not exist"));
    }
    if (!options.reportPath.isEmpty() && !options.recordPath.isEmpty()) {
      // The report must not overwrite a recording or its sidecar (FILE.json beside FILE.csv).
      const QString reportFile = QFileInfo(options.reportPath).absoluteFilePath();
      const std::uint64_t firstSeed = options.seed.value_or(base.seed);
      for (int index = 0; index < options.seeds; ++index) {
        const RunObserverRequest request{options.recordPath, scenarioFile, index, options.seeds,
                                         firstSeed + static_cast<std::uint64_t>(index)};
        const QString csv = recordingPathFor(request);
        for (const QString& written : {csv, sidecarPathFor(csv)}) {
          if (QFileInfo(written).absoluteFilePath() == reportFile) {
            usageError(QStringLiteral("--report \"") + options.reportPath +
                       QStringLiteral("\" is the file --record writes (\"") + written +
                       QStringLiteral("\"); choose another name for the report"));
          }
        }
      }
    }
    if (!options.reportPath.isEmpty()) {
      report = openOutputFile(options.reportPath, QStringLiteral("--report"));
    }
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }

  if (!options.recordPath.isEmpty() && !runObserverAvailable()) {
    err << "handover-studio: --record: recording not available in this build; the runs are "
           "not recorded\n";
  }

  // The runs: seeds S, S+1, …; a batch randomises the partners' timing (seed_batch.hpp).
  SeedBatchOptions batch;
  batch.scenario = base;
  batch.parameters = parameters;
  batch.scenarioFile = scenarioFile;
  batch.firstSeed = options.seed.value_or(base.seed);
  batch.seeds = options.seeds;
  batch.jobs = options.jobs;
  batch.operatorScript = operatorScript;
  batch.randomOperator = options.randomOperator;
  batch.operatorSchema = schemaShared;
  SeedRunObserverFactory observers;
  if (!options.recordPath.isEmpty() && runObserverAvailable()) {
    observers = [&](int index, const drivers::sim::ScenarioSpec& spec) {
      const RunObserverRequest request{options.recordPath, scenarioFile, index, options.seeds,
                                       spec.seed};
      SeedRunObserver observed;
      observed.observer = observerFactory()(request);
      observed.recordingPath = recordingPathFor(request);
      return observed;
    };
  }
  const auto printProgress = [&](const SeedBatchProgress& progress) {
    const RunResult& run = *progress.last;
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.1f", run.wallTime);
    err << "run " << (run.seed - batch.firstSeed + 1) << "/" << progress.total << " seed "
        << run.seed << ": " << outcome(run) << " (" << wall << " s wall)\n";
    for (const std::string& note : run.notes) err << "  " << note << "\n";
    err.flush();
  };
  const auto curves = std::make_shared<const core::LimitSurfaceCurves>(parameters.pressureExponent);
  SeedBatchResult result;
  try {
    result = runSeedBatchWithObservers(batch, curves, observers, printProgress);
  } catch (const std::exception& error) {
    err << "handover-studio: " << error.what() << "\n";
    return 2;
  }

  // Summary.
  const std::vector<RunResult>& runs = result.runs;
  const int successes = result.successes;
  out << base.name << " (" << drivers::sim::taskKindName(base.task) << ", object " << base.object.id
      << "): " << runs.size() << (runs.size() == 1 ? " run, " : " runs, ") << successes
      << (successes == 1 ? " success" : " successes") << " ("
      << formatValue(100.0 * result.successRate) << " %)\n";
  out << "failures:";
  if (result.failures.empty()) out << " none";
  for (const auto& [kind, count] : result.failures) out << " " << kind << " " << count;
  out << "\n" << objectKeptText(result.objectKept) << "\n";
  std::size_t width = 6;
  for (const MetricSummary& s : result.metrics) width = std::max(width, s.key.size());
  char line[256];
  std::snprintf(line, sizeof line, "%-*s %10s   %-9s %10s %10s %5s\n", static_cast<int>(width),
                "metric", "mean", "± std", "min", "max", "n");
  out << line;
  for (const MetricSummary& s : result.metrics) {
    std::snprintf(line, sizeof line, "%-*s %10s ± %-9s %10s %10s %5d\n", static_cast<int>(width),
                  s.key.c_str(), formatValue(s.mean).c_str(), formatValue(s.std).c_str(),
                  formatValue(s.min).c_str(), formatValue(s.max).c_str(), s.n);
    out << line;
  }
  out.flush();

  // The report.
  if (report) {
    const QByteArray text = QJsonDocument(seedBatchReport(batch, result, parameterJson))
                                .toJson(QJsonDocument::Indented);
    if (!commitOutputFile(*report, text, QStringLiteral("--report"), err)) return 2;
  }
  return options.failOnFailure && successes < static_cast<int>(runs.size()) ? 1 : 0;
}

}  // namespace handover::app
