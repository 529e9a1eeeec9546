// The parameter schema resources/parameters.json (key, symbol, unit, range, default, group,
// equation, description, live): loading with validation, defaults, and validated changes from
// "key=value" overrides, the GUI's sliders and config files.
#pragma once

#include <QJsonObject>
#include <QString>
#include <string>
#include <string_view>
#include <vector>

#include "app/config/json_fields.hpp"
#include "core/params/control_parameters.hpp"

namespace handover::app {

struct ParameterSpec {
  std::string key;
  std::string symbol;
  std::string unit;
  std::string group;
  std::string equation;
  std::string description;
  double min = 0.0;
  double max = 0.0;
  double defaultValue = 0.0;
  bool live = true;  // may change while a task runs
};

class ParameterSchema {
 public:
  static constexpr int kVersion = 1;

  // Throws ConfigError for an unreadable or malformed file, a missing key, a wrong type, a value
  // out of range, a default outside [min, max], a duplicate key, or a key the controller does
  // not know (and for a controller parameter the schema does not list).
  static ParameterSchema load(const QString& path);

  const std::vector<ParameterSpec>& parameters() const { return parameters_; }
  const ParameterSpec* find(std::string_view key) const;

  core::ControlParameters defaults() const;
  // Every key of the schema with its value in `parameters` ({"fsm.pull_threshold": 0.6, …}).
  QJsonObject toJson(const core::ControlParameters& parameters) const;

  // Sets one parameter after checking the key and the range; throws ConfigError naming the key,
  // the value and the allowed range. `origin` prefixes the message (e.g. "--set").
  void set(core::ControlParameters& parameters, std::string_view key, double value,
           const QString& origin) const;
  // Parses and applies "key=value".
  void applyAssignment(core::ControlParameters& parameters, const std::string& assignment,
                       const QString& origin) const;
  // Every "key=value" in order, then checkConsistency(): what each command's --set list does.
  void applyAssignments(core::ControlParameters& parameters,
                        const std::vector<std::string>& assignments, const QString& origin) const;

  // Relations between parameters: ν_s < ν_w (Eqs. 14–15) and f_n,min < f_n,max. Throws.
  static void checkConsistency(const core::ControlParameters& parameters, const QString& origin);

 private:
  std::vector<ParameterSpec> parameters_;
};

}  // namespace handover::app
