// A lock-free single-producer/single-consumer triple buffer: the producer publishes the newest
// value, the consumer reads the newest one; fixed size, wait-free, no allocation after
// construction. T must be trivially copyable. The one triple buffer of the project: vision
// outputs and camera poses (vision thread ↔ worker tick), parameter snapshots (GUI → worker).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace handover::core {

template <typename T>
class TripleBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "TripleBuffer<T>: T must be trivially copyable");

 public:
  TripleBuffer() = default;
  explicit TripleBuffer(const T& initial) { slots_.fill(initial); }
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // Producer only: the slot to fill, then publish().
  T& writeSlot() { return slots_[back_]; }
  void publish() {
    // Swap the back slot into the middle and mark it fresh; the old middle becomes the back.
    const std::uint8_t old =
        middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = old & kIndexMask;
  }
  void publish(const T& value) {
    writeSlot() = value;
    publish();
  }

  // Consumer only: takes the newest published value if there is one (returns true), then
  // read() returns it until the next update().
  bool update() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndexMask;
    return true;
  }
  const T& read() const { return slots_[front_]; }
  // update() then read(): the newest value available.
  const T& readLatest() {
    update();
    return read();
  }

  static constexpr bool isLockFree() { return std::atomic<std::uint8_t>::is_always_lock_free; }

 private:
  static constexpr std::uint8_t kFresh = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;

  std::array<T, 3> slots_{};
  alignas(64) std::atomic<std::uint8_t> middle_{1};  // index | kFresh
  alignas(64) std::uint8_t back_ = 0;                // producer's
  alignas(64) std::uint8_t front_ = 2;               // consumer's
};

}  // namespace handover::core
