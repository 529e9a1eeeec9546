// Loading the object database with validated fields.
#include "app/config/object_database.hpp"

#include <QSet>

namespace handover::app {

const ObjectFriction* ObjectSpec::frictionFor(std::string_view robot) const {
  for (const ObjectFriction& entry : friction) {
    if (entry.robot == robot) return &entry;
  }
  return nullptr;
}

ObjectDatabase ObjectDatabase::load(const QString& path) {
  const JsonFields root(path, QString(), readJsonObjectFile(path));
  if (root.string(QStringLiteral("schema")) != "handover-studio/objects") {
    root.fail(QStringLiteral("schema"), QStringLiteral("must be \"handover-studio/objects\""));
  }
  const int version = static_cast<int>(root.number(QStringLiteral("version"), 1, 1000));
  if (version != kVersion) {
    root.fail(QStringLiteral("version"), QStringLiteral("value ") + QString::number(version) +
                                             QStringLiteral(" is not supported; allowed ") +
                                             QString::number(kVersion));
  }
  ObjectDatabase database;
  const QJsonArray entries = root.array(QStringLiteral("objects"));
  QSet<QString> ids;
  for (int i = 0; i < entries.size(); ++i) {
    const JsonFields entry = root.element(entries, QStringLiteral("objects"), i);
    ObjectSpec object;
    object.id = entry.string(QStringLiteral("id"));
    if (object.id.empty() || ids.contains(QString::fromStdString(object.id))) {
      entry.fail(QStringLiteral("id"), QStringLiteral("\"") + QString::fromStdString(object.id) +
                                           QStringLiteral("\" is empty or not unique"));
    }
    ids.insert(QString::fromStdString(object.id));
    object.name = entry.string(QStringLiteral("name"));
    object.shape = entry.string(QStringLiteral("shape"));
    if (object.shape != "box" && object.shape != "cylinder") {
      entry.fail(QStringLiteral("shape"), QStringLiteral("\"") +
                                              QString::fromStdString(object.shape) +
                                              QStringLiteral("\" is not allowed; allowed \"box\" "
                                                             "or \"cylinder\""));
    }
    object.mass = entry.number(QStringLiteral("mass"), 0.001, 50.0);
    const QJsonArray size = entry.array(QStringLiteral("size"));
    if (size.size() != 3) {
      entry.fail(QStringLiteral("size"), QStringLiteral("has ") + QString::number(size.size()) +
                                             QStringLiteral(" entries; expected 3 (x, y, z in m)"));
    }
    for (int axis = 0; axis < 3; ++axis) {
      object.size[axis] = entry.arrayNumber(size, QStringLiteral("size"), axis, 0.001, 2.0);
    }
    const QJsonArray cog = entry.array(QStringLiteral("grasp_to_cog"));
    if (cog.size() != 2) {
      entry.fail(QStringLiteral("grasp_to_cog"),
                 QStringLiteral("has ") + QString::number(cog.size()) +
                     QStringLiteral(" entries; expected 2 (x, y in m)"));
    }
    for (int axis = 0; axis < 2; ++axis) {
      object.graspToCog[axis] =
          entry.arrayNumber(cog, QStringLiteral("grasp_to_cog"), axis, -1.0, 1.0);
    }
    const JsonFields friction = entry.child(QStringLiteral("friction"));
    if (friction.object().isEmpty()) {
      entry.fail(QStringLiteral("friction"),
                 QStringLiteral("is empty; expected at least one robot (e.g. \"iiwa\")"));
    }
    for (auto it = friction.object().constBegin(); it != friction.object().constEnd(); ++it) {
      const JsonFields pair = friction.child(it.key());
      ObjectFriction values;
      values.robot = it.key().toStdString();
      values.mu = pair.number(QStringLiteral("mu"), 0.01, 3.0);
      values.viscousPerArea = pair.number(QStringLiteral("viscous_per_area"), 0.0, 1e12);
      values.delta = pair.number(QStringLiteral("delta"), 1e-5, 0.1);
      values.sigma1 = pair.optionalNumber(QStringLiteral("sigma1"), 1e-6, 10.0, 0.0);
      object.friction.push_back(std::move(values));
    }
    database.objects_.push_back(std::move(object));
  }
  return database;
}

const ObjectSpec* ObjectDatabase::find(std::string_view id) const {
  for (const ObjectSpec& object : objects_) {
    if (object.id == id) return &object;
  }
  return nullptr;
}

}  // namespace handover::app
