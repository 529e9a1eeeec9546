// The window's model classes without a window: the signal store (series, state spans, bounded
// memory), the event log (texts, bound), the parameter set (validation, files), and the
// scenario catalogue (shipped files and task × object compositions).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cmath>

#include "app/config/object_database.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/config/scenario_catalog.hpp"
#include "app/config/scenario_file.hpp"
#include "build_paths.hpp"
#include "ui/model/event_log.hpp"
#include "ui/model/parameter_set.hpp"
#include "ui/model/signal_store.hpp"

namespace handover::ui {
namespace {

QString resource(const char* name) {
  return QDir(QString::fromUtf8(HANDOVER_RESOURCE_DIR)).filePath(QString::fromLatin1(name));
}

app::TelemetryRecord recordAt(double t, std::uint8_t state, double grip) {
  app::TelemetryRecord r;
  r.time = t;
  r.robotCount = 2;
  r.robots[0].machine = static_cast<std::uint8_t>(app::MachineKind::R2H);
  r.robots[0].fsmState = state;
  r.robots[0].gripForce = grip;
  r.robots[0].servoError = 0.004;
  r.robots[1].machine = static_cast<std::uint8_t>(app::MachineKind::R2RGiver);
  return r;
}

TEST(SignalStore, SeriesHoldEverySampleInDisplayUnitsAndAnswerAtAnyTime) {
  SignalStore store(2);
  for (int i = 0; i < 100; ++i) store.append(recordAt(i * 0.002, 0, i));
  EXPECT_EQ(store.samples(), 100u);
  EXPECT_EQ(store.series(SignalId::GripForce, 0)->size(), 100);
  EXPECT_EQ(store.series(SignalId::GripForce, 1)->size(), 100);
  EXPECT_DOUBLE_EQ(store.valueAt(SignalId::GripForce, 0, 0.0101), 5.0);  // the sample at 0.010
  EXPECT_DOUBLE_EQ(store.valueAt(SignalId::ServoError, 0, 0.05), 4.0);   // m → mm
  EXPECT_TRUE(std::isnan(store.valueAt(SignalId::GripForce, 0, -1.0)));
  EXPECT_TRUE(std::isnan(store.valueAt(SignalId::GripForce, 0, 5.0)));
  // f_z,i^w before the capture is NaN: a gap, not a zero.
  EXPECT_TRUE(std::isnan(store.valueAt(SignalId::InitialVerticalForce, 0, 0.1)));
}

TEST(SignalStore, StateSpansFollowTheMachineAndHolds) {
  SignalStore store(1);
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += 0.002) store.append(recordAt(t, 0, 1.0));
  for (int i = 0; i < 10; ++i, t += 0.002) store.append(recordAt(t, 1, 1.0));
  app::TelemetryRecord held = recordAt(t, 1, 1.0);
  held.robots[0].holdReason = static_cast<std::uint8_t>(app::HoldReason::Operator);
  store.append(held);
  const auto& spans = store.states(0);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[0].state, 0);
  EXPECT_EQ(spans[1].state, 1);
  EXPECT_FALSE(spans[1].hold);
  EXPECT_TRUE(spans[2].hold);
  EXPECT_DOUBLE_EQ(spans[0].end, spans[1].start);
  ASSERT_NE(store.stateAt(0, 0.025), nullptr);
  EXPECT_EQ(store.stateAt(0, 0.025)->state, 1);
  EXPECT_EQ(store.stateAt(0, 1.0), nullptr);
}

TEST(SignalStore, MemoryStaysBoundedByTheRetention) {
  SignalStore store(2);
  store.setRetention(5.0);
  std::uint8_t state = 0;
  int size10 = 0;
  for (int i = 0; i < 60 * 500; ++i) {
    if (i % 500 == 0) state = static_cast<std::uint8_t>((state + 1) % 4);
    store.append(recordAt(i * 0.002, state, 1.0));
    if (i == 10 * 500) size10 = store.series(SignalId::GripForce, 0)->size();
  }
  const int size60 = store.series(SignalId::GripForce, 0)->size();
  const double held = 5.0 + SignalStore::kTrimStep;  // at most, between two trims
  EXPECT_LE(size60, static_cast<int>((held + 0.01) * 500));
  EXPECT_GE(size60, 5 * 500);
  EXPECT_NEAR(size60, size10, SignalStore::kTrimStep * 500);  // the same after 60 s as after 10 s
  EXPECT_GE(store.firstTime(), 60.0 - held - 0.01);
  EXPECT_LE(store.states(0).size(), 8u);  // a span a second, only the last ≈ 5 s kept
}

