// Loading and applying the parameter schema.
#include "app/config/parameter_schema.hpp"

#include <QSet>
#include <cmath>
#include <limits>

namespace handover::app {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::max();

[[noreturn]] void raise(const QString& message) {
  throw ConfigError(message.toStdString());
}

}  // namespace

ParameterSchema ParameterSchema::load(const QString& path) {
  const JsonFields root(path, QString(), readJsonObjectFile(path));
  if (root.string(QStringLiteral("schema")) != "handover-studio/parameters") {
    root.fail(QStringLiteral("schema"), QStringLiteral("must be \"handover-studio/parameters\""));
  }
  const int version = static_cast<int>(root.number(QStringLiteral("version"), 1, 1000));
  if (version != kVersion) {
    root.fail(QStringLiteral("version"), QStringLiteral("value ") + QString::number(version) +
                                             QStringLiteral(" is not supported; allowed ") +
                                             QString::number(kVersion));
  }
  ParameterSchema schema;
  const QJsonArray entries = root.array(QStringLiteral("parameters"));
  QSet<QString> seen;
  for (int i = 0; i < entries.size(); ++i) {
    const JsonFields entry = root.element(entries, QStringLiteral("parameters"), i);
    ParameterSpec spec;
    spec.key = entry.string(QStringLiteral("key"));
    const QString key = QString::fromStdString(spec.key);
    if (seen.contains(key)) {
      entry.fail(QStringLiteral("key"), QStringLiteral("\"") + key +
                                            QStringLiteral("\" is listed twice; keys are unique"));
    }
    seen.insert(key);
    if (core::findParameterBinding(spec.key) == nullptr) {
      entry.fail(QStringLiteral("key"),
                 QStringLiteral("\"") + key + QStringLiteral("\" is not a controller parameter"));
    }
    spec.symbol = entry.string(QStringLiteral("symbol"));
    spec.unit = entry.string(QStringLiteral("unit"));
    spec.group = entry.string(QStringLiteral("group"));
    spec.equation = entry.string(QStringLiteral("equation"));
    spec.description = entry.string(QStringLiteral("description"));
    spec.live = entry.boolean(QStringLiteral("live"));
    spec.min = entry.number(QStringLiteral("min"), -kUnbounded, kUnbounded);
    spec.max = entry.number(QStringLiteral("max"), spec.min, kUnbounded);
    spec.defaultValue = entry.number(QStringLiteral("default"), spec.min, spec.max);
    schema.parameters_.push_back(std::move(spec));
  }
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    if (!seen.contains(QString::fromUtf8(binding.key.data(), binding.key.size()))) {
      root.fail(QStringLiteral("parameters"),
                QStringLiteral("the controller parameter \"") +
                    QString::fromUtf8(binding.key.data(), binding.key.size()) +
                    QStringLiteral("\" is missing"));
    }
  }
  checkConsistency(schema.defaults(), path + QStringLiteral(": defaults"));
  return schema;
}

const ParameterSpec* ParameterSchema::find(std::string_view key) const {
  for (const ParameterSpec& spec : parameters_) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

core::ControlParameters ParameterSchema::defaults() const {
  core::ControlParameters parameters;
  for (const ParameterSpec& spec : parameters_) {
    parameters.*(core::findParameterBinding(spec.key)->member) = spec.defaultValue;
  }
  return parameters;
}

QJsonObject ParameterSchema::toJson(const core::ControlParameters& parameters) const {
  QJsonObject json;
  for (const ParameterSpec& spec : parameters_) {
    json[QString::fromStdString(spec.key)] =
        parameters.*(core::findParameterBinding(spec.key)->member);
  }
  return json;
}

void ParameterSchema::set(core::ControlParameters& parameters, std::string_view key, double value,
                          const QString& origin) const {
  const QString name = QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()));
  const ParameterSpec* spec = find(key);
  if (spec == nullptr) {
    raise(origin + QStringLiteral(": unknown parameter \"") + name +
          QStringLiteral("\"; see resources/parameters.json for the keys"));
  }
  if (!std::isfinite(value) || value < spec->min || value > spec->max) {
    raise(origin + QStringLiteral(": ") + name + QStringLiteral(": value ") + formatNumber(value) +
          QStringLiteral(" is out of range; allowed [") + formatNumber(spec->min) +
          QStringLiteral(", ") + formatNumber(spec->max) + QStringLiteral("] ") +
          QString::fromStdString(spec->unit));
  }
  parameters.*(core::findParameterBinding(key)->member) = value;
}

void ParameterSchema::applyAssignment(core::ControlParameters& parameters,
                                      const std::string& assignment, const QString& origin) const {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    raise(origin + QStringLiteral(": \"") + QString::fromStdString(assignment) +
          QStringLiteral("\" is not of the form key=value"));
  }
  const std::string key = assignment.substr(0, equals);
  const QString text = QString::fromStdString(assignment.substr(equals + 1)).trimmed();
  bool ok = false;
  const double value = text.toDouble(&ok);
  if (!ok) {
    raise(origin + QStringLiteral(": ") + QString::fromStdString(key) + QStringLiteral(": \"") +
          text + QStringLiteral("\" is not a number"));
  }
  set(parameters, key, value, origin);
}

void ParameterSchema::applyAssignments(core::ControlParameters& parameters,
                                       const std::vector<std::string>& assignments,
                                       const QString& origin) const {
  for (const std::string& assignment : assignments) applyAssignment(parameters, assignment, origin);
  checkConsistency(parameters, origin);
}

void ParameterSchema::checkConsistency(const core::ControlParameters& p, const QString& origin) {
  if (!(p.shareRatio < p.withdrawRatio)) {
    raise(origin + QStringLiteral(": fsm.share_ratio (ν_s = ") + formatNumber(p.shareRatio) +
          QStringLiteral(") must be below fsm.withdraw_ratio (ν_w = ") +
          formatNumber(p.withdrawRatio) + QStringLiteral("), Eqs. 14–15"));
  }
  if (!(p.closingGripForce < p.maxGripForce)) {
    raise(origin + QStringLiteral(": grip.min_force (") + formatNumber(p.closingGripForce) +
          QStringLiteral(" N) must be below grip.max_force (") + formatNumber(p.maxGripForce) +
          QStringLiteral(" N)"));
  }
}

}  // namespace handover::app
