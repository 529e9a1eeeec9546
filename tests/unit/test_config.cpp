// Loading resources/parameters.json and resources/objects.json, and the message every kind of bad
// input produces: it names the file, the key, the value and what is allowed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <functional>
#include <string>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR

namespace handover::app {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);

QJsonObject readResource(const QString& name) {
  return readJsonObjectFile(QDir(kResources).filePath(name));
}

class ConfigFiles : public ::testing::Test {
 protected:
  QString write(const QString& name, const QByteArray& bytes) {
    const QString path = directory_.filePath(name);
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
    return path;
  }
  QString write(const QString& name, const QJsonObject& object) {
    return write(name, QJsonDocument(object).toJson());
  }
  // The error message load() throws for a modified copy of a shipped resource.
  template <typename Loader>
  std::string errorOf(const QString& resource, const std::function<void(QJsonObject&)>& edit,
                      Loader load) {
    QJsonObject root = readResource(resource);
    edit(root);
    const QString path = write(resource, root);
    try {
      load(path);
    } catch (const ConfigError& error) {
      return error.what();
    }
    return "(no error)";
  }
  std::string schemaError(const std::function<void(QJsonObject&)>& edit) {
    return errorOf(QStringLiteral("parameters.json"), edit,
                   [](const QString& p) { ParameterSchema::load(p); });
  }
  std::string objectsError(const std::function<void(QJsonObject&)>& edit) {
    return errorOf(QStringLiteral("objects.json"), edit,
                   [](const QString& p) { ObjectDatabase::load(p); });
  }

  QTemporaryDir directory_;
};

// The position of a parameter in the file (entries are added over time: name them, not a number).
int parameterIndex(const QJsonObject& root, const QString& parameterKey) {
  const QJsonArray entries = root[QStringLiteral("parameters")].toArray();
  for (int i = 0; i < entries.size(); ++i) {
    if (entries[i].toObject()[QStringLiteral("key")].toString() == parameterKey) return i;
  }
  ADD_FAILURE() << "no parameter " << parameterKey.toStdString();
  return 0;
}

// Edits the field `key` of parameters[index] (or removes it when value is undefined).
void editParameter(QJsonObject& root, int index, const QString& key, const QJsonValue& value) {
  QJsonArray entries = root[QStringLiteral("parameters")].toArray();
  QJsonObject entry = entries[index].toObject();
  if (value.isUndefined()) {
    entry.remove(key);
  } else {
    entry[key] = value;
  }
  entries[index] = entry;
  root[QStringLiteral("parameters")] = entries;
}

void editObjectFriction(QJsonObject& root, int index, const QString& key, const QJsonValue& value) {
  QJsonArray objects = root[QStringLiteral("objects")].toArray();
  QJsonObject object = objects[index].toObject();
  QJsonObject friction = object[QStringLiteral("friction")].toObject();
  QJsonObject iiwa = friction[QStringLiteral("iiwa")].toObject();
  if (value.isUndefined()) {
    iiwa.remove(key);
  } else {
    iiwa[key] = value;
  }
  friction[QStringLiteral("iiwa")] = iiwa;
  object[QStringLiteral("friction")] = friction;
  objects[index] = object;
  root[QStringLiteral("objects")] = objects;
}

TEST(ParameterSchemaFile, ShippedSchemaLoadsAndItsDefaultsAreTheControllersDefaults) {
  const ParameterSchema schema =
      ParameterSchema::load(QDir(kResources).filePath(QStringLiteral("parameters.json")));
  EXPECT_EQ(schema.parameters().size(), core::parameterBindings().size());
  const core::ControlParameters fromSchema = schema.defaults();
  const core::ControlParameters builtIn;
  for (const core::ParameterBinding& binding : core::parameterBindings()) {
    EXPECT_DOUBLE_EQ(fromSchema.*binding.member, builtIn.*binding.member) << binding.key;
    const ParameterSpec* spec = schema.find(binding.key);
    ASSERT_NE(spec, nullptr) << binding.key;
    EXPECT_FALSE(spec->unit.empty());
    EXPECT_FALSE(spec->equation.empty());
    EXPECT_FALSE(spec->description.empty());
  }
  // docs/method.md §6 values.
  EXPECT_DOUBLE_EQ(fromSchema.observerGain, 4000.0);
  EXPECT_DOUBLE_EQ(fromSchema.pullThreshold, 0.6);
  EXPECT_DOUBLE_EQ(fromSchema.virtualAngleThreshold, 0.087);
}

