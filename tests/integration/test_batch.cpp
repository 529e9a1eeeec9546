// A reduced seed batch of every shipped H2R → R2H scenario through the headless command (the
// 50-seed figures of the notes come from the same command in release): partner timing and noise
// randomised per seed, and over all runs zero drops, zero premature releases, every handover a
// success, and the docs/method.md §8 metrics within the orders of magnitude of docs/method.md §7.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cstdio>
#include <sstream>
#include <string>

#include "app/headless/headless_runner.hpp"
#include "build_paths.hpp"  // HANDOVER_RESOURCE_DIR, HANDOVER_TARGET_DIR

namespace handover::app {
namespace {

const QString kResources = QString::fromUtf8(HANDOVER_RESOURCE_DIR);
constexpr int kSeeds = 2;  // per scenario; seeds 101 and 102 (not the shipped seed 1)
// The shipped files run 60 s; both handovers are over by ≈ 26 s (the R2H release ≈ 25.5 s,
// jittered by a fraction of a second per seed) and nothing that is scored happens after the
// receiver holds the object. 32 s keeps every phase's success and metrics and halves the
// simulated time.
constexpr double kDuration = 32.0;

// A copy of a shipped scenario cut to kDuration seconds, in `dir`.
QString cutScenario(const QTemporaryDir& dir, const char* name) {
  QFile in(QDir(kResources).filePath(QStringLiteral("scenarios/") + QString::fromLatin1(name)));
  EXPECT_TRUE(in.open(QIODevice::ReadOnly)) << name;
  QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
  EXPECT_GT(root[QStringLiteral("duration")].toDouble(), kDuration) << name;
  root[QStringLiteral("duration")] = kDuration;
  const QString path = dir.filePath(QString::fromLatin1(name));
  QFile out(path);
  EXPECT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(QJsonDocument(root).toJson());
  return path;
}

class SeedBatch : public ::testing::TestWithParam<const char*> {};

TEST_P(SeedBatch, NoDropsNoPrematureReleasesAndEveryHandoverSucceeds) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString report = dir.filePath(QStringLiteral("batch.json"));
  const QString scenario = cutScenario(dir, GetParam());
  std::ostringstream out;
  std::ostringstream err;
  const int status =
      runHeadless({QStringLiteral("--headless"), QStringLiteral("--scenario"), scenario,
                   QStringLiteral("--seeds"), QString::number(kSeeds), QStringLiteral("--seed"),
                   QStringLiteral("101"), QStringLiteral("--jobs"), QStringLiteral("2"),
                   QStringLiteral("--report"), report, QStringLiteral("--fail-on-failure")},
                  kResources, out, err);
  EXPECT_EQ(status, 0) << out.str() << err.str();
  QFile file(report);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
  const QJsonArray runs = json[QStringLiteral("runs")].toArray();
  ASSERT_EQ(runs.size(), kSeeds);
  EXPECT_EQ(json[QStringLiteral("scenario")].toObject()[QStringLiteral("duration_s")].toDouble(),
            kDuration);
  for (const QJsonValue& run : runs) {
    const QJsonObject r = run.toObject();
    const QJsonObject m = r[QStringLiteral("metrics")].toObject();
    SCOPED_TRACE("seed " + std::to_string(r[QStringLiteral("seed")].toInt()));
    EXPECT_TRUE(r[QStringLiteral("success")].toBool());
    EXPECT_TRUE(r[QStringLiteral("failure")].isNull())
        << r[QStringLiteral("failure")].toString().toStdString();
    EXPECT_EQ(m[QStringLiteral("h2r.premature_releases")].toDouble(), 0.0);
    EXPECT_EQ(m[QStringLiteral("r2h.premature_releases")].toDouble(), 0.0);
    // docs/method.md §7: passing (the robot's cue to the giver's full release) and the R2H release
    // after the pull both take a fraction of a second — 0.2 to 0.8 s here.
    EXPECT_GT(m[QStringLiteral("h2r.release_latency_s")].toDouble(), 0.2);
    EXPECT_LT(m[QStringLiteral("h2r.release_latency_s")].toDouble(), 0.8);
    EXPECT_GT(m[QStringLiteral("r2h.release_latency_s")].toDouble(), 0.2);
    EXPECT_LT(m[QStringLiteral("r2h.release_latency_s")].toDouble(), 0.8);
    // The giver of R2H lets go only when the partner carries (almost) the whole weight.
    EXPECT_GE(m[QStringLiteral("r2h.support_at_release")].toDouble(), 0.9);
  }
  const QJsonObject summary = json[QStringLiteral("summary")].toObject();
  EXPECT_TRUE(summary[QStringLiteral("failures")].toObject().isEmpty());
  std::printf("%s: %s\n", GetParam(),
              QJsonDocument(summary[QStringLiteral("metrics")]
                                .toObject()[QStringLiteral("r2h.release_latency_s")]
                                .toObject())
                  .toJson(QJsonDocument::Compact)
                  .constData());
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, SeedBatch,
                         ::testing::Values("h2r_r2h_object_A.json", "h2r_r2h_object_B.json",
                                           "h2r_r2h_object_C.json"));

}  // namespace
}  // namespace handover::app
