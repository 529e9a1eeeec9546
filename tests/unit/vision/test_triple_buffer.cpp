// Tests of the SPSC triple buffer: newest value wins, no torn reads across threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>

#include "core/vision/triple_buffer.hpp"
#include "core/vision/vision_pipeline.hpp"

namespace {

using handover::core::TripleBuffer;

struct Sample {
  std::uint64_t sequence = 0;
  std::uint64_t payload[8] = {};
};

TEST(TripleBuffer, NewestPublishedValueWins) {
  TripleBuffer<int> buffer(-1);
  EXPECT_FALSE(buffer.update());
  EXPECT_EQ(buffer.read(), -1);
  buffer.publish(1);
  buffer.publish(2);
  buffer.publish(3);
  EXPECT_TRUE(buffer.update());
  EXPECT_EQ(buffer.read(), 3);
  EXPECT_FALSE(buffer.update());  // nothing newer: keep reading 3
  EXPECT_EQ(buffer.read(), 3);
  buffer.writeSlot() = 4;
  buffer.publish();
  EXPECT_EQ(buffer.readLatest(), 4);
  static_assert(TripleBuffer<int>::isLockFree());
}

TEST(TripleBuffer, HoldsTheVisionOutput) {
  handover::core::VisionOutputBuffer buffer;
  handover::core::VisionOutput out;
  out.errorNorm = 0.01;
  out.objectLost = false;
  out.twist[2] = 0.1;
  buffer.publish(out);
  const auto& read = buffer.readLatest();
  EXPECT_EQ(read.errorNorm, 0.01);
  EXPECT_FALSE(read.objectLost);
  EXPECT_EQ(read.twist[2], 0.1);
}

TEST(TripleBuffer, ConsumerNeverSeesTornOrOlderValues) {
  TripleBuffer<Sample> buffer;
  constexpr std::uint64_t kCount = 200000;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (std::uint64_t s = 1; s <= kCount; ++s) {
      Sample& slot = buffer.writeSlot();
      slot.sequence = s;
      for (auto& p : slot.payload) p = s * 2654435761u;
      buffer.publish();
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t last = 0;
  std::uint64_t reads = 0;
  bool consistent = true;
  bool monotonic = true;
  while (true) {
    const bool finished = done.load(std::memory_order_acquire);
    if (buffer.update()) {
      const Sample& s = buffer.read();
      for (auto p : s.payload) consistent = consistent && p == s.sequence * 2654435761u;
      monotonic = monotonic && s.sequence > last;
      last = s.sequence;
      ++reads;
    }
    if (finished && !buffer.update()) break;
  }
  producer.join();
  buffer.update();
  EXPECT_TRUE(consistent);
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(std::max(last, buffer.read().sequence), kCount);  // the last value arrives
  EXPECT_GT(reads, 0u);
}

}  // namespace