TEST(EventLog, TransitionsReadAsTheyHappenedAndTheLogIsBounded) {
  EventLog log(nullptr, 3);
  app::RuntimeEvent event;
  event.kind = app::RuntimeEvent::Kind::Transition;
  event.time = 1.25;
  event.robot = 0;
  event.transition.machine = "R2H";
  event.transition.from = "Sharing";
  event.transition.to = "Release";
  event.transition.guard = "Eq. 16";
  event.transition.values[0] = {"f_pull", 0.71};
  event.transition.values[1] = {"psi_p", 0.6};
  event.transition.valueCount = 2;
  log.addRuntimeEvent(event);
  ASSERT_EQ(log.size(), 1);
  EXPECT_EQ(log.entry(0).summary(), QStringLiteral("R2H Sharing → Release"));
  EXPECT_EQ(log.entry(0).guard, QStringLiteral("Eq. 16"));
  EXPECT_EQ(log.entry(0).valuesText(), QStringLiteral("f_pull = 0.71, psi_p = 0.6"));
  EXPECT_EQ(log.data(log.index(0, EventLog::TimeColumn), Qt::DisplayRole).toString(),
            QStringLiteral("1.250"));
  app::RuntimeEvent hold;
  hold.kind = app::RuntimeEvent::Kind::HoldEntered;
  hold.reason = app::HoldReason::SensorSilent;
  log.addRuntimeEvent(hold);
  EXPECT_TRUE(log.entry(1).text.contains(QStringLiteral("fingertip sensor silent")));
  app::RuntimeEvent adopted;
  adopted.kind = app::RuntimeEvent::Kind::ParametersAdopted;
  log.addRuntimeEvent(adopted);  // the controller describes those
  EXPECT_EQ(log.size(), 2);
  for (int i = 0; i < 5; ++i) log.addRuntimeEvent(event);
  EXPECT_EQ(log.size(), 3);  // bounded: the oldest went first
}

class ParameterSetTest : public ::testing::Test {
 protected:
  ParameterSet set{app::ParameterSchema::load(resource("parameters.json"))};
  QTemporaryDir folder;
  QString write(const char* name, const QByteArray& text) {
    const QString path = QDir(folder.path()).filePath(QString::fromLatin1(name));
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(text);
    return path;
  }
};

TEST_F(ParameterSetTest, ChangesAreValidatedAndReported) {
  std::vector<ParameterDifference> seen;
  QObject::connect(&set, &ParameterSet::changed,
                   [&](const std::vector<ParameterDifference>& changes) { seen = changes; });
  EXPECT_EQ(set.set("fsm.pull_threshold", 0.8), std::nullopt);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].key, "fsm.pull_threshold");
  EXPECT_EQ(seen[0].before, 0.6);
  EXPECT_EQ(seen[0].after, 0.8);
  EXPECT_FALSE(set.isDefault("fsm.pull_threshold"));
  const auto refused = set.set("fsm.pull_threshold", -1.0);
  ASSERT_TRUE(refused.has_value());
  EXPECT_TRUE(refused->contains(QStringLiteral("allowed [0.05, 20]"))) << refused->toStdString();
  EXPECT_TRUE(set.set("no.such.key", 1.0).has_value());
  EXPECT_TRUE(set.set("fsm.share_ratio", 0.985).has_value());  // ≥ ν_w
  EXPECT_EQ(set.values().shareRatio, 0.5);
  set.setRunning(true);
  EXPECT_TRUE(set.locked("loop.rate"));
  EXPECT_FALSE(set.locked("fsm.pull_threshold"));
  EXPECT_TRUE(set.set("contact.pressure_exponent", 3.0).has_value());
  set.setRunning(false);
  EXPECT_EQ(set.set("contact.pressure_exponent", 3.0), std::nullopt);
}

