// The headless runner: `handover-studio --headless --scenario FILE …` runs one scenario or a
// batch over seeds on the simulated world as fast as the CPU allows, scores every run
// (docs/method.md §8), prints progress and a summary, and writes a JSON report. Also the hook a
// recorder plugs into.
#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/headless/run_metrics.hpp"
#include "app/runtime/telemetry.hpp"
#include "app/runtime/tick_task.hpp"
#include "app/session/operator_script.hpp"
#include "core/contact/limit_surface.hpp"
#include "core/params/control_parameters.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

// Observer of a run (--record FILE): the runner calls it with every event and record of a run,
// in tick order (a tick's events before its record). The built-in one writes a recording
// (headless/recording_observer.hpp); setRunObserverFactory() replaces it (nullptr: none, then
// --record prints "recording not available in this build" and the runs go on unrecorded).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onRunStart(const drivers::sim::ScenarioSpec& /*scenario*/,
                          const core::ControlParameters& /*parameters*/) {}
  virtual void onEvent(const RuntimeEvent& event) noexcept = 0;
  virtual void onRecord(const TelemetryRecord& record) noexcept = 0;
  virtual void onRunEnd(const RunMetrics& /*metrics*/) {}
};

struct RunObserverRequest {
  QString recordPath;  // --record FILE as given
  QString scenarioFile;
  int runIndex = 0;  // 0-based
  int runCount = 1;  // a batch needs one file per run (the factory decides the names)
  std::uint64_t seed = 0;
};

// Returns the observer of one run, or nullptr. May be called from two threads with --jobs 2.
using RunObserverFactory =
    std::function<std::unique_ptr<RunObserver>(const RunObserverRequest& request)>;
void setRunObserverFactory(RunObserverFactory factory);
bool runObserverAvailable();

struct RunResult {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string recording;  // the run's recording (CSV path), empty when not recorded
  bool success = false;
  FailureKind failure = FailureKind::None;
  std::vector<PhaseScore> phases;
  std::vector<MetricValue> metrics;
  std::vector<TransitionEntry> transitions;
  int droppedTransitions = 0;
  double simulatedTime = 0.0;      // s
  double wallTime = 0.0;           // s
  bool abandoned = false;          // stopped before its end (runScenarioOnce's abandon)
  std::vector<std::string> notes;  // what the controller refused and why (force noise holds)
  std::string operatorScript;      // the operator's actions played into the run (their text)
};

// Runs the scenario to its end (duration, drop or the operator's Stop) in lockstep and scores it.
// Once `abandon` (may be null) is set the run stops at the next tick and comes back with
// abandoned = true (its figures are those of a run cut short: not to be reported). `script` (may
// be null): the operator's actions, played in before the ticks they are due at.
RunResult runScenarioOnce(const drivers::sim::ScenarioSpec& scenario,
                          const core::ControlParameters& parameters,
                          const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
                          RunObserver* observer = nullptr,
                          const std::atomic<bool>* abandon = nullptr,
                          const OperatorScript* script = nullptr);

struct MetricSummary {
  std::string key;
  int n = 0;  // runs where the figure is defined
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (0 for n = 1)
  double ci95 =
      0.0;  // half-width of the 95 % confidence interval of the mean (Student t; NaN n < 2)
  double min = 0.0;
  double max = 0.0;
};

// Per-key statistics over the runs, keys in the order of their first appearance.
std::vector<MetricSummary> summarizeMetrics(const std::vector<RunResult>& runs);

struct HeadlessOptions {
  QString scenarioPath;
  QString resources;  // parameters.json, objects.json, scenarios/
  std::vector<std::string> assignments;
  int seeds = 1;
  std::optional<std::uint64_t> seed;
  QString recordPath;
  QString reportPath;
  bool failOnFailure = false;
  int jobs = 1;
  QString operatorScript;       // --operator TEXT
  bool randomOperator = false;  // --operator-random
};

// A scenario argument: FILE as given, or resources/scenarios/FILE when only that exists.
QString resolveScenario(const QString& path, const QString& resources);

// Parses the arguments after the program name (--headless may be among them). Throws ConfigError
// for an unknown option, a missing value or a value out of range.
HeadlessOptions parseHeadlessArguments(const QStringList& arguments,
                                       const QString& defaultResources);
void printHeadlessUsage(std::ostream& out);

// The whole command: 0 when it ran (whatever the outcome), 1 with --fail-on-failure when a
// handover failed, 2 for a usage or configuration error (then no report is written).
int runHeadless(const QStringList& arguments, const QString& defaultResources, std::ostream& out,
                std::ostream& err);

}  // namespace handover::app
