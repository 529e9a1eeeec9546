// Initial matching of the current RGB-D image against the target image with ViSP's vpKeyPoint
// (ORB underneath): pairs of 3-D points (p_i(0), p*_i) for Eqs. 5–7; depth-less points dropped.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <vector>

#include "core/vision/depth_points.hpp"
#include "core/vision/target_image.hpp"

class vpKeyPoint;

namespace handover::core {

struct Correspondence {
  Eigen::Vector2d currentPixel;  // (u, v) in the current image
  Eigen::Vector2d targetPixel;   // (u, v) in the target image
  Eigen::Vector3d current;       // p_i(0), current camera frame, m
  Eigen::Vector3d target;        // p*_i, target (grasp) camera frame, m
};

struct MatchStats {
  std::size_t targetKeypoints = 0;       // target keypoints with valid depth
  std::size_t targetDroppedNoDepth = 0;  // target keypoints without valid depth
  std::size_t matches = 0;               // descriptor matches kept by the ratio test
  std::size_t droppedNoDepth = 0;        // matches whose current pixel has no valid depth
  std::size_t correspondences = 0;       // matches with 3-D points on both sides
  double seconds = 0.0;                  // detection + description + matching time
};

struct KeypointMatcherConfig {
  int maxFeatures = 1000;  // ORB keypoints per image
  double ratio = 0.8;      // Lowe ratio test of the best two matches
  DepthSampling depth;
};

class KeypointMatcher {
 public:
  explicit KeypointMatcher(const KeypointMatcherConfig& config = {});
  ~KeypointMatcher();
  KeypointMatcher(const KeypointMatcher&) = delete;
  KeypointMatcher& operator=(const KeypointMatcher&) = delete;

  // Detects and describes the target keypoints once (the offline target image).
  void setTarget(const TargetImage& target);
  bool hasTarget() const { return hasTarget_; }

  // Matches the current image against the target; fills `out` (cleared first) and returns its
  // size. Pairs whose current or target pixel has no valid depth are dropped and counted.
  std::size_t match(const vpImage<vpRGBa>& color, const vpImage<float>& depth,
                    const vpCameraParameters& intrinsics, std::vector<Correspondence>& out);
  std::size_t match(const vpImage<unsigned char>& gray, const vpImage<float>& depth,
                    const vpCameraParameters& intrinsics, std::vector<Correspondence>& out);

  const MatchStats& stats() const { return stats_; }

 private:
  KeypointMatcherConfig config_;
  std::unique_ptr<vpKeyPoint> keypoint_;
  std::vector<Eigen::Vector2d> targetPixels_;                 // per train keypoint
  std::vector<std::optional<Eigen::Vector3d>> targetPoints_;  // per train keypoint
  vpImage<unsigned char> gray_;
  MatchStats stats_;
  std::size_t targetKeypoints_ = 0;
  std::size_t targetDropped_ = 0;
  bool hasTarget_ = false;
};

}  // namespace handover::core
