// A lock-free single-writer / single-reader triple buffer: the writer publishes whole values
// (parameter snapshots, the newest visual features) and the reader takes the newest one without
// either side ever waiting or seeing a half-written value.
#pragma once

#include <atomic>
#include <cstdint>
#include <type_traits>

namespace handover::app {

template <typename T>
class TripleBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "triple-buffered values are copied bytewise");

 public:
  // Writer side: fill writeBuffer(), then publish() it (it becomes the newest value).
  T& writeBuffer() noexcept { return slots_[back_].value; }
  void publish() noexcept {
    back_ = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) &
            kIndex;
  }
  void publish(const T& value) noexcept {
    writeBuffer() = value;
    publish();
  }

  // Reader side: true (and readBuffer() now the newest value) when something was published since
  // the last update().
  bool update() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    return true;
  }
  const T& readBuffer() const noexcept { return slots_[front_].value; }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  struct alignas(64) Slot {
    T value{};
  };
  Slot slots_[3];
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  alignas(64) std::uint8_t back_ = 0;   // the writer's
  alignas(64) std::uint8_t front_ = 2;  // the reader's
};

}  // namespace handover::app
