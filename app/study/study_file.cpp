// Reading a study file: the fields, the grid's axes (ranges, lists, zips), every point checked
// against the schema, the fingerprint of everything the study reads; runs and shards.
#include "app/study/study_file.hpp"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>
#include <set>

#include "app/config/json_fields.hpp"
#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_file.hpp"
#include "app/headless/headless_runner.hpp"
#include "app/headless/seed_batch.hpp"

namespace handover::app {
namespace {

// A scenario named by a study: beside the study file, as given, then resources/scenarios/.
QString resolveStudyScenario(const QString& name, const QString& studyFolder,
                             const QString& resources) {
  const QString beside = QDir(studyFolder).filePath(name);
  if (QFileInfo(name).isRelative() && QFileInfo::exists(beside)) {
    return QFileInfo(beside).absoluteFilePath();
  }
  const QString found = resolveScenario(name, resources);
  return QFileInfo::exists(found) ? QFileInfo(found).absoluteFilePath() : QString();
}

// One axis value list: an array of numbers, or {"from", "to", "steps"} (steps values from `from`
// to `to`, both included; one step is `from` alone).
std::vector<double> axisValues(const JsonFields& axis, const QString& key) {
  const QJsonValue value = axis.object().value(key);
  std::vector<double> values;
  if (value.isArray()) {
    const QJsonArray list = value.toArray();
    if (list.isEmpty() || list.size() > kMaxAxisValues) {
      axis.fail(key, QStringLiteral("a list of values needs 1 to %1 numbers, not %2")
                         .arg(kMaxAxisValues)
                         .arg(list.size()));
    }
    for (int i = 0; i < list.size(); ++i) {
      values.push_back(axis.arrayNumber(list, key, i, -1e300, 1e300));
    }
    return values;
  }
  if (value.isObject()) {
    const JsonFields range = axis.child(key);
    range.rejectUnknownKeys({"from", "to", "steps"});
    const double from = range.number(QStringLiteral("from"), -1e300, 1e300);
    const double to = range.number(QStringLiteral("to"), -1e300, 1e300);
    const double steps = range.number(QStringLiteral("steps"), 1, kMaxAxisValues);
    if (steps != std::floor(steps)) {
      range.fail(QStringLiteral("steps"), QStringLiteral("must be a whole number of values"));
    }
    const int n = static_cast<int>(steps);
    for (int j = 0; j < n; ++j) {
      // Both ends exactly: the last value is `to`, not from + (n − 1)·step rounded.
      values.push_back(j == n - 1 && n > 1 ? to : from + (to - from) * j / std::max(n - 1, 1));
    }
    return values;
  }
  axis.fail(key, QStringLiteral("must be a list of numbers or {\"from\", \"to\", \"steps\"}"));
}

// "grid": {key: values, …} (one axis per key, in key order) or [{key: values, …}, …] (one axis
// per element; several keys in one element are zipped).
std::vector<StudyAxis> readAxes(const JsonFields& study, const ParameterSchema& schema) {
  std::vector<StudyAxis> axes;
  if (!study.has(QStringLiteral("grid"))) return axes;
  const QJsonValue grid = study.object().value(QStringLiteral("grid"));
  if (grid.isObject()) {
    const JsonFields fields = study.child(QStringLiteral("grid"));
    for (const QString& key : fields.object().keys()) {
      StudyAxis axis;
      axis.keys.push_back(key.toStdString());
      axis.values.push_back(axisValues(fields, key));
      axes.push_back(std::move(axis));
    }
  } else if (grid.isArray()) {
    const QJsonArray list = study.array(QStringLiteral("grid"));
    for (int i = 0; i < list.size(); ++i) {
      const JsonFields element = study.element(list, QStringLiteral("grid"), i);
      if (element.object().isEmpty()) {
        study.fail(QStringLiteral("grid[%1]").arg(i),
                   QStringLiteral("an axis needs at least one parameter"));
      }
      StudyAxis axis;
      for (const QString& key : element.object().keys()) {
        axis.keys.push_back(key.toStdString());
        axis.values.push_back(axisValues(element, key));
      }
      for (std::size_t k = 1; k < axis.values.size(); ++k) {
        if (axis.values[k].size() != axis.values[0].size()) {
          element.fail(QString::fromStdString(axis.keys[k]),
                       QStringLiteral("zipped with %1, so it needs %2 values like it, not %3")
                           .arg(QString::fromStdString(axis.keys[0]))
                           .arg(axis.values[0].size())
                           .arg(axis.values[k].size()));
        }
      }
      axes.push_back(std::move(axis));
    }
  } else {
    study.fail(QStringLiteral("grid"),
               QStringLiteral("must be an object {key: values} or a list of axes [{key: values}]"));
  }
  std::set<std::string> seen;
  for (const StudyAxis& axis : axes) {
    for (const std::string& key : axis.keys) {
      if (schema.find(key) == nullptr) {
        study.fail(QStringLiteral("grid"),
                   QStringLiteral("unknown parameter \"%1\" (the keys of parameters.json)")
                       .arg(QString::fromStdString(key)));
      }
      if (!seen.insert(key).second) {
        study.fail(
            QStringLiteral("grid"),
            QStringLiteral("\"%1\" is on more than one axis").arg(QString::fromStdString(key)));
      }
    }
  }
  return axes;
}

QString valuesText(const ParameterValues& values) {
  QStringList parts;
  for (const auto& [key, value] : values) {
    parts << QString::fromStdString(key) + QLatin1Char('=') + formatNumber(value);
  }
  return parts.join(QStringLiteral(", "));
}

}  // namespace

StudySpec loadStudy(const QString& path, const QString& resources) {
  const QDir folder(resources);
  const QString parametersFile = folder.filePath(QStringLiteral("parameters.json"));
  const QString objectsFile = folder.filePath(QStringLiteral("objects.json"));
  const ParameterSchema schema = ParameterSchema::load(parametersFile);
  const ObjectDatabase objects = ObjectDatabase::load(objectsFile);
  QCryptographicHash hash(QCryptographicHash::Sha256);
  hash.addData(readFileBytes(parametersFile));
  hash.addData(readFileBytes(objectsFile));
  return loadStudy(path, schema, objects, resources, QString::fromLatin1(hash.result().toHex()));
}

StudySpec loadStudy(const QString& path, const ParameterSchema& schema,
                    const ObjectDatabase& objects, const QString& resources,
                    const QString& resourceFingerprint) {
  const QByteArray bytes = readFileBytes(path);
  const JsonFields study(path, QString(), readJsonObjectFile(path));
  study.rejectUnknownKeys(
      {"study", "description", "scenarios", "seeds", "first_seed", "duration_s", "set", "grid"});
  StudySpec spec;
  spec.file = QFileInfo(path).absoluteFilePath();
  spec.name = study.string(QStringLiteral("study"));
  if (spec.name.empty()) study.fail(QStringLiteral("study"), QStringLiteral("needs a name"));
  spec.description =
      study.has(QStringLiteral("description")) ? study.string(QStringLiteral("description")) : "";
  const auto whole = [&](const char* key, double value) {
    if (value != std::floor(value)) {
      study.fail(QLatin1String(key),
                 QStringLiteral("must be a whole number, not %1").arg(formatNumber(value)));
    }
    return value;
  };
  spec.seeds =
      static_cast<int>(whole("seeds", study.number(QStringLiteral("seeds"), 1, kMaxStudySeeds)));
  if (study.has(QStringLiteral("first_seed"))) {
    spec.firstSeed = static_cast<std::uint64_t>(
        whole("first_seed", study.number(QStringLiteral("first_seed"), 0, 4294967295.0)));
  }
  if (study.has(QStringLiteral("duration_s"))) {
    spec.duration = study.number(QStringLiteral("duration_s"), 0.1, 3600.0);
  }

  QCryptographicHash hash(QCryptographicHash::Sha256);
  hash.addData(bytes);
  hash.addData(resourceFingerprint.toLatin1());
  const QJsonArray scenarios = study.array(QStringLiteral("scenarios"));
  if (scenarios.isEmpty()) {
    study.fail(QStringLiteral("scenarios"), QStringLiteral("needs at least one scenario file"));
  }
  const QString studyFolder = QFileInfo(path).absolutePath();
  for (int i = 0; i < scenarios.size(); ++i) {
    const QString key = QStringLiteral("scenarios[%1]").arg(i);
    if (!scenarios[i].isString()) study.fail(key, QStringLiteral("must be a file name"));
    const QString name = scenarios[i].toString();
    const QString file = resolveStudyScenario(name, studyFolder, resources);
    if (file.isEmpty()) {
      study.fail(key, QStringLiteral("\"%1\" found neither beside the study, nor as given, nor in "
                                     "resources/scenarios/")
                          .arg(name));
    }
    StudyScenario scenario{file, loadScenario(file, objects)};
    if (spec.duration) scenario.spec.duration = *spec.duration;
    hash.addData(readFileBytes(file));
    spec.scenarios.push_back(std::move(scenario));
  }

  core::ControlParameters base = schema.defaults();
  if (study.has(QStringLiteral("set"))) {
    const JsonFields set = study.child(QStringLiteral("set"));
    for (const QString& key : set.object().keys()) {
      if (schema.find(key.toStdString()) == nullptr) {
        set.fail(key, QStringLiteral("unknown parameter (the keys of parameters.json)"));
      }
      const double value = set.number(key, -1e300, 1e300);
      spec.fixed.emplace_back(key.toStdString(), value);
      schema.set(base, key.toStdString(), value, path + QStringLiteral(": set"));
    }
  }
  spec.axes = readAxes(study, schema);
  for (const StudyAxis& axis : spec.axes) {
    for (const std::string& key : axis.keys) {
      for (const auto& [fixedKey, value] : spec.fixed) {
        if (fixedKey == key) {
          study.fail(QStringLiteral("grid"),
                     QStringLiteral("\"%1\" is both in \"set\" and on an axis")
                         .arg(QString::fromStdString(key)));
        }
      }
    }
  }

  // Scenarios × points × seeds, refused as soon as the product passes the limit (it would
  // overflow long before the grid's own limits do: 10 000 values an axis).
  long long runs = static_cast<long long>(spec.scenarios.size()) * spec.seeds;
  long long gridSize = 1;
  for (const StudyAxis& axis : spec.axes) {
    if (runs > kMaxStudyRuns / axis.size()) {
      study.fail(QStringLiteral("grid"),
                 QStringLiteral("more than %1 runs (scenarios × points × seeds): a study may have "
                                "at most %1")
                     .arg(kMaxStudyRuns));
    }
    runs *= axis.size();
    gridSize *= axis.size();
  }
  if (runs > kMaxStudyRuns) {
    study.fail(QStringLiteral("seeds"),
               QStringLiteral("%1 runs (scenarios × points × seeds); a study may have at most %2")
                   .arg(runs)
                   .arg(kMaxStudyRuns));
  }

  // The grid's points, first axis slowest; each checked once (range and consistency).
  std::vector<ParameterValues> grid;
  std::vector<core::ControlParameters> gridParameters;
  for (long long g = 0; g < gridSize; ++g) {
    ParameterValues values;
    long long rest = g;
    std::vector<int> at(spec.axes.size());
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      at[a] = static_cast<int>(rest % spec.axes[a].size());
      rest /= spec.axes[a].size();
    }
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      for (std::size_t k = 0; k < spec.axes[a].keys.size(); ++k) {
        values.emplace_back(spec.axes[a].keys[k],
                            spec.axes[a].values[k][static_cast<std::size_t>(at[a])]);
      }
    }
    core::ControlParameters parameters = base;
    const QString origin =
        path + QStringLiteral(": grid point %1 (%2)").arg(g).arg(valuesText(values));
    for (const auto& [key, value] : values) schema.set(parameters, key, value, origin);
    ParameterSchema::checkConsistency(parameters, origin);
    grid.push_back(std::move(values));
    gridParameters.push_back(parameters);
  }
  for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
    for (std::size_t g = 0; g < grid.size(); ++g) {
      spec.points.push_back({static_cast<int>(s), grid[g], gridParameters[g]});
    }
  }
  spec.fingerprint = QString::fromLatin1(hash.result().toHex());
  return spec;
}

