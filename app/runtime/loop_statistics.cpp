// The duration histogram's bucket arithmetic and the accumulators' summaries.
#include "app/runtime/loop_statistics.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace handover::app {

int DurationHistogram::bucketOf(std::int64_t nanoseconds) noexcept {
  if (nanoseconds < 2 * kSubBuckets) return nanoseconds < 0 ? 0 : static_cast<int>(nanoseconds);
  const auto value = static_cast<std::uint64_t>(nanoseconds);
  const int exponent = 63 - std::countl_zero(value);  // ≥ kSubBits + 1
  if (exponent > kMaxExponent) return kBucketCount - 1;
  const int shift = exponent - kSubBits;
  const int mantissa = static_cast<int>(value >> shift) - kSubBuckets;  // 0 … kSubBuckets − 1
  return 2 * kSubBuckets + (exponent - kSubBits - 1) * kSubBuckets + mantissa;
}

std::int64_t DurationHistogram::bucketUpperBound(int bucket) noexcept {
  if (bucket < 2 * kSubBuckets) return bucket + 1;
  const int octave = (bucket - 2 * kSubBuckets) / kSubBuckets;
  const int mantissa = (bucket - 2 * kSubBuckets) % kSubBuckets + kSubBuckets;
  const int shift = octave + 1;
  return (static_cast<std::int64_t>(mantissa) + 1) << shift;
}

void DurationHistogram::reset() noexcept {
  buckets_.fill(0);
  count_ = 0;
}

void DurationHistogram::record(std::int64_t nanoseconds) noexcept {
  ++buckets_[static_cast<std::size_t>(bucketOf(nanoseconds))];
  ++count_;
}

std::int64_t DurationHistogram::quantile(double q) const noexcept {
  if (count_ == 0) return 0;
  const auto wanted = static_cast<std::uint64_t>(
      std::max(1.0, std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_))));
  std::uint64_t cumulative = 0;
  for (int bucket = 0; bucket < kBucketCount; ++bucket) {
    cumulative += buckets_[static_cast<std::size_t>(bucket)];
    if (cumulative >= wanted) return bucketUpperBound(bucket);
  }
  return bucketUpperBound(kBucketCount - 1);
}

void DurationAccumulator::reset() noexcept {
  histogram_.reset();
  min_ = 0;
  max_ = 0;
  sum_ = 0.0L;
}

void DurationAccumulator::record(std::int64_t nanoseconds) noexcept {
  if (histogram_.count() == 0) {
    min_ = nanoseconds;
    max_ = nanoseconds;
  } else {
    min_ = std::min(min_, nanoseconds);
    max_ = std::max(max_, nanoseconds);
  }
  sum_ += static_cast<long double>(nanoseconds);
  histogram_.record(nanoseconds);
}

DurationSummary DurationAccumulator::summary() const noexcept {
  DurationSummary summary;
  summary.count = histogram_.count();
  if (summary.count == 0) return summary;
  summary.min = static_cast<double>(min_) * 1e-9;
  summary.max = static_cast<double>(max_) * 1e-9;
  summary.mean = static_cast<double>(sum_ / static_cast<long double>(summary.count)) * 1e-9;
  // The bucket bound, but never beyond what was observed.
  summary.p99 = static_cast<double>(std::min(histogram_.quantile(0.99), max_)) * 1e-9;
  return summary;
}

}  // namespace handover::app
