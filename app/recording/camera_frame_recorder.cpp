// Recording the camera's frames beside a run (camera_frame_recorder.hpp).
#include "app/recording/camera_frame_recorder.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <exception>

namespace handover::app {

std::string cameraFramesFolderFor(const std::string& csvPath) {
  const std::string suffix = ".csv";
  const bool csv = csvPath.size() > suffix.size() &&
                   csvPath.compare(csvPath.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (csv ? csvPath.substr(0, csvPath.size() - suffix.size()) : csvPath) + ".frames";
}

CameraFrameRecorder::CameraFrameRecorder(const std::string& folder)
    : folder_(folder), writer_(folder) {
  thread_ = std::thread([this] { run(); });
}

CameraFrameRecorder::~CameraFrameRecorder() {
  finish();
}

void CameraFrameRecorder::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void CameraFrameRecorder::offer(const drivers::RgbdFrame& frame) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    // The free slot after the full ones (they are written oldest first).
    std::size_t slot = kSlots;
    for (std::size_t k = 0; k < kSlots; ++k) {
      const std::size_t candidate = (next_ + k) % kSlots;
      if (!full_[candidate]) {
        slot = candidate;
        break;
      }
    }
    if (slot == kSlots || !error_.empty() || stopping_) {
      ++dropped_;
      return;
    }
    slots_[slot] = frame;  // the copy; reuses the slot's images once they have the size
    full_[slot] = true;
  }
  wake_.notify_one();
}

void CameraFrameRecorder::run() {
  // The lowest of the run's threads: encoding PNGs must not delay a sample or a frame.
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopping_ || full_[next_]; });
    if (!full_[next_]) {
      if (stopping_) return;
      continue;
    }
    const std::size_t slot = next_;
    lock.unlock();
    std::string failure;
    try {
      writer_.append(slots_[slot]);  // the slot stays full (not overwritten) while it is written
    } catch (const std::exception& error) {
      failure = error.what();
    }
    lock.lock();
    full_[slot] = false;
    next_ = (slot + 1) % kSlots;
    if (failure.empty()) {
      ++written_;
    } else if (error_.empty()) {
      error_ = failure;
    }
  }
}

std::uint64_t CameraFrameRecorder::written() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

std::uint64_t CameraFrameRecorder::dropped() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::string CameraFrameRecorder::error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

}  // namespace handover::app
