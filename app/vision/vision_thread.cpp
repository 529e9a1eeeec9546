// VisionThread: the camera-rate loop of the real-time mode.
#include "app/vision/vision_thread.hpp"

#include <stdexcept>

namespace handover::app {

void VisionThread::start() {
  if (thread_.joinable()) throw std::logic_error("VisionThread::start: already running");
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopRequested_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void VisionThread::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopRequested_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t VisionThread::framesPublished() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return published_;
}

bool VisionThread::waitForFrames(std::uint64_t count, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return wake_.wait_for(lock, timeout, [&] { return published_ >= count; });
}

bool VisionThread::waitUntil(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  return !wake_.wait_until(lock, deadline, [&] { return stopRequested_; });
}

void VisionThread::run() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / stage_.options().frameRate));
  const auto latency = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(stage_.options().latency));
  const Clock::time_point origin = Clock::now();
  std::uint64_t frame = 0;
  std::uint64_t lastSequence = 0;
  while (true) {
    const Clock::time_point frameTime = origin + static_cast<Clock::rep>(frame) * period;
    if (!waitUntil(frameTime)) return;
    // Behind (a slow frame): continue on the newest grid point instead of catching up.
    frame = static_cast<std::uint64_t>((Clock::now() - origin) / period) + 1;
    const CameraPoses poses = stage_.newestPoses();
    if (poses.sequence == 0 || poses.sequence == lastSequence || !poses.framesWanted) continue;
    lastSequence = poses.sequence;  // the task's clock advanced: a new frame of the scene
    const core::VisionOutput output = stage_.processFrame(poses);
    if (!waitUntil(frameTime + latency)) return;
    stage_.publishOutput(output);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ++published_;
    }
    wake_.notify_all();
  }
}

}  // namespace handover::app