StudyRun studyRun(const StudySpec& study, int index) {
  StudyRun run;
  run.index = index;
  run.point = index / study.seeds;
  const StudyPoint& point = study.points[static_cast<std::size_t>(run.point)];
  const drivers::sim::ScenarioSpec& base =
      study.scenarios[static_cast<std::size_t>(point.scenario)].spec;
  run.spec = seedBatchScenario(base, study.firstSeed.value_or(base.seed), index % study.seeds,
                               study.seeds);
  return run;
}

StudyShard parseStudyShard(const QString& text, const QString& option) {
  const QStringList parts = text.split(QLatin1Char('/'));
  bool indexOk = false;
  bool countOk = false;
  const int index = parts.size() == 2 ? parts[0].toInt(&indexOk) : 0;
  const int count = parts.size() == 2 ? parts[1].toInt(&countOk) : 0;
  if (!indexOk || !countOk || count < 1 || count > kMaxStudySeeds || index < 1 || index > count) {
    throw ConfigError(
        (option + QStringLiteral(" \"") + text +
         QStringLiteral("\": expected I/N with 1 ≤ I ≤ N ≤ %1 (e.g. 2/8)").arg(kMaxStudySeeds))
            .toStdString());
  }
  return {index, count};
}

QJsonObject studyJson(const StudySpec& study) {
  QJsonObject set;
  for (const auto& [key, value] : study.fixed) set[QString::fromStdString(key)] = value;
  QJsonArray axes;
  for (const StudyAxis& axis : study.axes) {
    QJsonArray keys;
    QJsonArray values;
    for (std::size_t k = 0; k < axis.keys.size(); ++k) {
      keys.append(QString::fromStdString(axis.keys[k]));
      QJsonArray list;
      for (const double v : axis.values[k]) list.append(v);
      values.append(list);
    }
    axes.append(QJsonObject{{QStringLiteral("keys"), keys}, {QStringLiteral("values"), values}});
  }
  QJsonArray scenarios;
  for (const StudyScenario& scenario : study.scenarios) {
    scenarios.append(
        QJsonObject{{QStringLiteral("file"), QFileInfo(scenario.file).fileName()},
                    {QStringLiteral("name"), QString::fromStdString(scenario.spec.name)},
                    {QStringLiteral("task"),
                     QString::fromLatin1(drivers::sim::taskKindName(scenario.spec.task))},
                    {QStringLiteral("object"), QString::fromStdString(scenario.spec.object.id)},
                    {QStringLiteral("duration_s"), scenario.spec.duration}});
  }
  return QJsonObject{{QStringLiteral("name"), QString::fromStdString(study.name)},
                     {QStringLiteral("description"), QString::fromStdString(study.description)},
                     {QStringLiteral("file"), QFileInfo(study.file).fileName()},
                     {QStringLiteral("fingerprint"), study.fingerprint},
                     {QStringLiteral("seeds"), study.seeds},
                     {QStringLiteral("first_seed"),
                      study.firstSeed ? QJsonValue(static_cast<qint64>(*study.firstSeed))
                                      : QJsonValue(QJsonValue::Null)},
                     {QStringLiteral("duration_s"),
                      study.duration ? QJsonValue(*study.duration) : QJsonValue(QJsonValue::Null)},
                     {QStringLiteral("set"), set},
                     {QStringLiteral("axes"), axes},
                     {QStringLiteral("scenarios"), scenarios},
                     {QStringLiteral("points"), static_cast<int>(study.points.size())},
                     {QStringLiteral("runs"), study.runCount()}};
}

QJsonObject studyPointJson(const StudySpec& study, int point) {
  const StudyPoint& p = study.points[static_cast<std::size_t>(point)];
  const StudyScenario& scenario = study.scenarios[static_cast<std::size_t>(p.scenario)];
  QJsonObject values;
  for (const auto& [key, value] : p.values) values[QString::fromStdString(key)] = value;
  return QJsonObject{{QStringLiteral("point"), point},
                     {QStringLiteral("scenario"), QFileInfo(scenario.file).fileName()},
                     {QStringLiteral("scenario_name"), QString::fromStdString(scenario.spec.name)},
                     {QStringLiteral("values"), values}};
}

}  // namespace handover::app
