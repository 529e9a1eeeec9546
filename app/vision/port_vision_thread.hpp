// The vision side of a camera port (a hardware rig's RGB-D camera, or a folder of recorded
// frames): from the task's first tick on (the origin it sets), its own thread grabs every frame
// the port delivers, stamps it on the task's clock (s since that origin), runs the VisionPipeline
// (docs/method.md §4) on it while the task's servo wants frames, and publishes the output through a
// triple buffer the task's tick reads without waiting. A frame the port does not deliver is counted
// with its status and the port's message.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/vision/target_image.hpp"
#include "core/vision/triple_buffer.hpp"
#include "core/vision/vision_pipeline.hpp"
#include "drivers/ports/camera_port.hpp"

namespace handover::app {

struct PortVisionCounters {
  std::uint64_t frames = 0;     // delivered by the port
  std::uint64_t processed = 0;  // through the pipeline (while the servo wanted them)
  std::uint64_t failed = 0;     // grabs that delivered nothing
  std::uint64_t dropped = 0;    // lost before the port (RgbdCameraPort::droppedFrames)
  drivers::DeviceStatus status = drivers::DeviceStatus::Ok;  // of the last grab
  std::string lastError;                                     // of the last failed grab
};

class PortVisionThread {
 public:
  PortVisionThread(std::unique_ptr<drivers::RgbdCameraPort> camera, const core::TargetImage& target,
                   const core::VisionPipelineConfig& config);
  ~PortVisionThread();
  PortVisionThread(const PortVisionThread&) = delete;
  PortVisionThread& operator=(const PortVisionThread&) = delete;

  // Where each delivered frame goes too (stamped on the task's clock), e.g. a recorder of the
  // run's frames; called on the vision thread. Set before start().
  void setFrameSink(std::function<void(const drivers::RgbdFrame&)> sink) {
    sink_ = std::move(sink);
  }

  void start();
  void stop();  // joins (a grab in progress ends at the port's own timeout)
  // stop(), then closes the camera (the device free for the next run); counters stay.
  void stopAndReleaseCamera();

  // --- task side (the worker's tick): wait-free, no allocation ---------------------------
  const core::VisionOutput& latestOutput() noexcept { return outputs_.readLatest(); }
  // The task's clock starts (its first tick): outputs are stamped in s since then.
  void setOrigin(std::chrono::steady_clock::time_point origin) noexcept {
    originNs_.store(origin.time_since_epoch().count(), std::memory_order_release);
  }
  // The servo needs frames now (H2R Init/Grasp, R2R receiver's first grasp).
  void setFramesWanted(bool wanted) noexcept {
    framesWanted_.store(wanted, std::memory_order_relaxed);
  }

  // --- any other thread -----------------------------------------------------------------
  PortVisionCounters counters() const;

 private:
  void run();

  std::unique_ptr<drivers::RgbdCameraPort> camera_;
  std::function<void(const drivers::RgbdFrame&)> sink_;
  core::VisionPipeline pipeline_;
  std::atomic<std::chrono::steady_clock::rep> originNs_{0};  // 0: the task has not started
  core::VisionOutputBuffer outputs_;
  std::atomic<bool> framesWanted_{false};
  std::atomic<bool> running_{false};
  std::thread thread_;
  mutable std::mutex countersMutex_;
  PortVisionCounters counters_;
};

}  // namespace handover::app
