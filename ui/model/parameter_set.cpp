// ParameterSet: validated edits, locks while running, the parameter-set JSON files.
#include "ui/model/parameter_set.hpp"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <cmath>

#include "app/config/json_fields.hpp"
#include "app/recording/recording_format.hpp"

namespace handover::ui {
namespace {

constexpr const char* kSetSchema = "handover-studio/parameter-set";
constexpr int kSetVersion = 1;

}  // namespace

double parameterValue(const core::ControlParameters& parameters, const std::string& key) {
  const core::ParameterBinding* binding = core::findParameterBinding(key);
  return binding != nullptr ? parameters.*(binding->member) : std::nan("");
}

ParameterSet::ParameterSet(app::ParameterSchema schema, QObject* parent)
    : QObject(parent), schema_(std::move(schema)), values_(schema_.defaults()) {}

double ParameterSet::value(const std::string& key) const {
  return parameterValue(values_, key);
}

bool ParameterSet::isDefault(const std::string& key) const {
  const app::ParameterSpec* spec = schema_.find(key);
  return spec != nullptr && value(key) == spec->defaultValue;
}

void ParameterSet::setRunning(bool running) {
  if (running_ == running) return;
  running_ = running;
  emit lockChanged(running_);
}

bool ParameterSet::locked(const std::string& key) const {
  const app::ParameterSpec* spec = schema_.find(key);
  return running_ && spec != nullptr && !spec->live;
}

QString ParameterSet::lockReason(const std::string& key) const {
  if (!locked(key)) return {};
  return QStringLiteral("%1 is not live: it is taken when a task starts; stop the run to change it")
      .arg(QString::fromStdString(key));
}

std::optional<QString> ParameterSet::apply(const core::ControlParameters& next,
                                           const QString& origin) {
  try {
    app::ParameterSchema::checkConsistency(next, origin);
  } catch (const app::ConfigError& error) {
    return QString::fromUtf8(error.what());
  }
  const std::vector<ParameterDifference> changes = differences(values_, next);
  for (const ParameterDifference& d : changes) {
    if (locked(d.key)) return lockReason(d.key);
  }
  values_ = next;
  if (!changes.empty()) emit changed(changes);
  return std::nullopt;
}

std::optional<QString> ParameterSet::set(const std::string& key, double value) {
  core::ControlParameters next = values_;
  try {
    schema_.set(next, key, value, QStringLiteral("parameter"));
  } catch (const app::ConfigError& error) {
    return QString::fromUtf8(error.what());
  }
  return apply(next, QStringLiteral("parameter"));
}

std::optional<QString> ParameterSet::setAll(const core::ControlParameters& values,
                                            const QString& origin) {
  for (const app::ParameterSpec& spec : schema_.parameters()) {
    core::ControlParameters probe = values_;
    try {
      schema_.set(probe, spec.key, parameterValue(values, spec.key), origin);
    } catch (const app::ConfigError& error) {
      return QString::fromUtf8(error.what());
    }
  }
  return apply(values, origin);
}

std::optional<QString> ParameterSet::resetToDefault(const std::string& key) {
  const app::ParameterSpec* spec = schema_.find(key);
  if (spec == nullptr)
    return QStringLiteral("unknown parameter \"%1\"").arg(QString::fromStdString(key));
  return set(key, spec->defaultValue);
}

std::optional<QString> ParameterSet::resetAllToDefaults() {
  return setAll(schema_.defaults(), QStringLiteral("defaults"));
}

void ParameterSet::save(const QString& path) const {
  const QJsonObject parameters = schema_.toJson(values_);
  QJsonObject root;
  root[QStringLiteral("schema")] = QString::fromLatin1(kSetSchema);
  root[QStringLiteral("version")] = kSetVersion;
  root[QStringLiteral("software")] = QString::fromLatin1(app::softwareVersion());
  root[QStringLiteral("parameters")] = parameters;
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(QJsonDocument(root).toJson(QJsonDocument::Indented)) < 0 || !file.commit()) {
    throw app::ConfigError(
        QStringLiteral("%1: cannot be written (%2)").arg(path, file.errorString()).toStdString());
  }
}

core::ControlParameters ParameterSet::read(const QString& path,
                                           const core::ControlParameters& base) const {
  const app::JsonFields root(path, QString(), app::readJsonObjectFile(path));
  root.rejectUnknownKeys({"schema", "version", "software", "parameters"});
  if (root.string(QStringLiteral("schema")) != kSetSchema) {
    root.fail(QStringLiteral("schema"),
              QStringLiteral("must be \"%1\" (a parameter set saved by Handover Studio)")
                  .arg(QString::fromLatin1(kSetSchema)));
  }
  const int version = static_cast<int>(root.number(QStringLiteral("version"), 1, 1000));
  if (version != kSetVersion) {
    root.fail(
        QStringLiteral("version"),
        QStringLiteral("value %1 is not supported; allowed %2").arg(version).arg(kSetVersion));
  }
  const app::JsonFields fields = root.child(QStringLiteral("parameters"));
  core::ControlParameters values = base;
  const QJsonObject& object = fields.object();
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string key = it.key().toStdString();
    const app::ParameterSpec* spec = schema_.find(key);
    if (spec == nullptr) {
      fields.fail(it.key(), QStringLiteral("is not a parameter of resources/parameters.json"));
    }
    const double number = fields.number(it.key(), spec->min, spec->max);
    schema_.set(values, key, number, path);
  }
  app::ParameterSchema::checkConsistency(values, path);
  return values;
}

std::optional<QString> ParameterSet::load(const QString& path) {
  core::ControlParameters values;
  try {
    values = read(path, values_);
  } catch (const app::ConfigError& error) {
    return QString::fromUtf8(error.what());
  }
  return setAll(values, path);
}

std::vector<ParameterDifference> ParameterSet::differences(const core::ControlParameters& a,
                                                           const core::ControlParameters& b) const {
  std::vector<ParameterDifference> out;
  for (const app::ParameterSpec& spec : schema_.parameters()) {
    const double before = parameterValue(a, spec.key);
    const double after = parameterValue(b, spec.key);
    if (before != after) out.push_back({spec.key, before, after});
  }
  return out;
}

}  // namespace handover::ui
