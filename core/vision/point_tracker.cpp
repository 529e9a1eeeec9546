// vpKltOpencv wrapper: keeps ids and pixel positions of the tracked features.
#include "core/vision/point_tracker.hpp"

#include <visp3/core/vpImageConvert.h>
#include <visp3/klt/vpKltOpencv.h>

#include <opencv2/core.hpp>

namespace handover::core {

PointTracker::PointTracker(const PointTrackerConfig& config)
    : config_(config), klt_(std::make_unique<vpKltOpencv>()) {}

PointTracker::~PointTracker() = default;

void PointTracker::reset() {
  klt_ = std::make_unique<vpKltOpencv>();
  ids_.clear();
  pixels_.clear();
  active_ = false;
}

void PointTracker::start(const vpImage<unsigned char>& gray,
                         std::span<const Eigen::Vector2d> pixels) {
  reset();
  klt_->setMaxFeatures(config_.maxPoints);
  klt_->setWindowSize(config_.windowSize);
  klt_->setPyramidLevels(config_.pyramidLevels);
  std::vector<cv::Point2f> pts;
  std::vector<long> ids;
  pts.reserve(pixels.size());
  ids.reserve(pixels.size());
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    pts.emplace_back(static_cast<float>(pixels[k].x()), static_cast<float>(pixels[k].y()));
    ids.push_back(static_cast<long>(k));
  }
  cv::Mat image;
  vpImageConvert::convert(gray, image, false);
  klt_->initTracking(image, pts, ids);
  active_ = true;
  refresh();
}

std::size_t PointTracker::track(const vpImage<unsigned char>& gray) {
  if (!active_ || ids_.empty()) return 0;
  cv::Mat image;
  vpImageConvert::convert(gray, image, false);
  klt_->track(image);
  refresh();
  return ids_.size();
}

void PointTracker::drop(std::size_t index) {
  if (index >= ids_.size()) return;
  klt_->suppressFeature(static_cast<int>(index));
  refresh();
}

void PointTracker::refresh() {
  const std::vector<cv::Point2f> pts = klt_->getFeatures();
  ids_ = klt_->getFeaturesId();
  pixels_.resize(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) pixels_[k] = Eigen::Vector2d(pts[k].x, pts[k].y);
}

}  // namespace handover::core
