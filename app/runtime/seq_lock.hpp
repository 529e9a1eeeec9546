// A single-writer, many-reader sequence lock for a small trivially copyable value (the loop
// statistics): the writer never waits; a reader retries while a write is in progress. The value
// is stored as relaxed atomic words, so a torn read is detected rather than undefined.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace handover::app {

template <typename T>
class SeqLock {
  static_assert(std::is_trivially_copyable_v<T>, "seqlock values are copied bytewise");
  static constexpr std::size_t kWords =
      (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);

 public:
  SeqLock() { store(T{}); }

  // Writer side (one thread).
  void store(const T& value) noexcept {
    std::uint64_t words[kWords] = {};
    std::memcpy(words, &value, sizeof(T));
    const std::uint64_t sequence = sequence_.load(std::memory_order_relaxed);
    sequence_.store(sequence + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(words[i], std::memory_order_relaxed);
    sequence_.store(sequence + 2, std::memory_order_release);
  }

  // Reader side (any thread): one consistent value.
  T load() const noexcept {
    T value;
    while (!tryLoad(value)) {
    }
    return value;
  }
  // One attempt: false while the writer is in the middle of a store.
  bool tryLoad(T& value) const noexcept {
    std::uint64_t words[kWords];
    const std::uint64_t before = sequence_.load(std::memory_order_acquire);
    if ((before & 1) != 0) return false;
    for (std::size_t i = 0; i < kWords; ++i) words[i] = words_[i].load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (sequence_.load(std::memory_order_relaxed) != before) return false;
    std::memcpy(&value, words, sizeof(T));
    return true;
  }

 private:
  std::atomic<std::uint64_t> sequence_{0};
  std::atomic<std::uint64_t> words_[kWords];
};

}  // namespace handover::app
