// Study files (app/study/study_file): the grid's ranges, lists and zips expanded into points in
// a documented order with each point's parameters applied, runs numbered point-major with the
// batch's seeds, shards that cover every run once, the fingerprint, and a clear message for
// every kind of bad study.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <functional>
#include <set>
#include <string>

#include "app/config/json_fields.hpp"
#include "app/config/parameter_schema.hpp"
#include "app/study/study_file.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR

namespace handover::app {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);

class StudyFile : public ::testing::Test {
 protected:
  QString write(const QString& name, const QJsonObject& object) {
    const QString path = directory_.filePath(name);
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(object).toJson());
    return path;
  }
  StudySpec load(const QJsonObject& study) {
    return loadStudy(write(QStringLiteral("study.json"), study), kResources);
  }
  // The message loadStudy throws for `study` (fails the test when it loads).
  std::string error(const QJsonObject& study) {
    try {
      load(study);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "the study loaded";
    return {};
  }
  static QJsonObject base() {
    return QJsonObject{
        {QStringLiteral("study"), QStringLiteral("unit")},
        {QStringLiteral("scenarios"), QJsonArray{QStringLiteral("h2r_r2h_object_B.json")}},
        {QStringLiteral("seeds"), 3}};
  }
  static double parameter(const StudyPoint& point, const char* key) {
    static const ParameterSchema schema =
        ParameterSchema::load(QDir(kResources).filePath(QStringLiteral("parameters.json")));
    return schema.toJson(point.parameters).value(QLatin1String(key)).toDouble();
  }

  QTemporaryDir directory_;
};

TEST_F(StudyFile, AListOfAxesWithARangeAndAZipExpandsFirstAxisSlowestPerScenario) {
  QJsonObject study = base();
  study[QStringLiteral("scenarios")] =
      QJsonArray{QStringLiteral("h2r_r2h_object_B.json"), QStringLiteral("h2r_r2h_object_A.json")};
  study[QStringLiteral("set")] = QJsonObject{{QStringLiteral("grip.max_force"), 30.0}};
  study[QStringLiteral("grid")] =
      QJsonArray{QJsonObject{{QStringLiteral("fsm.pull_threshold"),
                              QJsonObject{{QStringLiteral("from"), 0.3},
                                          {QStringLiteral("to"), 1.2},
                                          {QStringLiteral("steps"), 4}}}},
                 QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{0.4, 0.6}},
                             {QStringLiteral("fsm.withdraw_ratio"), QJsonArray{0.9, 0.95}}}};
  const StudySpec spec = load(study);
  ASSERT_EQ(spec.axes.size(), 2u);
  EXPECT_EQ(spec.axes[0].size(), 4);
  EXPECT_EQ(spec.axes[1].keys,
            (std::vector<std::string>{"fsm.share_ratio", "fsm.withdraw_ratio"}));  // zipped
  ASSERT_EQ(spec.points.size(), 2u * 4u * 2u);
  EXPECT_EQ(spec.runCount(), 16 * 3);
  // Both ends of the range exactly, the steps between.
  const double expectedPull[] = {0.3, 0.6, 0.9, 1.2};
  for (int s = 0; s < 2; ++s) {
    for (int g = 0; g < 8; ++g) {
      const StudyPoint& point = spec.points[static_cast<std::size_t>(s * 8 + g)];
      EXPECT_EQ(point.scenario, s);
      ASSERT_EQ(point.values.size(), 3u);
      EXPECT_EQ(point.values[0].first, "fsm.pull_threshold");
      EXPECT_DOUBLE_EQ(point.values[0].second, expectedPull[g / 2]);
      EXPECT_DOUBLE_EQ(point.values[1].second, g % 2 == 0 ? 0.4 : 0.6);
      EXPECT_DOUBLE_EQ(point.values[2].second, g % 2 == 0 ? 0.9 : 0.95);
      // Applied: the grid's values over "set" over the defaults.
      EXPECT_DOUBLE_EQ(parameter(point, "fsm.pull_threshold"), expectedPull[g / 2]);
      EXPECT_DOUBLE_EQ(parameter(point, "fsm.withdraw_ratio"), g % 2 == 0 ? 0.9 : 0.95);
      EXPECT_DOUBLE_EQ(parameter(point, "grip.max_force"), 30.0);
      EXPECT_DOUBLE_EQ(parameter(point, "fsm.lift_threshold"), 1.0);  // the default
    }
  }
  EXPECT_EQ(spec.points[3].values[0].second, 0.6);
  EXPECT_EQ(spec.points[7].values[0].second, 1.2);  // exactly `to`
}

