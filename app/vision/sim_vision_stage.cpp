// SimVisionStage: render (SimRgbdCamera) + VisionPipeline per frame, lockstep frame clock and
// latency queue, triple-buffer exchanges with the task.
#include "app/vision/sim_vision_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handover::app {

SimVisionStage::SimVisionStage(drivers::TexturedObject object, const core::TargetImage& target,
                               const SimVisionOptions& options)
    : options_(options),
      gripperFromCamera_(app::gripperFromCamera(options.mount)),
      camera_(std::move(object), options.camera),
      pipeline_(options.pipeline) {
  if (!(options_.frameRate > 0.0 && options_.frameRate <= 500.0)) {
    throw std::invalid_argument("vision: frame rate " + std::to_string(options_.frameRate) +
                                " Hz out of range; allowed (0, 500]");
  }
  const double maxLatency = (pending_.size() - 1) / options_.frameRate;
  if (!(options_.latency >= 0.0 && options_.latency <= maxLatency)) {
    throw std::invalid_argument("vision: latency " + std::to_string(options_.latency) +
                                " s out of range; allowed [0, " + std::to_string(maxLatency) +
                                "] at " + std::to_string(options_.frameRate) + " Hz");
  }
  pipeline_.setTarget(target);
}

void SimVisionStage::publishPoses(const CameraPoses& poses) noexcept {
  poses_.publish(poses);
}

core::VisionOutput SimVisionStage::processFrame(const CameraPoses& poses) {
  const auto start = std::chrono::steady_clock::now();
  core::VisionOutput out;
  try {
    if (covered_) {
      const drivers::SimCameraConfig& c = camera_.config();
      frame_.color.resize(c.height, c.width, c.background);
      frame_.depth.resize(c.height, c.width, 0.0f);
      frame_.intrinsics = camera_.intrinsics();
    } else {
      camera_.render(
          cameraFromObject(poses.gripper.pose(), poses.object.pose(), gripperFromCamera_), frame_);
    }
    frame_.stamp = poses.time;
    ++frame_.sequence;
    out = pipeline_.processFrame(frame_, poses.time);
    if (snapshots_ != nullptr && start - lastSnapshot_ >= snapshotInterval_) {
      lastSnapshot_ = start;
      CameraSnapshot& snapshot = snapshots_->writeSlot();
      fillCameraSnapshot(frame_.color, frame_.intrinsics, pipeline_, poses.time, snapshot);
      snapshot.sequence = ++snapshotSequence_;
      snapshots_->publish();
    }
  } catch (const std::exception&) {
    // A failing frame (OpenCV, Ceres) is a lost object: the safe command, never a guess.
    out = pipeline_.output();
    out.stamp = poses.time;
    out.state = core::VisionState::ObjectLost;
    out.twist = {};
    out.graspReached = false;
    out.objectLost = true;
    ++failedFrames_;
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++timing_.frames;
  timing_.total += elapsed;
  timing_.max = std::max(timing_.max, elapsed);
  return out;
}

void SimVisionStage::enableSnapshots(double minInterval) {
  snapshotInterval_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(std::max(0.0, minInterval)));
  if (snapshots_ == nullptr) snapshots_ = std::make_unique<core::TripleBuffer<CameraSnapshot>>();
}

const CameraSnapshot* SimVisionStage::latestSnapshot() {
  if (snapshots_ == nullptr) return nullptr;
  return &snapshots_->readLatest();
}

bool SimVisionStage::stepLockstep() {
  const CameraPoses& poses = poses_.readLatest();
  if (poses.sequence == 0) return false;
  bool processed = false;
  const double period = 1.0 / options_.frameRate;
  if (poses.time + 1e-9 >= static_cast<double>(nextFrameIndex_) * period) {
    // The next frame on the camera's grid k·T (skipping the grid points already passed).
    nextFrameIndex_ = static_cast<std::uint64_t>(std::floor(poses.time / period + 1e-9)) + 1;
    if (poses.framesWanted) {
      const core::VisionOutput out = processFrame(poses);
      if (pendingCount_ == pending_.size()) {  // cannot happen with the latency bound; drop oldest
        pendingHead_ = (pendingHead_ + 1) % pending_.size();
        --pendingCount_;
      }
      pending_[(pendingHead_ + pendingCount_) % pending_.size()] = out;
      ++pendingCount_;
      processed = true;
    }
  }
  while (pendingCount_ > 0 &&
         pending_[pendingHead_].stamp + options_.latency <= poses.time + 1e-9) {
    outputs_.publish(pending_[pendingHead_]);
    pendingHead_ = (pendingHead_ + 1) % pending_.size();
    --pendingCount_;
  }
  return processed;
}

}  // namespace handover::app
