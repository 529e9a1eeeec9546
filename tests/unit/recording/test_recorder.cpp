// The threaded Recorder under a producer that pushes 10 s of 500 Hz telemetry as fast as it can:
// nothing lost with a big enough ring; with a tiny one the losses are counted and reported.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <thread>

#include "app/recording/recorder.hpp"
#include "app/recording/recording_reader.hpp"
#include "recording_test_support.hpp"

namespace handover::app {
namespace {

using testing::testMetadata;

constexpr int kRows = 5000;  // 500 Hz × 10 s

TelemetryRecord tickRecord(int i) {
  TelemetryRecord record;
  record.tick = static_cast<std::uint64_t>(i);
  record.time = i * 0.002;
  record.robots[0].gripForce = 0.001 * i;
  return record;
}

RuntimeEvent transitionAt(int i) {
  RuntimeEvent event;
  event.kind = RuntimeEvent::Kind::Transition;
  event.time = i * 0.002;
  event.transition.machine = "R2H";
  event.transition.from = "Wait";
  event.transition.to = "Sharing";
  event.transition.guard = "Eq. 14";
  return event;
}

TEST(Recorder, BigEnoughRingLosesNothingUnderAFullSpeedProducer) {
  QTemporaryDir dir;
  const QString csv = dir.filePath("run.csv");
  RecorderOptions options;
  options.recordCapacity = 8192;
  Recorder recorder(csv, testMetadata(1), options);
  recorder.start();
  std::thread producer([&] {
    for (int i = 0; i < kRows; ++i) {
      EXPECT_TRUE(recorder.pushRecord(tickRecord(i)));
      if (i % 1000 == 0) {
        EXPECT_TRUE(Recorder::eventSink(&recorder, transitionAt(i)));
      }
    }
  });
  producer.join();
  recorder.stop(true);
  EXPECT_EQ(recorder.droppedRows(), 0u);

  const Recording recording = readRecording(csv);
  ASSERT_EQ(recording.records.size(), static_cast<std::size_t>(kRows));
  for (int i = 0; i < kRows; ++i) {
    ASSERT_EQ(recording.records[i].tick, static_cast<std::uint64_t>(i));
    ASSERT_EQ(recording.records[i].robots[0].gripForce, 0.001 * i);
  }
  EXPECT_EQ(recording.events().size(), 5u);
  EXPECT_EQ(recording.sidecar.summary.droppedRows, 0u);
  EXPECT_EQ(recording.sidecar.summary.droppedEvents, 0u);
  EXPECT_TRUE(recording.sidecar.summary.complete);
  EXPECT_TRUE(recording.sidecar.summary.endedNormally);
  EXPECT_TRUE(recording.warnings.empty());
}

TEST(Recorder, TinyRingCountsAndReportsWhatItDropped) {
  QTemporaryDir dir;
  const QString csv = dir.filePath("run.csv");
  RecorderOptions options;
  options.recordCapacity = 16;
  options.eventCapacity = 2;
  Recorder recorder(csv, testMetadata(1), options);
  // The producer runs before the recorder thread drains anything (a stalled disk): exactly the
  // ring's capacity is kept, every later push fails without blocking and is counted.
  int accepted = 0;
  for (int i = 0; i < kRows; ++i) accepted += recorder.pushRecord(tickRecord(i)) ? 1 : 0;
  for (int i = 0; i < 5; ++i) recorder.pushEvent(transitionAt(i));
  EXPECT_EQ(accepted, 16);
  EXPECT_EQ(recorder.droppedRows(), static_cast<std::uint64_t>(kRows - 16));
  EXPECT_EQ(recorder.droppedEvents(), 3u);
  recorder.start();
  // Now concurrently with the recorder thread: whatever is not written is counted.
  std::thread producer([&] {
    for (int i = kRows; i < 2 * kRows; ++i) recorder.pushRecord(tickRecord(i));
  });
  producer.join();
  recorder.stop(true);

  const Recording recording = readRecording(csv);
  const std::uint64_t dropped = recording.sidecar.summary.droppedRows;
  EXPECT_EQ(dropped, recorder.droppedRows());
  EXPECT_GE(dropped, static_cast<std::uint64_t>(kRows - 16));
  EXPECT_EQ(recording.records.size() + dropped, static_cast<std::uint64_t>(2 * kRows));
  EXPECT_EQ(recording.sidecar.summary.rowsWritten, recording.records.size());
  EXPECT_EQ(recording.sidecar.summary.droppedEvents, 3u);
  EXPECT_EQ(recording.events().size(), 2u);
  // Rows kept are in order.
  for (std::size_t i = 1; i < recording.records.size(); ++i) {
    ASSERT_LT(recording.records[i - 1].tick, recording.records[i].tick);
  }
  bool warned = false;
  for (const std::string& w : recording.warnings) warned |= w.find("dropped") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Recorder, DestroyedWithoutStopFinishesTheFilesAsAnAbnormalEnd) {
  QTemporaryDir dir;
  const QString csv = dir.filePath("run.csv");
  {
    Recorder recorder(csv, testMetadata(1));
    recorder.start();
    for (int i = 0; i < 100; ++i) recorder.pushRecord(tickRecord(i));
  }
  const Recording recording = readRecording(csv);
  EXPECT_EQ(recording.records.size(), 100u);
  EXPECT_TRUE(recording.sidecar.summary.complete);
  EXPECT_FALSE(recording.sidecar.summary.endedNormally);
}

}  // namespace
}  // namespace handover::app