TEST_F(StudyFile, AnObjectGridIsTheProductOfItsKeysInKeyOrder) {
  QJsonObject study = base();
  study[QStringLiteral("grid")] =
      QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{0.4, 0.5, 0.6}},
                  {QStringLiteral("fsm.lift_threshold"), QJsonArray{0.5, 2.0}}};
  const StudySpec spec = load(study);
  ASSERT_EQ(spec.points.size(), 6u);
  ASSERT_EQ(spec.axes.size(), 2u);
  EXPECT_EQ(spec.axes[0].keys.front(), "fsm.lift_threshold");
  EXPECT_EQ(spec.axes[1].keys.front(), "fsm.share_ratio");
  std::set<std::pair<double, double>> seen;
  for (const StudyPoint& point : spec.points) {
    seen.insert({parameter(point, "fsm.lift_threshold"), parameter(point, "fsm.share_ratio")});
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(spec.points[1].values[1].second, 0.5);
}

TEST_F(StudyFile, NoGridIsOnePointPerScenario) {
  const StudySpec spec = load(base());
  ASSERT_EQ(spec.points.size(), 1u);
  EXPECT_TRUE(spec.points[0].values.empty());
  EXPECT_EQ(spec.runCount(), 3);
}

TEST_F(StudyFile, RunsArePointMajorWithTheBatchSeedsAndTheStudyDuration) {
  QJsonObject study = base();
  study[QStringLiteral("first_seed")] = 40;
  study[QStringLiteral("duration_s")] = 7.5;
  study[QStringLiteral("grid")] =
      QJsonObject{{QStringLiteral("fsm.lift_threshold"), QJsonArray{0.5, 2.0}}};
  const StudySpec spec = load(study);
  ASSERT_EQ(spec.runCount(), 6);
  for (int r = 0; r < spec.runCount(); ++r) {
    const StudyRun run = studyRun(spec, r);
    EXPECT_EQ(run.index, r);
    EXPECT_EQ(run.point, r / 3);
    EXPECT_EQ(run.spec.seed, 40u + static_cast<unsigned>(r % 3));
    EXPECT_EQ(run.spec.duration, 7.5);
    EXPECT_EQ(run.spec.receiver.timingJitter, 0.2);  // a batch randomises the partner's timing
  }
  // Without first_seed, the scenario's own seed begins each point's seeds.
  study.remove(QStringLiteral("first_seed"));
  const StudySpec own = load(study);
  EXPECT_EQ(studyRun(own, 4).spec.seed, own.scenarios[0].spec.seed + 1);
}

TEST_F(StudyFile, ShardsHoldEveryRunExactlyOnceWhateverTheirCount) {
  for (const int runs : {1, 7, 48}) {
    for (const int count : {1, 2, 3, 7, 50}) {
      std::vector<int> holders(static_cast<std::size_t>(runs), 0);
      int sizes = 0;
      for (int index = 1; index <= count; ++index) {
        const StudyShard shard{index, count};
        int held = 0;
        for (int r = 0; r < runs; ++r) {
          if (shard.holds(r)) {
            ++holders[static_cast<std::size_t>(r)];
            ++held;
          }
        }
        EXPECT_EQ(shard.size(runs), held) << index << "/" << count << " of " << runs;
        sizes += held;
      }
      EXPECT_EQ(sizes, runs);
      for (const int h : holders) EXPECT_EQ(h, 1);
    }
  }
  EXPECT_EQ(parseStudyShard(QStringLiteral("2/8"), QStringLiteral("--shard")).index, 2);
  EXPECT_EQ(parseStudyShard(QStringLiteral("8/8"), QStringLiteral("--shard")).count, 8);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/2/3", ""}) {
    try {
      parseStudyShard(QString::fromLatin1(bad), QStringLiteral("--shard"));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr("--shard"), HasSubstr("1 ≤ I ≤ N"))) << bad;
    }
  }
}

