// The vision stage on the simulated world: the task publishes the poses the eye-in-hand camera
// renders from each tick, one step renders a frame from the newest poses and runs the
// VisionPipeline (docs/method.md §4), and the VisionOutput is published after the frame latency;
// the task reads the newest one each tick. Both exchanges are lock-free triple buffers.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>

#include "app/vision/camera_snapshot.hpp"
#include "app/vision/eye_in_hand.hpp"
#include "core/vision/target_image.hpp"
#include "core/vision/triple_buffer.hpp"
#include "core/vision/vision_pipeline.hpp"
#include "drivers/sim/planar.hpp"
#include "drivers/sim_camera/sim_rgbd_camera.hpp"

namespace handover::app {

// What the camera renders from (ground truth of the simulated world: a camera sees the real
// scene), published by the task at the end of every tick.
// Trivially copyable (triple buffer): planar poses as plain numbers.
struct PlanarPoseValue {
  double x = 0.0;      // m, plane x
  double y = 0.0;      // m, plane y
  double angle = 0.0;  // rad
  static PlanarPoseValue of(const drivers::sim::PlanarPose& pose) {
    return {pose.position.x(), pose.position.y(), pose.angle};
  }
  drivers::sim::PlanarPose pose() const { return {drivers::sim::Vector2(x, y), angle}; }
};

struct CameraPoses {
  std::uint64_t sequence = 0;  // increases with every publication (0: none yet)
  double time = 0.0;           // s, the simulated world's clock
  PlanarPoseValue gripper;     // the camera-carrying gripper
  PlanarPoseValue object;      // the object
  bool framesWanted = false;   // the servo runs (H2R Init/Grasp): frames are needed
};

enum class VisionMode : std::uint8_t {
  Lockstep,  // the driver of the ticks calls stepLockstep() between ticks (headless, tests)
  Thread,    // a VisionThread runs the stage at the camera rate in real time (GUI)
};

struct SimVisionOptions {
  VisionMode mode = VisionMode::Lockstep;
  double frameRate = 30.0;  // Hz
  double latency = 0.04;    // s, frame time → the output reaches the task (≤ 15 frames)
  drivers::SimCameraConfig camera = eyeInHandCameraConfig();  // must match the target images
  core::VisionPipelineConfig pipeline;
  EyeInHandMount mount;
};

// Per-frame processing time (render + pipeline), wall clock.
struct FrameTiming {
  std::uint64_t frames = 0;
  double total = 0.0;  // s
  double max = 0.0;    // s
};

class SimVisionStage {
 public:
  SimVisionStage(drivers::TexturedObject object, const core::TargetImage& target,
                 const SimVisionOptions& options);

  const SimVisionOptions& options() const { return options_; }
  const Eigen::Isometry3d& gripperFromCamera() const { return gripperFromCamera_; }

  // --- task side (the worker's tick): wait-free, no allocation ---------------------------
  void publishPoses(const CameraPoses& poses) noexcept;
  // The newest published output; frameCount 0 until the first one arrives.
  const core::VisionOutput& latestOutput() noexcept { return outputs_.readLatest(); }

  // --- vision side (one thread: the lockstep driver or the vision thread); allocates ------
  // Renders the frame seen from `poses` (stamped poses.time) and runs the pipeline. An exception
  // inside (OpenCV, Ceres) becomes an "object lost" output and is counted in failedFrames().
  core::VisionOutput processFrame(const CameraPoses& poses);
  void publishOutput(const core::VisionOutput& output) { outputs_.publish(output); }
  // The newest poses the task published (the vision side's copy).
  const CameraPoses& newestPoses() { return poses_.readLatest(); }
  // Lockstep: once the newest poses' time crosses the next frame time (k / frameRate), one
  // frame from them; then every processed output whose stamp + latency has passed is published.
  // Returns true when a frame was processed.
  bool stepLockstep();

  // Vision side: the lens is covered (or the object hidden): frames show nothing but the
  // background, so the pipeline loses the object. For tests and demonstrations.
  void setCameraCovered(bool covered) { covered_ = covered; }

  // The camera view (GUI): from now on processFrame() also publishes a CameraSnapshot, at most
  // one per `minInterval` of wall time (the copy of a 640 × 480 image is not free). Call before
  // the vision side starts; the snapshots are read by one other thread (latestSnapshot()).
  void enableSnapshots(double minInterval = 1.0 / 30.0);
  // Reader side: the newest snapshot (sequence 0: none yet), nullptr unless enabled.
  const CameraSnapshot* latestSnapshot();

  const FrameTiming& timing() const { return timing_; }
  std::uint64_t failedFrames() const { return failedFrames_; }
  const core::VisionPipeline& pipeline() const { return pipeline_; }

 private:
  SimVisionOptions options_;
  Eigen::Isometry3d gripperFromCamera_;
  drivers::SimRgbdCamera camera_;
  core::VisionPipeline pipeline_;
  drivers::RgbdFrame frame_;
  core::TripleBuffer<CameraPoses> poses_;
  core::VisionOutputBuffer outputs_;
  // Lockstep: outputs waiting for their latency to pass (oldest at pendingHead_).
  std::array<core::VisionOutput, 16> pending_{};
  std::size_t pendingHead_ = 0;
  std::size_t pendingCount_ = 0;
  std::uint64_t nextFrameIndex_ = 0;
  std::unique_ptr<core::TripleBuffer<CameraSnapshot>> snapshots_;  // 3 × 1.2 MB: on the heap
  std::chrono::steady_clock::duration snapshotInterval_{};
  std::chrono::steady_clock::time_point lastSnapshot_{};
  std::uint64_t snapshotSequence_ = 0;
  FrameTiming timing_;
  std::uint64_t failedFrames_ = 0;
  bool covered_ = false;
};

}  // namespace handover::app
