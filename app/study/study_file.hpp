// A study: scenarios × a grid of parameter values × seeds, read from a JSON study file and
// validated like the scenarios (every message names the file, the field and what is allowed),
// expanded into numbered points and runs, and sliced into deterministic shards.
#pragma once

#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/params/control_parameters.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

class ParameterSchema;
class ObjectDatabase;

// One axis of the grid: one parameter, or several zipped (their j-th values go together).
struct StudyAxis {
  std::vector<std::string> keys;
  std::vector<std::vector<double>> values;  // values[k][j]: key k's j-th value
  int size() const { return values.empty() ? 0 : static_cast<int>(values.front().size()); }
};

struct StudyScenario {
  QString file;  // as resolved (absolute)
  drivers::sim::ScenarioSpec spec;
};

// One grid point of one scenario.
struct StudyPoint {
  int scenario = 0;                                    // index into StudySpec::scenarios
  std::vector<std::pair<std::string, double>> values;  // the grid's values, axis order
  core::ControlParameters parameters;  // defaults, then "set", then values (checked)
};

using ParameterValues = std::vector<std::pair<std::string, double>>;

struct StudySpec {
  QString file;
  std::string name;
  std::string description;
  std::vector<StudyScenario> scenarios;
  int seeds = 1;                           // per point
  std::optional<std::uint64_t> firstSeed;  // default: each scenario's own seed
  std::optional<double> duration;          // s, replaces every scenario's duration
  ParameterValues fixed;                   // "set": the same for every point
  std::vector<StudyAxis> axes;
  std::vector<StudyPoint> points;  // scenario-major, then the grid, first axis slowest
  // SHA-256 (hex) of the study file's content and of every file it reads (scenarios,
  // parameters.json, objects.json): shards of one study carry the same.
  QString fingerprint;

  int runCount() const { return static_cast<int>(points.size()) * seeds; }
};

// The limits of a study file.
inline constexpr int kMaxStudySeeds = 100000;
inline constexpr int kMaxAxisValues = 10000;
inline constexpr long long kMaxStudyRuns = 1000000;

// Reads and checks a study file against the schema and the objects of `resources`: unknown
// fields, scenario files (looked up beside the study, as given, then in resources/scenarios/),
// parameter keys, every point's values (range and consistency). Throws ConfigError.
StudySpec loadStudy(const QString& path, const QString& resources);
StudySpec loadStudy(const QString& path, const ParameterSchema& schema,
                    const ObjectDatabase& objects, const QString& resources,
                    const QString& resourceFingerprint);

// Run `index` of the study (0-based, < runCount()): point index / seeds, seed index % seeds;
// the scenario with its seed and the batch's partner timing (headless/seed_batch.hpp) and the
// study's duration.
struct StudyRun {
  int index = 0;
  int point = 0;
  drivers::sim::ScenarioSpec spec;
};
StudyRun studyRun(const StudySpec& study, int index);

// A deterministic slice of the runs: shard `index` of `count` (1-based) holds the runs whose
// index ≡ index − 1 (mod count), whatever the machine.
struct StudyShard {
  int index = 1;
  int count = 1;
  bool holds(int run) const { return run % count == index - 1; }
  int size(int runs) const { return runs / count + (runs % count > index - 1 ? 1 : 0); }
};
// "I/N" with 1 ≤ I ≤ N ≤ 100000; throws ConfigError naming the option and what is allowed.
StudyShard parseStudyShard(const QString& text, const QString& option);

// The study as its reports describe it (name, file, fingerprint, seeds, first seed, duration,
// set, axes, scenarios, point and run counts).
QJsonObject studyJson(const StudySpec& study);
// A point as its report entry begins: point, scenario (file name), scenario_name, values.
QJsonObject studyPointJson(const StudySpec& study, int point);

}  // namespace handover::app