TEST(ObjectDatabaseFile, ShippedObjectsAreTable1) {
  const ObjectDatabase objects =
      ObjectDatabase::load(QDir(kResources).filePath(QStringLiteral("objects.json")));
  ASSERT_EQ(objects.objects().size(), 5u);
  const ObjectSpec* c = objects.find("C");
  ASSERT_NE(c, nullptr);
  EXPECT_DOUBLE_EQ(c->mass, 0.082);
  ASSERT_NE(c->frictionFor("sia5f"), nullptr);
  EXPECT_DOUBLE_EQ(c->frictionFor("sia5f")->mu, 0.65);
  EXPECT_DOUBLE_EQ(c->frictionFor("sia5f")->viscousPerArea, 4.61e8);
  EXPECT_DOUBLE_EQ(c->frictionFor("sia5f")->delta, 4.80e-3);
  EXPECT_DOUBLE_EQ(objects.find("A")->frictionFor("iiwa")->mu, 0.85);
  EXPECT_DOUBLE_EQ(objects.find("D")->frictionFor("sia5f")->viscousPerArea, 1.73e9);
  EXPECT_EQ(objects.find("E")->frictionFor("sia5f"), nullptr);
}

TEST(SharingHysteresis, LightestObjectExceedsTheForceNoise) {
  const ObjectDatabase objects =
      ObjectDatabase::load(QDir(kResources).filePath(QStringLiteral("objects.json")));
  double lightest = 1e9;
  for (const ObjectSpec& object : objects.objects()) lightest = std::min(lightest, object.mass);
  const core::ControlParameters defaults;
  EXPECT_GT(core::sharingHysteresis(defaults, lightest * 9.81), defaults.forceNoise);
  EXPECT_NEAR(core::sharingHysteresis(defaults, 0.082 * 9.81), 0.48 * 0.082 * 9.81, 1e-12);
}

TEST_F(ConfigFiles, UnreadableAndMalformedFiles) {
  const QString missing = directory_.filePath(QStringLiteral("nowhere.json"));
  try {
    ParameterSchema::load(missing);
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), AllOf(HasSubstr("nowhere.json"), HasSubstr("cannot be read")));
  }
  const QString broken = write(QStringLiteral("broken.json"), QByteArray("{\"schema\": [1, 2"));
  try {
    ObjectDatabase::load(broken);
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(),
                AllOf(HasSubstr("broken.json"), HasSubstr("not valid JSON at character")));
  }
  const QString array = write(QStringLiteral("array.json"), QByteArray("[1, 2]"));
  EXPECT_THROW(ParameterSchema::load(array), ConfigError);
}

TEST_F(ConfigFiles, SchemaErrorsNameFileKeyValueAndRange) {
  EXPECT_THAT(schemaError([](QJsonObject& r) { editParameter(r, 4, "default", 2e6); }),
              AllOf(HasSubstr("parameters.json"), HasSubstr("parameters[4].default"),
                    HasSubstr("2000000"), HasSubstr("out of range"), HasSubstr("[1, 1000000]")));
  EXPECT_THAT(schemaError([](QJsonObject& r) {
                editParameter(r, 1, "min", QJsonValue(QJsonValue::Undefined));
              }),
              AllOf(HasSubstr("parameters[1].min"), HasSubstr("missing"), HasSubstr("a number")));
  EXPECT_THAT(schemaError([](QJsonObject& r) { editParameter(r, 2, "live", "yes"); }),
              AllOf(HasSubstr("parameters[2].live"), HasSubstr("\"yes\""), HasSubstr("boolean")));
  EXPECT_THAT(schemaError([](QJsonObject& r) { editParameter(r, 0, "default", "four"); }),
              AllOf(HasSubstr("parameters[0].default"), HasSubstr("expected a number")));
  EXPECT_THAT(schemaError([](QJsonObject& r) { editParameter(r, 3, "max", 0.0001); }),
              AllOf(HasSubstr("parameters[3].max"), HasSubstr("out of range")));
  EXPECT_THAT(schemaError([](QJsonObject& r) { editParameter(r, 3, "key", "contact.nonsense"); }),
              AllOf(HasSubstr("contact.nonsense"), HasSubstr("not a controller parameter")));
  EXPECT_THAT(
      schemaError([](QJsonObject& r) { editParameter(r, 3, "key", "contact.static_margin"); }),
      HasSubstr("listed twice"));
  EXPECT_THAT(schemaError([](QJsonObject& r) {
                QJsonArray entries = r["parameters"].toArray();
                entries.removeLast();
                r["parameters"] = entries;
              }),
              AllOf(HasSubstr("sensor.noise_margin"), HasSubstr("is missing")));
  EXPECT_THAT(schemaError([](QJsonObject& r) { r["version"] = 2; }),
              AllOf(HasSubstr("version"), HasSubstr("not supported")));
  EXPECT_THAT(schemaError([](QJsonObject& r) { r.remove("parameters"); }),
              AllOf(HasSubstr("parameters"), HasSubstr("missing"), HasSubstr("an array")));
  // ν_s ≥ ν_w violates Eqs. 14–15.
  EXPECT_THAT(schemaError([](QJsonObject& r) {
                editParameter(r, parameterIndex(r, "fsm.share_ratio"), "default", 0.99);
              }),
              AllOf(HasSubstr("fsm.share_ratio"), HasSubstr("must be below fsm.withdraw_ratio")));
}

