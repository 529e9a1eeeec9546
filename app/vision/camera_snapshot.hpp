// What the camera view of the GUI shows of one processed frame: the colour image, the features
// the servo tracks, where Eq. 5 wants them (s*(t) projected) and the points Eq. 7 removed at the
// last matching. Fixed size and trivially copyable, so the vision side hands it to the GUI
// through a triple buffer without a lock (SimVisionStage::enableSnapshots).
#pragma once

#include <array>
#include <cstdint>

#include "core/vision/vision_pipeline.hpp"

namespace handover::app {

struct ImagePoint {
  float u = 0.0f;  // px
  float v = 0.0f;  // px
};

struct CameraSnapshot {
  static constexpr int kMaxWidth = 640;
  static constexpr int kMaxHeight = 480;
  static constexpr int kMaxPoints = 256;

  std::uint64_t sequence = 0;  // 0: no frame yet
  double stamp = 0.0;          // s, the frame's time on the task's clock
  int width = 0;               // px (≤ kMaxWidth; larger frames are cropped)
  int height = 0;
  std::array<std::uint32_t, kMaxWidth * kMaxHeight> pixels{};  // 0xAARRGGBB, row-major
  core::VisionState state = core::VisionState::NoTarget;
  double errorNorm = 0.0;  // ‖e‖ (m)
  double trajectoryPhase = 0.0;
  int trackedCount = 0;
  std::array<ImagePoint, kMaxPoints> tracked{};  // s: the servoed features (KLT)
  int desiredCount = 0;
  std::array<ImagePoint, kMaxPoints> desired{};  // s*(t) of Eq. 5, projected
  int removedCount = 0;
  std::array<ImagePoint, kMaxPoints> removed{};  // removed by Eq. 7 at the last matching
};

// Fills `out` from a frame and the pipeline that just processed it (vision side; no allocation).
void fillCameraSnapshot(const vpImage<vpRGBa>& color, const vpCameraParameters& intrinsics,
                        const core::VisionPipeline& pipeline, double stamp, CameraSnapshot& out);

}  // namespace handover::app
