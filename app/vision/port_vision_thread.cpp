// The vision thread of a camera port (port_vision_thread.hpp).
#include "app/vision/port_vision_thread.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <exception>

namespace handover::app {
namespace {

constexpr int kVisionNiceness = 5;  // nice(1): lower priority than the process's other threads

}  // namespace

PortVisionThread::PortVisionThread(std::unique_ptr<drivers::RgbdCameraPort> camera,
                                   const core::TargetImage& target,
                                   const core::VisionPipelineConfig& config)
    : camera_(std::move(camera)), pipeline_(config) {
  pipeline_.setTarget(target);
}

PortVisionThread::~PortVisionThread() {
  stop();
}

void PortVisionThread::start() {
  if (thread_.joinable() || !camera_) return;
  running_.store(true);
  thread_ = std::thread([this] { run(); });
}

void PortVisionThread::stop() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
}

void PortVisionThread::stopAndReleaseCamera() {
  stop();
  camera_.reset();
}

PortVisionCounters PortVisionThread::counters() const {
  const std::lock_guard<std::mutex> lock(countersMutex_);
  return counters_;
}

void PortVisionThread::run() {
  // Below the fingertips' and the gripper's driver threads and the worker: a frame through the
  // pipeline takes tens of milliseconds of CPU, a late fingertip sample is a safe hold.
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), kVisionNiceness);
  drivers::RgbdFrame frame;
  while (running_.load()) {
    // Frames from the task's first tick on: a recorded folder plays from the run's start, a live
    // camera's frames are not queued up before the task needs them.
    const auto originNs = originNs_.load(std::memory_order_acquire);
    if (originNs == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    bool delivered = false;
    std::string grabError;
    try {
      delivered = camera_->grab(frame);
      if (!delivered) grabError = camera_->lastError();
    } catch (const std::exception& error) {  // OpenCV, an image too large to hold
      frame.status = drivers::DeviceStatus::Fault;
      grabError = error.what();
    }
    const double now =
        std::chrono::duration<double>(
            std::chrono::steady_clock::now() -
            std::chrono::steady_clock::time_point{std::chrono::steady_clock::duration(originNs)})
            .count();
    if (!delivered) {
      {
        const std::lock_guard<std::mutex> lock(countersMutex_);
        ++counters_.failed;
        counters_.status = frame.status;
        counters_.lastError = grabError;
      }
      // A port at its end or unplugged answers at once: do not spin on it.
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    std::string failure;
    bool processed = false;
    try {
      if (sink_) {
        frame.stamp = now;
        sink_(frame);
      }
      if (framesWanted_.load(std::memory_order_relaxed)) {
        core::VisionOutput output = pipeline_.processFrame(frame, now);
        output.stamp = now;  // the task's clock, when the frame was delivered
        outputs_.publish(output);
        processed = true;
      }
    } catch (const std::exception& error) {
      failure = std::string("vision pipeline: ") + error.what();
    }
    const std::uint64_t dropped = camera_->droppedFrames();
    const std::lock_guard<std::mutex> lock(countersMutex_);
    counters_.dropped = dropped;
    ++counters_.frames;
    if (processed) ++counters_.processed;
    counters_.status = drivers::DeviceStatus::Ok;
    counters_.lastError = failure;  // the newest frame's: "" once the pipeline runs again
  }
}

}  // namespace handover::app