TEST_F(ParameterSetTest, FilesNameTheFileAndTheKeyOfWhatIsWrong) {
  const QString wrongSchema = write("a.json", R"({"schema": "x", "version": 1, "parameters": {}})");
  const QString outOfRange = write(
      "b.json",
      R"({"schema": "handover-studio/parameter-set", "version": 1, "parameters": {"fsm.lift_threshold": 99}})");
  const QString relation = write(
      "c.json",
      R"({"schema": "handover-studio/parameter-set", "version": 1, "parameters": {"fsm.share_ratio": 0.99}})");
  const QString notJson = write("d.json", "{ parameters");
  for (const QString& path : {wrongSchema, outOfRange, relation, notJson}) {
    const auto refusal = set.load(path);
    ASSERT_TRUE(refusal.has_value()) << path.toStdString();
    EXPECT_TRUE(refusal->contains(path)) << refusal->toStdString();
  }
  EXPECT_TRUE(set.load(outOfRange)->contains(QStringLiteral("fsm.lift_threshold")));
  EXPECT_TRUE(set.load(relation)->contains(QStringLiteral("fsm.withdraw_ratio")));
  EXPECT_EQ(set.values().liftThreshold, 1.0);  // nothing changed
  // A partial set changes only its keys.
  const QString partial = write(
      "e.json",
      R"({"schema": "handover-studio/parameter-set", "version": 1, "parameters": {"fsm.lift_threshold": 2.5}})");
  EXPECT_EQ(set.load(partial), std::nullopt);
  EXPECT_EQ(set.values().liftThreshold, 2.5);
  EXPECT_EQ(set.values().pullThreshold, 0.6);
}

TEST(ScenarioCatalog, ListsTheShippedFilesAndComposesTheRest) {
  const app::ObjectDatabase objects = app::ObjectDatabase::load(resource("objects.json"));
  const app::ScenarioCatalog catalog(resource("scenarios"), objects);
  EXPECT_TRUE(catalog.problems().empty());
  ASSERT_EQ(catalog.shipped().size(), 4u);
  // A shipped pair is the shipped file.
  const app::ComposedScenario shipped = catalog.compose("h2r+r2h", "B");
  ASSERT_TRUE(shipped.available);
  EXPECT_EQ(shipped.origin, QStringLiteral("h2r_r2h_object_B.json"));
  // Every object in every human task composes into a valid scenario.
  for (const std::string task : {"h2r", "r2h", "h2r+r2h"}) {
    for (const app::ObjectSpec& object : objects.objects()) {
      const app::ComposedScenario c = catalog.compose(task, object.id);
      ASSERT_TRUE(c.available) << task << " " << object.id << ": " << c.reason.toStdString();
      const auto spec = app::loadScenario(c.json, c.origin, objects);
      EXPECT_EQ(spec.object.id, object.id);
      EXPECT_EQ(drivers::sim::taskKindName(spec.task), task);
      if (task == "r2h") {
        EXPECT_TRUE(spec.robots[0].startsHolding);
        EXPECT_FALSE(spec.giver.enabled);
      }
      if (task == "h2r") {
        EXPECT_FALSE(spec.receiver.enabled);
      }
    }
  }
  // A lighter object gets lighter touches (the template's ratio to the weight).
  const auto e = app::loadScenario(catalog.compose("r2h", "E").json, QStringLiteral("E"), objects);
  const auto a = app::loadScenario(catalog.compose("r2h", "A").json, QStringLiteral("A"), objects);
  ASSERT_FALSE(e.receiver.touches.empty());
  EXPECT_NEAR(e.receiver.touches[0].force.norm() / a.receiver.touches[0].force.norm(), 0.172 / 0.29,
              1e-9);
  // R2R with the bottle: the template's grasp points (on the 12 cm wide box C) lie outside it,
  // and it has no SIA5F fingertips in the database; the loader's message names the field.
  const app::ComposedScenario r2rA = catalog.compose("r2r", "A");
  EXPECT_FALSE(r2rA.available);
  EXPECT_TRUE(r2rA.reason.contains(QStringLiteral("robots[0]"))) << r2rA.reason.toStdString();
  EXPECT_TRUE(r2rA.reason.contains(QStringLiteral("composed from r2r_object_C.json")));
}

}  // namespace
}  // namespace handover::ui
