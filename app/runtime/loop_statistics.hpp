// The worker loop's health: a fixed-size log-linear histogram of durations (p99 without
// allocating in the loop), running min/mean/max per quantity, and the summary the worker
// publishes (period, execution time, overruns, deadline-miss streaks, stalls, ring drops).
#pragma once

#include <array>
#include <cstdint>

namespace handover::app {

// Durations in nanoseconds, 64 sub-buckets per power of two above 128 ns: a quantile is within
// 1.6 % of the true value. Values above ~18 min land in the last bucket.
class DurationHistogram {
 public:
  static constexpr int kSubBits = 6;
  static constexpr int kSubBuckets = 1 << kSubBits;
  static constexpr int kMaxExponent = 40;
  static constexpr int kBucketCount = 2 * kSubBuckets + (kMaxExponent - kSubBits) * kSubBuckets;

  void reset() noexcept;
  void record(std::int64_t nanoseconds) noexcept;
  std::uint64_t count() const noexcept { return count_; }
  // The smallest bucket bound below which a fraction q of the values lie (ns); 0 when empty.
  std::int64_t quantile(double q) const noexcept;

  static int bucketOf(std::int64_t nanoseconds) noexcept;
  static std::int64_t bucketUpperBound(int bucket) noexcept;  // exclusive

 private:
  std::array<std::uint64_t, kBucketCount> buckets_{};
  std::uint64_t count_ = 0;
};

struct DurationSummary {  // seconds
  double min = 0.0;
  double mean = 0.0;
  double max = 0.0;
  double p99 = 0.0;
  std::uint64_t count = 0;
};

struct LoopStatistics {
  bool lockstep = false;
  double nominalPeriod = 0.0;  // s
  std::uint64_t ticks = 0;     // ticks run since the loop started
  DurationSummary period;      // between consecutive tick starts (wall clock, also in lockstep)
  DurationSummary execution;   // one tick: adopt, commands, task.tick(), publish
  std::uint64_t overruns = 0;  // ticks that started after their deadline
  std::uint64_t skippedPeriods = 0;  // releases left out to get back on the grid after a long tick
  int deadlineMissStreak = 0;        // current
  int longestMissStreak = 0;
  std::uint64_t missStreakTrips = 0;   // times the streak reached WorkerOptions::deadlineMissLimit
  std::uint64_t stalls = 0;            // ticks longer than WorkerOptions::stallPeriods periods
  double longestTick = 0.0;            // s
  std::uint32_t parameterVersion = 0;  // the snapshot the loop runs with
  std::uint64_t telemetryDropped = 0;  // records a full ring refused (all consumers)
  std::uint64_t eventsDropped = 0;     // events a full ring refused (all consumers)
};

// Running min/mean/max and histogram of one duration; summary() costs a pass over the buckets.
class DurationAccumulator {
 public:
  void reset() noexcept;
  void record(std::int64_t nanoseconds) noexcept;
  DurationSummary summary() const noexcept;

 private:
  DurationHistogram histogram_;
  std::int64_t min_ = 0;
  std::int64_t max_ = 0;
  long double sum_ = 0.0L;
};

}  // namespace handover::app
