// The vision thread of a camera port (port_vision_thread.hpp).
#include "vision/port_vision_thread.hpp"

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
  if (thread_.joinable()) return;
  running_.store(true);
  thread_ = std::thread([this] { run(); });
}

void PortVisionThread::stop() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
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
    const bool delivered = camera_->grab(frame);
    const std::chrono::steady_clock::time_point origin{
        std::chrono::steady_clock::duration(originNs)};
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count();
    if (!delivered) {
      {
        const std::lock_guard<std::mutex> lock(countersMutex_);
        ++counters_.failed;
        counters_.status = frame.status;
        counters_.lastError = camera_->lastError();
      }
      // A port at its end or unplugged answers at once: do not spin on it.
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (sink_) {
      frame.stamp = now;
      sink_(frame);
    }
    bool processed = false;
    if (framesWanted_.load(std::memory_order_relaxed)) {
      try {
        core::VisionOutput output = pipeline_.processFrame(frame, now);
        output.stamp = now;  // the task's clock, when the frame was delivered
        outputs_.publish(output);
        processed = true;
      } catch (const std::exception& error) {
        const std::lock_guard<std::mutex> lock(countersMutex_);
        counters_.lastError = std::string("vision pipeline: ") + error.what();
      }
    }
    const std::lock_guard<std::mutex> lock(countersMutex_);
    ++counters_.frames;
    if (processed) ++counters_.processed;
    counters_.status = drivers::DeviceStatus::Ok;
  }
}

}  // namespace handover::app
