// The camera's frames of a recorded run (beside RUN.csv, in RUN.frames/: the folder format of
// drivers/camera/frame_folder.hpp, so that a folder camera replays them): the vision thread
// offers each frame it got, which is copied into one of a few slots; a thread of its own encodes
// and writes them. When every slot is still being written a frame is dropped and counted — the
// folder's sequence numbers keep the gap, which a folder camera counts on playback. Nothing
// here waits on the disk in the vision thread.
#pragma once

#include <array>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "drivers/camera/frame_folder.hpp"

namespace handover::app {

// "run.csv" → "run.frames".
std::string cameraFramesFolderFor(const std::string& csvPath);

class CameraFrameRecorder {
 public:
  // Creates the folder (std::runtime_error naming it when it cannot be written) and starts the
  // writer thread.
  explicit CameraFrameRecorder(const std::string& folder);
  ~CameraFrameRecorder();  // finish()
  // Writes what was offered, then stops the writer (later offers are dropped); idempotent.
  void finish();
  CameraFrameRecorder(const CameraFrameRecorder&) = delete;
  CameraFrameRecorder& operator=(const CameraFrameRecorder&) = delete;

  void offer(const drivers::RgbdFrame& frame);

  const std::string& folder() const { return folder_; }
  std::uint64_t written() const;
  std::uint64_t dropped() const;
  std::string error() const;  // the first write that failed ("" when none)

 private:
  void run();

  static constexpr std::size_t kSlots = 4;
  std::string folder_;
  drivers::camera::FrameFolderWriter writer_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::array<drivers::RgbdFrame, kSlots> slots_;
  std::array<bool, kSlots> full_{};
  std::size_t next_ = 0;  // the oldest full slot the writer takes next
  std::uint64_t written_ = 0, dropped_ = 0;
  std::string error_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace handover::app