TEST_F(ConfigFiles, OverridesAreCheckedAgainstTheSchema) {
  const ParameterSchema schema =
      ParameterSchema::load(QDir(kResources).filePath(QStringLiteral("parameters.json")));
  core::ControlParameters p = schema.defaults();
  schema.applyAssignment(p, "fsm.pull_threshold=0.8", QStringLiteral("--set"));
  EXPECT_DOUBLE_EQ(p.pullThreshold, 0.8);
  auto message = [&](const std::string& assignment) -> std::string {
    try {
      schema.applyAssignment(p, assignment, QStringLiteral("--set"));
    } catch (const ConfigError& error) {
      return error.what();
    }
    return "(no error)";
  };
  EXPECT_THAT(message("fsm.pull_threshold=50"),
              AllOf(HasSubstr("--set"), HasSubstr("fsm.pull_threshold"), HasSubstr("50"),
                    HasSubstr("[0.05, 20] N")));
  EXPECT_THAT(message("grip.max_force=abc"),
              AllOf(HasSubstr("grip.max_force"), HasSubstr("not a number")));
  EXPECT_THAT(message("no.such.key=1"),
              AllOf(HasSubstr("unknown parameter"), HasSubstr("no.such.key")));
  EXPECT_THAT(message("fsm.pull_threshold"), HasSubstr("not of the form key=value"));
  EXPECT_THAT(message("grip.min_force=nan"), HasSubstr("out of range"));
  EXPECT_DOUBLE_EQ(p.pullThreshold, 0.8);  // failed assignments change nothing
  p.closingGripForce = 5.0;
  p.maxGripForce = 4.0;
  EXPECT_THROW(ParameterSchema::checkConsistency(p, QStringLiteral("--set")), ConfigError);
}

TEST_F(ConfigFiles, ObjectErrorsNameFileKeyValueAndRange) {
  EXPECT_THAT(objectsError([](QJsonObject& r) { editObjectFriction(r, 2, "mu", 7.5); }),
              AllOf(HasSubstr("objects.json"), HasSubstr("objects[2].friction.iiwa.mu"),
                    HasSubstr("7.5"), HasSubstr("[0.01, 3]")));
  EXPECT_THAT(objectsError([](QJsonObject& r) {
                editObjectFriction(r, 0, "delta", QJsonValue(QJsonValue::Undefined));
              }),
              AllOf(HasSubstr("objects[0].friction.iiwa.delta"), HasSubstr("missing")));
  EXPECT_THAT(
      objectsError([](QJsonObject& r) { editObjectFriction(r, 1, "viscous_per_area", "high"); }),
      AllOf(HasSubstr("objects[1].friction.iiwa.viscous_per_area"), HasSubstr("\"high\""),
            HasSubstr("expected a number")));
  EXPECT_THAT(objectsError([](QJsonObject& r) {
                QJsonArray objects = r["objects"].toArray();
                QJsonObject a = objects[0].toObject();
                a["size"] = QJsonArray{0.1, 0.2};
                objects[0] = a;
                r["objects"] = objects;
              }),
              AllOf(HasSubstr("objects[0].size"), HasSubstr("expected 3")));
  EXPECT_THAT(objectsError([](QJsonObject& r) {
                QJsonArray objects = r["objects"].toArray();
                QJsonObject a = objects[3].toObject();
                a["size"] = QJsonArray{0.1, -0.2, 0.1};
                a["shape"] = "box";
                objects[3] = a;
                r["objects"] = objects;
              }),
              AllOf(HasSubstr("objects[3].size[1]"), HasSubstr("-0.2"), HasSubstr("out of range")));
  EXPECT_THAT(objectsError([](QJsonObject& r) {
                QJsonArray objects = r["objects"].toArray();
                QJsonObject a = objects[1].toObject();
                a["shape"] = "sphere";
                objects[1] = a;
                r["objects"] = objects;
              }),
              AllOf(HasSubstr("objects[1].shape"), HasSubstr("sphere"), HasSubstr("\"box\"")));
  EXPECT_THAT(objectsError([](QJsonObject& r) {
                QJsonArray objects = r["objects"].toArray();
                QJsonObject a = objects[1].toObject();
                a["id"] = "A";
                objects[1] = a;
                r["objects"] = objects;
              }),
              HasSubstr("not unique"));
  EXPECT_THAT(objectsError([](QJsonObject& r) {
                QJsonArray objects = r["objects"].toArray();
                objects.append(42);
                r["objects"] = objects;
              }),
              AllOf(HasSubstr("objects[5]"), HasSubstr("expected an object")));
}

}  // namespace
}  // namespace handover::app
