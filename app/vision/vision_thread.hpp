// The vision thread of the real-time mode (DESIGN.md "Threads"): at the camera rate (wall clock)
// it takes the newest poses the task published, renders and processes one frame
// (SimVisionStage::processFrame) and publishes the output once the frame latency has passed.
// Never touches the worker: the two only meet in the stage's triple buffers.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "app/vision/sim_vision_stage.hpp"

namespace handover::app {

class VisionThread {
 public:
  explicit VisionThread(SimVisionStage& stage) : stage_(stage) {}
  ~VisionThread() { stop(); }
  VisionThread(const VisionThread&) = delete;
  VisionThread& operator=(const VisionThread&) = delete;

  void start();  // std::logic_error when already running
  void stop();   // wakes the thread and joins it
  bool running() const { return thread_.joinable(); }

  std::uint64_t framesPublished() const;
  // Blocks until at least `count` outputs were published or `timeout` passed; true on the former.
  bool waitForFrames(std::uint64_t count, std::chrono::milliseconds timeout);

 private:
  void run();
  // Waits until `deadline` or stop(); false when stopped.
  bool waitUntil(std::chrono::steady_clock::time_point deadline);

  SimVisionStage& stage_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopRequested_ = false;
  std::uint64_t published_ = 0;
};

}  // namespace handover::app
