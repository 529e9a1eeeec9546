// Real-time tracking of the matched feature pixels between frames with ViSP's vpKltOpencv
// (pyramidal Lucas–Kanade); each point keeps the id (index of its correspondence) it started with.
#pragma once

#include <visp3/core/vpImage.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

class vpKltOpencv;

namespace handover::core {

struct PointTrackerConfig {
  int windowSize = 15;  // px
  int pyramidLevels = 3;
  int maxPoints = 2000;
};

class PointTracker {
 public:
  explicit PointTracker(const PointTrackerConfig& config = {});
  ~PointTracker();
  PointTracker(const PointTracker&) = delete;
  PointTracker& operator=(const PointTracker&) = delete;

  // Starts tracking `pixels` (u, v) in `gray`; point k gets id k.
  void start(const vpImage<unsigned char>& gray, std::span<const Eigen::Vector2d> pixels);
  // One KLT step on the next image; returns the number of points still tracked.
  std::size_t track(const vpImage<unsigned char>& gray);
  // Drops the tracked point at `index` (e.g. an inconsistent depth).
  void drop(std::size_t index);
  void reset();

  bool active() const { return active_; }
  std::size_t size() const { return ids_.size(); }
  const std::vector<long>& ids() const { return ids_; }
  const std::vector<Eigen::Vector2d>& pixels() const { return pixels_; }

 private:
  void refresh();

  PointTrackerConfig config_;
  std::unique_ptr<vpKltOpencv> klt_;
  std::vector<long> ids_;
  std::vector<Eigen::Vector2d> pixels_;
  bool active_ = false;
};

}  // namespace handover::core
