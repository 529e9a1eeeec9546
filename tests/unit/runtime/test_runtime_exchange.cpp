// The lock-free pieces under the worker: the duration histogram's buckets and quantiles, the
// triple buffer (newest value, never torn) and the sequence lock of the statistics.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>

#include "app/runtime/loop_statistics.hpp"
#include "app/runtime/seq_lock.hpp"
#include "core/vision/triple_buffer.hpp"

namespace handover::app {
namespace {

TEST(DurationHistogram, BucketsAreContiguousAndBoundTheirValues) {
  std::int64_t previousUpper = 0;
  for (int bucket = 0; bucket < DurationHistogram::kBucketCount - 1; ++bucket) {
    const std::int64_t upper = DurationHistogram::bucketUpperBound(bucket);
    ASSERT_GT(upper, previousUpper);
    ASSERT_EQ(DurationHistogram::bucketOf(previousUpper), bucket) << bucket;
    ASSERT_EQ(DurationHistogram::bucketOf(upper - 1), bucket) << bucket;
    previousUpper = upper;
  }
  EXPECT_EQ(DurationHistogram::bucketOf(std::int64_t{1} << 50),
            DurationHistogram::kBucketCount - 1);
  EXPECT_EQ(DurationHistogram::bucketOf(-5), 0);
}

TEST(DurationHistogram, QuantilesAreWithinTwoPercent) {
  DurationHistogram histogram;
  for (std::int64_t value = 1; value <= 100000; ++value)
    histogram.record(value * 20);  // 20 ns…2 ms
  const double p99 = static_cast<double>(histogram.quantile(0.99));
  EXPECT_NEAR(p99, 0.99 * 2e6, 0.02 * 2e6);
  const double p50 = static_cast<double>(histogram.quantile(0.5));
  EXPECT_NEAR(p50, 1e6, 0.02 * 1e6);
  EXPECT_EQ(DurationHistogram().quantile(0.99), 0);
}

TEST(DurationAccumulator, SummarisesMinMeanMaxAndP99InSeconds) {
  DurationAccumulator accumulator;
  for (int i = 0; i < 99; ++i) accumulator.record(2'000'000);
  accumulator.record(20'000'000);
  const DurationSummary summary = accumulator.summary();
  EXPECT_EQ(summary.count, 100u);
  EXPECT_DOUBLE_EQ(summary.min, 0.002);
  EXPECT_DOUBLE_EQ(summary.max, 0.02);
  EXPECT_NEAR(summary.mean, 0.00218, 1e-9);
  EXPECT_NEAR(summary.p99, 0.002, 0.002 * 0.02);
  accumulator.reset();
  EXPECT_EQ(accumulator.summary().count, 0u);
}

struct Block {
  std::uint64_t words[24];
};

TEST(TripleBuffer, ReaderGetsTheNewestWholeValue) {
  core::TripleBuffer<Block> buffer;
  EXPECT_FALSE(buffer.update());
  Block block{};
  for (auto& word : block.words) word = 3;
  buffer.publish(block);
  for (auto& word : block.words) word = 4;
  buffer.publish(block);
  ASSERT_TRUE(buffer.update());
  EXPECT_EQ(buffer.read().words[23], 4u);
  EXPECT_FALSE(buffer.update());

  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t value = 5; value < 200000; ++value) {
      Block& slot = buffer.writeSlot();
      for (auto& word : slot.words) word = value;
      buffer.publish();
    }
    done.store(true);
  });
  std::uint64_t last = 4;
  std::uint64_t torn = 0;
  std::uint64_t regressions = 0;
  while (true) {
    const bool writerDone = done.load();
    if (!buffer.update()) {
      if (writerDone) break;
      continue;
    }
    const Block& value = buffer.read();
    for (auto word : value.words) torn += word != value.words[0] ? 1 : 0;
    regressions += value.words[0] <= last ? 1 : 0;
    last = value.words[0];
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(regressions, 0u);
  EXPECT_EQ(last, 199999u);
}

TEST(SeqLock, ReadersNeverSeeAHalfWrittenValue) {
  SeqLock<Block> lock;
  EXPECT_EQ(lock.load().words[0], 0u);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    Block block{};
    for (std::uint64_t value = 1; value < 100000; ++value) {
      for (auto& word : block.words) word = value;
      lock.store(block);
    }
    done.store(true);
  });
  std::uint64_t torn = 0;
  std::uint64_t reads = 0;
  while (!done.load()) {
    const Block block = lock.load();
    for (auto word : block.words) torn += word != block.words[0] ? 1 : 0;
    ++reads;
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_GT(reads, 0u);
  EXPECT_EQ(lock.load().words[0], 99999u);
}

}  // namespace
}  // namespace handover::app
