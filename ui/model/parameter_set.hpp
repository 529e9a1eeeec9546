// The parameter values the window edits (no widgets): the schema of resources/parameters.json,
// the current set, validation of every change (range, ν_s < ν_w, f_n,min < f_n,max) with the
// schema's messages, which keys are locked while a task runs (not live), and saving, loading and
// comparing parameter sets as JSON files.
//
// Parameter set file:
//   { "schema": "handover-studio/parameter-set", "version": 1, "software": "0.1.0",
//     "parameters": { "<schema key>": number, … } }
// Saving writes every key; loading accepts any subset (the other keys keep their values) and
// refuses the whole file on the first unknown key, non-number, out-of-range value or broken
// relation, naming the file and the key.
#pragma once

#include <QObject>
#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "app/config/parameter_schema.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::ui {

struct ParameterDifference {
  std::string key;
  double before = 0.0;
  double after = 0.0;
};

class ParameterSet : public QObject {
  Q_OBJECT

 public:
  ParameterSet(app::ParameterSchema schema, QObject* parent = nullptr);

  const app::ParameterSchema& schema() const { return schema_; }
  const core::ControlParameters& values() const { return values_; }
  core::ControlParameters defaults() const { return schema_.defaults(); }
  double value(const std::string& key) const;
  bool isDefault(const std::string& key) const;

  // While a task runs the parameters that are not live are locked.
  void setRunning(bool running);
  bool running() const { return running_; }
  bool locked(const std::string& key) const;
  QString lockReason(const std::string& key) const;  // empty when not locked

  // Validates and applies one change; on refusal returns the message (nothing changes).
  std::optional<QString> set(const std::string& key, double value);
  // The same for a whole set (e.g. a loaded file): all or nothing.
  std::optional<QString> setAll(const core::ControlParameters& values, const QString& origin);
  std::optional<QString> resetToDefault(const std::string& key);
  std::optional<QString> resetAllToDefaults();

  // Files. save: every key; throws app::ConfigError when the file cannot be written.
  void save(const QString& path) const;
  // Reads and validates a set file against the schema, starting from `base`; throws
  // app::ConfigError naming the file and the key.
  core::ControlParameters read(const QString& path, const core::ControlParameters& base) const;
  // Loads a file into the set (read + setAll); returns the refusal message, if any.
  std::optional<QString> load(const QString& path);

  // Keys whose values differ (schema order).
  std::vector<ParameterDifference> differences(const core::ControlParameters& a,
                                               const core::ControlParameters& b) const;

 signals:
  // One or more values changed: (key, old, new) for each; emitted after the change.
  void changed(const std::vector<handover::ui::ParameterDifference>& changes);
  void lockChanged(bool running);

 private:
  std::optional<QString> apply(const core::ControlParameters& next, const QString& origin);

  app::ParameterSchema schema_;
  core::ControlParameters values_;
  bool running_ = false;
};

double parameterValue(const core::ControlParameters& parameters, const std::string& key);

}  // namespace handover::ui
