// Listing the shipped scenarios and composing task × object scenarios from the task templates.
#include "app/config/scenario_catalog.hpp"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <exception>

#include "app/config/json_fields.hpp"
#include "app/config/scenario_file.hpp"
#include "drivers/sim/scenario_spec.hpp"

namespace handover::app {
namespace {

// The template of each task: the paper's experiment of that kind (§4.2 H2R+R2H with object A,
// §4.3 R2R with object C).
constexpr const char* kHumanTemplate = "h2r_r2h_object_A.json";
constexpr const char* kRobotTemplate = "r2r_object_C.json";
constexpr double kHumanOnlyDuration = 30.0;  // s, a composed H2R or R2H run
constexpr double kR2hInitialGrip = 6.0;      // N, a composed R2H robot starts holding with this

QJsonArray scaled(const QJsonArray& vector, double factor) {
  QJsonArray out;
  for (const QJsonValue& value : vector) out.append(value.toDouble() * factor);
  return out;
}

// A point on the template's object (object frame: x, y) moved to the same place relative to the
// new object's extent, so that a hand or a touch inside the one is inside the other.
QJsonArray onNewObject(const QJsonArray& point, const ObjectSpec& original,
                       const ObjectSpec& target) {
  QJsonArray out;
  for (int i = 0; i < 2 && i < point.size(); ++i) {
    out.append(point.at(i).toDouble() * target.size[static_cast<std::size_t>(i)] /
               original.size[static_cast<std::size_t>(i)]);
  }
  return out;
}

// The hand point of a partner entry, moved onto the new object.
void moveHandPoint(QJsonObject& json, const QString& partner, const ObjectSpec& original,
                   const ObjectSpec& target) {
  if (!json.contains(partner)) return;
  QJsonObject entry = json[partner].toObject();
  if (entry.contains(QStringLiteral("hand_point"))) {
    entry[QStringLiteral("hand_point")] =
        onNewObject(entry[QStringLiteral("hand_point")].toArray(), original, target);
  }
  json[partner] = entry;
}

}  // namespace

const std::vector<std::string>& scenarioTaskNames() {
  static const std::vector<std::string> names{"h2r+r2h", "h2r", "r2h", "r2r"};
  return names;
}

ScenarioCatalog::ScenarioCatalog(const QString& scenarioFolder, const ObjectDatabase& objects)
    : objects_(&objects) {
  const QDir folder(scenarioFolder);
  const QStringList files =
      folder.entryList({QStringLiteral("*.json")}, QDir::Files | QDir::Readable, QDir::Name);
  for (const QString& file : files) {
    const QString path = folder.absoluteFilePath(file);
    try {
      const QJsonObject json = readJsonObjectFile(path);
      const drivers::sim::ScenarioSpec spec = loadScenario(json, path, objects);
      ShippedScenario entry;
      entry.path = path;
      entry.fileName = file;
      entry.name = spec.name;
      entry.task = drivers::sim::taskKindName(spec.task);
      entry.object = spec.object.id;
      entry.description = json.value(QStringLiteral("description")).toString().toStdString();
      shipped_.push_back(entry);
    } catch (const std::exception& error) {
      problems_.push_back(QString::fromUtf8(error.what()));
    }
  }
}

ComposedScenario ScenarioCatalog::compose(const std::string& task,
                                          const std::string& object) const {
  ComposedScenario result;
  result.task = task;
  result.object = object;
  for (const ShippedScenario& entry : shipped_) {
    if (entry.task == task && entry.object == object) {
      result.origin = entry.fileName;
      try {
        result.json = readJsonObjectFile(entry.path);
        result.available = true;
      } catch (const std::exception& error) {
        result.reason = QString::fromUtf8(error.what());
      }
      return result;
    }
  }
  const bool robotToRobot = task == "r2r";
  const QString templateName = QString::fromLatin1(robotToRobot ? kRobotTemplate : kHumanTemplate);
  const auto templateEntry = std::find_if(
      shipped_.begin(), shipped_.end(), [&](const auto& e) { return e.fileName == templateName; });
  result.origin =
      QStringLiteral("task %1 × object %2, composed from %3")
          .arg(QString::fromStdString(task), QString::fromStdString(object), templateName);
  if (templateEntry == shipped_.end()) {
    result.reason = QStringLiteral("the template scenario %1 is missing").arg(templateName);
    return result;
  }
  const ObjectSpec* target = objects_->find(object);
  const ObjectSpec* original = objects_->find(templateEntry->object);
  if (target == nullptr || original == nullptr) {
    result.reason = QStringLiteral("object \"%1\" is not in the object database")
                        .arg(QString::fromStdString(object));
    return result;
  }
  try {
    QJsonObject json = readJsonObjectFile(templateEntry->path);
    json[QStringLiteral("object")] = QString::fromStdString(object);
    json[QStringLiteral("task")] = QString::fromStdString(task);
    json[QStringLiteral("name")] = QStringLiteral("%1_object_%2")
                                       .arg(QString::fromStdString(task))
                                       .replace(QLatin1Char('+'), QLatin1Char('_'))
                                       .arg(QString::fromStdString(object));
    json[QStringLiteral("description")] =
        QStringLiteral("Composed in the window: %1 with object %2 (%3) in place of %4.")
            .arg(templateName, QString::fromStdString(object), QString::fromStdString(target->name),
                 QString::fromStdString(templateEntry->object));
    if (!robotToRobot) {
      // The hands hold the new object where the template's hold theirs, relative to its size.
      moveHandPoint(json, QStringLiteral("human_giver"), *original, *target);
      moveHandPoint(json, QStringLiteral("human_receiver"), *original, *target);
      // The receiver's touches push with a fraction of the weight: keep the template's ratio
      // (a heavier object keeps the template's forces), at the same relative place.
      const double ratio = std::min(1.0, target->mass / original->mass);
      if (json.contains(QStringLiteral("human_receiver"))) {
        QJsonObject receiver = json[QStringLiteral("human_receiver")].toObject();
        QJsonArray touches = receiver[QStringLiteral("touches")].toArray();
        const drivers::sim::TouchEvent defaults;
        for (QJsonValueRef touch : touches) {
          QJsonObject t = touch.toObject();
          t[QStringLiteral("force")] = scaled(t[QStringLiteral("force")].toArray(), ratio);
          const QJsonArray point = t.contains(QStringLiteral("point"))
                                       ? t[QStringLiteral("point")].toArray()
                                       : QJsonArray{defaults.point.x(), defaults.point.y()};
          t[QStringLiteral("point")] = onNewObject(point, *original, *target);
          touch = t;
        }
        receiver[QStringLiteral("touches")] = touches;
        json[QStringLiteral("human_receiver")] = receiver;
      }
      if (task == "h2r") {
        json.remove(QStringLiteral("human_receiver"));
        json[QStringLiteral("duration")] = kHumanOnlyDuration;
      } else if (task == "r2h") {
        json.remove(QStringLiteral("human_giver"));
        json[QStringLiteral("duration")] = kHumanOnlyDuration;
        QJsonArray robots = json[QStringLiteral("robots")].toArray();
        QJsonObject robot = robots.at(0).toObject();
        robot[QStringLiteral("starts_holding")] = true;
        robot[QStringLiteral("initial_grip")] = kR2hInitialGrip;
        robot[QStringLiteral("start_offset")] = QJsonArray{0.0, 0.0};
        robots[0] = robot;
        json[QStringLiteral("robots")] = robots;
      }
    }
    loadScenario(json, result.origin, *objects_);  // validates; throws with the reason
    result.json = json;
    result.available = true;
  } catch (const std::exception& error) {
    result.reason = QString::fromUtf8(error.what());
  }
  return result;
}

}  // namespace handover::app