TEST_F(StudyFile, TheFingerprintFollowsTheStudyAndTheScenariosItReads) {
  QFile::copy(QDir(kResources).filePath(QStringLiteral("scenarios/h2r_r2h_object_B.json")),
              directory_.filePath(QStringLiteral("mine.json")));
  QJsonObject study = base();
  study[QStringLiteral("scenarios")] = QJsonArray{QStringLiteral("mine.json")};  // beside it
  const QString first = load(study).fingerprint;
  EXPECT_EQ(first.size(), 64);
  EXPECT_EQ(load(study).fingerprint, first);
  study[QStringLiteral("seeds")] = 4;
  EXPECT_NE(load(study).fingerprint, first);
  study[QStringLiteral("seeds")] = 3;
  {
    QFile scenario(directory_.filePath(QStringLiteral("mine.json")));
    ASSERT_TRUE(scenario.open(QIODevice::Append));
    scenario.write("\n");
  }
  EXPECT_NE(load(study).fingerprint, first);
}

TEST_F(StudyFile, EveryKindOfBadStudyIsNamedWithWhatIsAllowed) {
  const auto with = [](const char* key, const QJsonValue& value) {
    QJsonObject study = base();
    study[QLatin1String(key)] = value;
    return study;
  };
  const auto grid = [&](const QJsonValue& value) { return with("grid", value); };
  EXPECT_THAT(error(with("seed", 3)), HasSubstr("seed"));  // a typo of a field
  EXPECT_THAT(error(with("seeds", 0)), HasSubstr("seeds"));
  EXPECT_THAT(error(with("scenarios", QJsonArray{})), HasSubstr("at least one scenario"));
  EXPECT_THAT(error(with("scenarios", QJsonArray{QStringLiteral("nowhere.json")})),
              AllOf(HasSubstr("scenarios[0]"), HasSubstr("nowhere.json")));
  EXPECT_THAT(error(with("duration_s", -1)), HasSubstr("duration_s"));
  EXPECT_THAT(error(grid(QJsonObject{{QStringLiteral("fsm.no_such"), QJsonArray{1}}})),
              AllOf(HasSubstr("unknown parameter"), HasSubstr("fsm.no_such")));
  EXPECT_THAT(error(grid(QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{0.5, 7.0}}})),
              AllOf(HasSubstr("grid point 1"), HasSubstr("fsm.share_ratio"), HasSubstr("7")));
  EXPECT_THAT(error(grid(QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{}}})),
              HasSubstr("1 to 10000 numbers"));
  EXPECT_THAT(error(grid(QJsonObject{{QStringLiteral("fsm.share_ratio"), 0.5}})),
              HasSubstr("a list of numbers or"));
  EXPECT_THAT(error(grid(QJsonObject{{QStringLiteral("fsm.share_ratio"),
                                      QJsonObject{{QStringLiteral("from"), 0.1},
                                                  {QStringLiteral("to"), 0.9},
                                                  {QStringLiteral("steps"), 2.5}}}})),
              HasSubstr("whole number"));
  EXPECT_THAT(error(grid(QJsonObject{
                  {QStringLiteral("fsm.share_ratio"),
                   QJsonObject{{QStringLiteral("from"), 0.1}, {QStringLiteral("upto"), 0.9}}}})),
              HasSubstr("upto"));
  EXPECT_THAT(error(grid(QJsonArray{QJsonObject{
                  {QStringLiteral("fsm.share_ratio"), QJsonArray{0.4, 0.5}},
                  {QStringLiteral("fsm.withdraw_ratio"), QJsonArray{0.9, 0.95, 0.99}}}})),
              AllOf(HasSubstr("zipped with fsm.share_ratio"), HasSubstr("needs 2 values")));
  EXPECT_THAT(
      error(grid(QJsonArray{QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{0.4}}},
                            QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{0.5}}}})),
      HasSubstr("more than one axis"));
  EXPECT_THAT(error(grid(QJsonArray{QJsonObject{}})), HasSubstr("at least one parameter"));
  QJsonObject both = grid(QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonArray{0.4}}});
  both[QStringLiteral("set")] = QJsonObject{{QStringLiteral("fsm.share_ratio"), 0.5}};
  EXPECT_THAT(error(both), HasSubstr("both in \"set\" and on an axis"));
  EXPECT_THAT(error(with("set", QJsonObject{{QStringLiteral("grip.max_force"), 500.0}})),
              AllOf(HasSubstr("grip.max_force"), HasSubstr("500")));
  // More runs than a study may have.
  QJsonObject huge = base();
  huge[QStringLiteral("seeds")] = 100000;
  huge[QStringLiteral("grid")] =
      QJsonObject{{QStringLiteral("fsm.share_ratio"), QJsonObject{{QStringLiteral("from"), 0.1},
                                                                  {QStringLiteral("to"), 0.9},
                                                                  {QStringLiteral("steps"), 20}}}};
  EXPECT_THAT(error(huge), HasSubstr("at most 1000000"));
  // A product that would overflow a 64-bit count is refused too (16 axes of 16 values: 2^64).
  QJsonArray many;
  const char* keys[] = {
      "fsm.share_ratio",         "fsm.withdraw_ratio",          "fsm.lift_threshold",
      "fsm.pull_threshold",      "fsm.virtual_angle_threshold", "fsm.slip_velocity_threshold",
      "fsm.regrasp_distance",    "fsm.cue_baseline_time",       "motion.cue_distance",
      "motion.cue_duration",     "motion.move_back_distance",   "motion.move_back_duration",
      "motion.regrasp_duration", "motion.present_duration",     "motion.settle_time",
      "motion.share_time"};
  for (const char* key : keys) {
    many.append(QJsonObject{{QLatin1String(key), QJsonObject{{QStringLiteral("from"), 0.06},
                                                             {QStringLiteral("to"), 0.08},
                                                             {QStringLiteral("steps"), 16}}}});
  }
  EXPECT_THAT(error(grid(many)), HasSubstr("more than 1000000 runs"));
  EXPECT_THAT(error(with("seeds", 2.5)), AllOf(HasSubstr("seeds"), HasSubstr("whole number")));
  EXPECT_THAT(error(with("first_seed", 1.5)),
              AllOf(HasSubstr("first_seed"), HasSubstr("whole number")));
}

