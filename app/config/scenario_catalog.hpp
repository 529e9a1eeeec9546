// The simulated scenarios a user can choose from: every shipped scenario file, and a scenario
// for any task × object of the object database — the shipped one when there is one, otherwise
// composed from the task's template (the paper's experiment of that kind) with the object
// swapped, validated by the same loader as a file. A combination that does not make a valid
// scenario (e.g. a robot without a friction entry for the object) is listed with the reason.
#pragma once

#include <QJsonObject>
#include <QString>
#include <string>
#include <vector>

#include "app/config/object_database.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {

// The tasks of a scenario file's "task" field, in the order a chooser lists them.
const std::vector<std::string>& scenarioTaskNames();  // "h2r+r2h", "h2r", "r2h", "r2r"

struct ShippedScenario {
  QString path;        // absolute
  QString fileName;    // e.g. "h2r_r2h_object_A.json"
  std::string name;    // the scenario's own name
  std::string task;    // "h2r+r2h" …
  std::string object;  // object id
  std::string description;
};

// One task × object combination.
struct ComposedScenario {
  std::string task;
  std::string object;
  bool available = false;
  QString origin;    // the shipped file it is, or "… composed from <template>"
  QString reason;    // why it is not available (the loader's message)
  QJsonObject json;  // the scenario (valid when available)
};

class ScenarioCatalog {
 public:
  // Reads every *.json of `scenarioFolder` (sorted by name). A file that does not load is kept
  // out and its message listed in problems().
  ScenarioCatalog(const QString& scenarioFolder, const ObjectDatabase& objects);

  const std::vector<ShippedScenario>& shipped() const { return shipped_; }
  const std::vector<QString>& problems() const { return problems_; }

  // The scenario for task × object (see the file comment). Never throws.
  ComposedScenario compose(const std::string& task, const std::string& object) const;

 private:
  const ObjectDatabase* objects_;
  std::vector<ShippedScenario> shipped_;
  std::vector<QString> problems_;
};

}  // namespace handover::app
