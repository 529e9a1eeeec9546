// Seed batches as a library: one scenario run over seeds S, S+1, … on one or two threads, scored
// (docs/method.md §8), summarised (success rate with its Wilson interval, per-metric statistics)
// and turned into the headless --report JSON. The headless command and the window's batch both run
// on it.
#pragma once

#include <QJsonObject>
#include <QString>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/headless/headless_runner.hpp"
#include "app/session/operator_script.hpp"
#include "core/contact/limit_surface.hpp"
#include "core/params/control_parameters.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

struct SeedBatchOptions {
  drivers::sim::ScenarioSpec scenario;  // the base scenario
  core::ControlParameters parameters;
  QString scenarioFile;  // for the report and the recordings' sidecars
  std::uint64_t firstSeed = 1;
  int seeds = 1;
  int jobs = 1;  // threads (at most one per run)
  // Non-empty: every run recorded there as run_<seed>.csv (+ sidecar) by a RecordingObserver;
  // the folder is created when missing.
  QString recordFolder;
  // The operator (session/operator_script.hpp): one script for every run, or, with
  // randomOperator, a random one drawn from each run's seed (operatorSchema must then be set).
  std::shared_ptr<const OperatorScript> operatorScript;
  bool randomOperator = false;
  std::shared_ptr<const ParameterSchema> operatorSchema;
};

struct SeedBatchProgress {
  int finished = 0;                 // runs finished so far, this one included
  int total = 0;                    // runs in the batch
  const RunResult* last = nullptr;  // the run just finished (valid during the call only)
};

// Whether the runs kept the object where it was held (docs/safety.md): the grip invariant from the
// controller's signals (*.grip_deficit_time_s, *.worst_grip_deficit_N) and the truth's slide in
// the fingers outside a release (*.slide_outside_release_m), over every phase and robot.
struct ObjectKeptSummary {
  int runsWithGripDeficit = 0;       // runs with some time under f_nLS past the grip loop's lag
  double gripDeficitTime = 0.0;      // s, the longest of one run
  double worstGripDeficit = 0.0;     // N
  int runsWithSlide = 0;             // runs that slid more than kSlideLimit outside a release
  double largestSlide = 0.0;         // m
  double largestReceivedTurn = 0.0;  // rad, in a robot receiver's fingers after the release
  int drops = 0;
};
ObjectKeptSummary objectKeptSummary(const std::vector<RunResult>& runs);
// One line for a summary: "object kept: grip under f_nLS past 50 ms in 0 runs; slid > 5 mm
// outside a release in 0 runs (largest 0.1 mm); turn in the receiver after the release at most
// 0.047 rad; drops 0".
std::string objectKeptText(const ObjectKeptSummary& summary);

struct SeedBatchResult {
  std::vector<RunResult> runs;  // the finished runs only, in seed order
  // The cancel flag kept at least one run from starting.
  bool cancelled = false;
  int successes = 0;
  std::map<std::string, int> failures;                 // failureKindName → count
  std::vector<MetricSummary> metrics;                  // summarizeMetrics(runs)
  double successRate = 0.0;                            // successes / runs (0 without runs)
  double successRateLow = 0.0, successRateHigh = 0.0;  // Wilson score 95 % interval
  double receiverTimingJitter = 0.0;  // s, the receiver's timing_jitter the runs had
  ObjectKeptSummary objectKept;       // objectKeptSummary(runs)
};

// Seed `index` (0-based) of a batch of `seeds` from `base`: seed firstSeed + index and, when
// seeds > 1, the partner timing randomised (receiver timing_jitter 0.2 s when it has none).
drivers::sim::ScenarioSpec seedBatchScenario(const drivers::sim::ScenarioSpec& base,
                                             std::uint64_t firstSeed, int index, int seeds);
// The seed specs exactly as the headless command makes them: seeds S, S+1, … and, when seeds > 1,
// the partner timing randomised (receiver timing_jitter 0.2 s when the scenario has none).
std::vector<drivers::sim::ScenarioSpec> seedBatchScenarios(const SeedBatchOptions& options);

// The observer of one run of a batch (null: not observed) and the CSV path it records to, which
// becomes RunResult::recording.
struct SeedRunObserver {
  std::unique_ptr<RunObserver> observer;
  QString recordingPath;
};
// Called with the run's index in the batch (0-based) and its spec, from the thread that runs it
// (two threads with jobs 2).
using SeedRunObserverFactory =
    std::function<SeedRunObserver(int index, const drivers::sim::ScenarioSpec& spec)>;

// Runs the batch on `jobs` threads (the calling thread alone for jobs 1).
// progress (may be empty) is called after each finished run from the thread that ran it; the
// calls never overlap (runSeedBatch serialises them under a lock, so keep them short).
// cancel (may be null): once it is set no new run starts; runs in progress finish and the
// finished runs are kept. The first error a run throws (what runScenarioOnce throws, e.g. a
// RecordingError) or progress throws also stops new runs, and is rethrown after the threads are
// joined.
SeedBatchResult runSeedBatch(const SeedBatchOptions& options,
                             const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
                             const std::function<void(const SeedBatchProgress&)>& progress = {},
                             const std::atomic<bool>* cancel = nullptr);
// The same with each run's observer from `observers` (may be empty: no run observed) instead of
// options.recordFolder's (the headless --record FILE naming goes through here).
SeedBatchResult runSeedBatchWithObservers(
    const SeedBatchOptions& options, const std::shared_ptr<const core::LimitSurfaceCurves>& curves,
    const SeedRunObserverFactory& observers,
    const std::function<void(const SeedBatchProgress&)>& progress = {},
    const std::atomic<bool>* cancel = nullptr);

// The headless --report JSON: software, scenario, parameters (`parameterJson`: key → value),
// runs, summary (runs, successes, success_rate, success_rate_ci95 = [low, high], cancelled,
// failures, metrics).
QJsonObject seedBatchReport(const SeedBatchOptions& options, const SeedBatchResult& result,
                            const QJsonObject& parameterJson);

// A figure of a report: the number, or null where it is not defined (NaN, infinite).
QJsonValue reportNumber(double value);
// The summary of one metric as a report gives it: mean, std, ci95, min, max (null where not
// defined), n.
QJsonObject metricSummaryJson(const MetricSummary& summary);
// One run of a report: scenario, seed, recording, success, failure, simulated and wall time,
// phases, metrics (NaN as null) and, withTransitions, the logged transitions.
QJsonObject runResultJson(const RunResult& run, bool withTransitions = true);
// What a report's run entry gives back: scenario, seed, success, failure, metrics (null → NaN),
// simulated and wall time (the fields a summary is computed from).
RunResult runResultFromJson(const QJsonObject& object);

// Wilson score interval of a success rate, 95 % (z = 1.96); [0, 1] without runs (n = 0).
double wilsonLow(int successes, int n);
double wilsonHigh(int successes, int n);

}  // namespace handover::app