TEST_F(StudyFile, EveryShippedStudyLoads) {
  const QDir shipped(QDir(kResources).filePath(QStringLiteral("studies")));
  const QStringList files = shipped.entryList({QStringLiteral("*.json")}, QDir::Files);
  ASSERT_FALSE(files.isEmpty());
  for (const QString& file : files) {
    const StudySpec spec = loadStudy(shipped.filePath(file), kResources);
    EXPECT_GT(spec.runCount(), 0) << file.toStdString();
    EXPECT_FALSE(spec.description.empty()) << file.toStdString();
  }
}

TEST_F(StudyFile, TheReportDescribesTheStudyAndEachPoint) {
  QJsonObject study = base();
  study[QStringLiteral("description")] = QStringLiteral("what the sweep is for");
  study[QStringLiteral("grid")] =
      QJsonObject{{QStringLiteral("fsm.lift_threshold"), QJsonArray{0.5, 2.0}}};
  const StudySpec spec = load(study);
  const QJsonObject json = studyJson(spec);
  EXPECT_EQ(json.value(QStringLiteral("name")).toString(), QStringLiteral("unit"));
  EXPECT_EQ(json.value(QStringLiteral("fingerprint")).toString(), spec.fingerprint);
  EXPECT_EQ(json.value(QStringLiteral("points")).toInt(), 2);
  EXPECT_EQ(json.value(QStringLiteral("runs")).toInt(), 6);
  EXPECT_TRUE(json.value(QStringLiteral("first_seed")).isNull());
  const QJsonObject point = studyPointJson(spec, 1);
  EXPECT_EQ(point.value(QStringLiteral("scenario")).toString(),
            QStringLiteral("h2r_r2h_object_B.json"));
  EXPECT_EQ(point.value(QStringLiteral("values"))
                .toObject()
                .value(QStringLiteral("fsm.lift_threshold"))
                .toDouble(),
            2.0);
}

}  // namespace
}  // namespace handover::app
