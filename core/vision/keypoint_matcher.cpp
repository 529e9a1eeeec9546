// vpKeyPoint-based matching (ORB detector/descriptor, Hamming brute force, ratio test).
#include "core/vision/keypoint_matcher.hpp"

#include <visp3/core/vpImageConvert.h>
#include <visp3/vision/vpKeyPoint.h>

#include <chrono>
#include <stdexcept>

namespace handover::core {

// ORB: the procedural and printed textures are corner-rich, ORB finds many repeatable FAST
// corners on them, is rotation invariant (the giver rotates the object), and is fast enough to
// re-match during servoing (a few ms at 640×480, see bench_vision); SIFT/SURF would be slower
// and its binary descriptors match with Hamming distance.
KeypointMatcher::KeypointMatcher(const KeypointMatcherConfig& config)
    : config_(config),
      keypoint_(std::make_unique<vpKeyPoint>("ORB", "ORB", "BruteForce-Hamming",
                                             vpKeyPoint::ratioDistanceThreshold)) {
  keypoint_->setMaxFeatures(config_.maxFeatures);
  keypoint_->setMatchingRatioThreshold(config_.ratio);
}

KeypointMatcher::~KeypointMatcher() = default;

void KeypointMatcher::setTarget(const TargetImage& target) {
  vpImage<unsigned char> gray;
  vpImageConvert::convert(target.color, gray);
  keypoint_->buildReference(gray);
  std::vector<cv::KeyPoint> train;
  keypoint_->getTrainKeyPoints(train);
  targetPixels_.clear();
  targetPoints_.clear();
  targetKeypoints_ = 0;
  targetDropped_ = 0;
  for (const cv::KeyPoint& k : train) {
    targetPixels_.emplace_back(k.pt.x, k.pt.y);
    targetPoints_.push_back(
        pointFromDepth(target.depth, target.intrinsics, k.pt.x, k.pt.y, config_.depth));
    if (targetPoints_.back()) {
      ++targetKeypoints_;
    } else {
      ++targetDropped_;
    }
  }
  hasTarget_ = true;
}

std::size_t KeypointMatcher::match(const vpImage<vpRGBa>& color, const vpImage<float>& depth,
                                   const vpCameraParameters& intrinsics,
                                   std::vector<Correspondence>& out) {
  vpImageConvert::convert(color, gray_);
  return match(gray_, depth, intrinsics, out);
}

std::size_t KeypointMatcher::match(const vpImage<unsigned char>& gray, const vpImage<float>& depth,
                                   const vpCameraParameters& intrinsics,
                                   std::vector<Correspondence>& out) {
  if (!hasTarget_) throw std::logic_error("KeypointMatcher::match: no target set");
  const auto t0 = std::chrono::steady_clock::now();
  out.clear();
  stats_ = MatchStats{};
  stats_.targetKeypoints = targetKeypoints_;
  stats_.targetDroppedNoDepth = targetDropped_;
  keypoint_->matchPoint(gray);
  const std::vector<cv::DMatch> matches = keypoint_->getMatches();
  std::vector<cv::KeyPoint> query;
  keypoint_->getQueryKeyPoints(query, true);  // the filtered query keypoints, as indexed
  stats_.matches = matches.size();
  for (const cv::DMatch& m : matches) {
    if (m.queryIdx < 0 || static_cast<std::size_t>(m.queryIdx) >= query.size() || m.trainIdx < 0 ||
        static_cast<std::size_t>(m.trainIdx) >= targetPoints_.size()) {
      continue;
    }
    const auto& targetPoint = targetPoints_[static_cast<std::size_t>(m.trainIdx)];
    const cv::Point2f& q = query[static_cast<std::size_t>(m.queryIdx)].pt;
    const auto currentPoint = pointFromDepth(depth, intrinsics, q.x, q.y, config_.depth);
    if (!targetPoint || !currentPoint) {
      ++stats_.droppedNoDepth;
      continue;
    }
    out.push_back(Correspondence{Eigen::Vector2d(q.x, q.y),
                                 targetPixels_[static_cast<std::size_t>(m.trainIdx)], *currentPoint,
                                 *targetPoint});
  }
  stats_.correspondences = out.size();
  stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out.size();
}

}  // namespace handover::core
