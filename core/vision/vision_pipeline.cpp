// VisionPipeline: Searching → (match + Eq. 6/7 fit + Eq. 5 start) → Servoing (KLT + Eq. 4) →
// re-match when too few features remain → ObjectLost when that fails.
#include "core/vision/vision_pipeline.hpp"

#include <visp3/core/vpImageConvert.h>

#include <algorithm>
#include <stdexcept>

namespace handover::core {

const char* toString(VisionState state) {
  switch (state) {
    case VisionState::NoTarget:
      return "NoTarget";
    case VisionState::Searching:
      return "Searching";
    case VisionState::Servoing:
      return "Servoing";
    case VisionState::ObjectLost:
      return "ObjectLost";
  }
  return "?";
}

VisionPipeline::VisionPipeline(const VisionPipelineConfig& config)
    : config_(config),
      matcher_([&] {
        KeypointMatcherConfig m = config.matcher;
        m.depth = config.depth;
        return m;
      }()),
      tracker_(config.tracker),
      servo_(config.gain, config.errorNorm) {
  if (!(config_.trajectoryDuration > 0.0) || !(config_.epsilon > 0.0)) {
    throw std::invalid_argument(
        "VisionPipeline: trajectoryDuration (t_f) and epsilon (ε_v) "
        "must be > 0");
  }
  if (config_.twistBasis.cols() > 0) servo_.setTwistBasis(config_.twistBasis);
}

void VisionPipeline::setTarget(const TargetImage& target) {
  matcher_.setTarget(target);
  reset();
}

void VisionPipeline::reset() {
  tracker_.reset();
  reference_.reset();
  inliers_.clear();
  rejected_.clear();
  fit_ = RigidFitResult{};
  output_ = VisionOutput{};
  output_.state = matcher_.hasTarget() ? VisionState::Searching : VisionState::NoTarget;
}

void VisionPipeline::stop(VisionState state) {
  tracker_.reset();
  output_.state = state;
  output_.twist = {};
  output_.objectLost = true;
  output_.graspReached = false;
  output_.tracked = 0;
}

bool VisionPipeline::acquire(const vpImage<float>& depth, const vpCameraParameters& intrinsics,
                             double time, double duration) {
  ++output_.matchings;
  matcher_.match(gray_, depth, intrinsics, matches_);
  const MatchStats& stats = matcher_.stats();
  output_.matched = static_cast<std::uint32_t>(stats.correspondences);
  output_.droppedNoDepth = static_cast<std::uint32_t>(stats.droppedNoDepth);
  if (matches_.size() < std::max<std::size_t>(config_.minInliers, 3)) return false;

  scratchA_.resize(matches_.size());
  scratchB_.resize(matches_.size());
  for (std::size_t k = 0; k < matches_.size(); ++k) {
    scratchA_[k] = matches_[k].current;  // p_i(0)
    scratchB_[k] = matches_[k].target;   // p*_i
  }
  RigidFitOptions options;
  options.inlierThreshold = config_.epsilon;
  options.minPoints = config_.minInliers;
  RigidFitResult fit = fitRigidTransformRobust(scratchA_, scratchB_, options);  // Eqs. 6–7
  if (!fit.converged || fit.inliers.size() < config_.minInliers) return false;

  fit_ = std::move(fit);
  inliers_.clear();
  rejected_.clear();
  for (std::size_t k : fit_.inliers) inliers_.push_back(matches_[k]);
  for (std::size_t k : fit_.removed) rejected_.push_back(matches_[k]);
  initial_.resize(inliers_.size());
  std::vector<Eigen::Vector2d> pixels(inliers_.size());
  for (std::size_t k = 0; k < inliers_.size(); ++k) {
    initial_[k] = inliers_[k].current;
    pixels[k] = inliers_[k].currentPixel;
  }
  tracker_.start(gray_, pixels);                     // ids = index into inliers_
  reference_.start(fit_.transform, duration, time);  // Eq. 5 from T(0) = I
  output_.inliers = static_cast<std::uint32_t>(fit_.inliers.size());
  output_.outliersRemoved = static_cast<std::uint32_t>(fit_.removed.size());
  output_.fitMaxResidual = fit_.maxResidual;
  return true;
}

const VisionOutput& VisionPipeline::processFrame(const vpImage<vpRGBa>& color,
                                                 const vpImage<float>& depth,
                                                 const vpCameraParameters& intrinsics,
                                                 double time) {
  output_.stamp = time;
  ++output_.frameCount;
  if (!matcher_.hasTarget()) {
    stop(VisionState::NoTarget);
    return output_;
  }
  vpImageConvert::convert(color, gray_);

  bool justAcquired = false;
  if (output_.state != VisionState::Servoing) {
    // Searching or lost: full t_f for a fresh approach.
    if (!acquire(depth, intrinsics, time, config_.trajectoryDuration)) {
      stop(output_.state == VisionState::Searching ? VisionState::Searching
                                                   : VisionState::ObjectLost);
      return output_;
    }
    justAcquired = true;
  } else {
    tracker_.track(gray_);
  }

  // s and s*(t) over the tracked features with valid depth this frame.
  for (int attempt = 0; attempt < 2; ++attempt) {
    current_.clear();
    desired_.clear();
    scratchA_.clear();
    std::uint32_t noDepth = 0;
    const RigidTransform T = reference_.at(time);
    const auto& ids = tracker_.ids();
    const auto& pixels = tracker_.pixels();
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto id = static_cast<std::size_t>(ids[k]);
      if (id >= initial_.size()) continue;
      const auto p = pointFromDepth(depth, intrinsics, pixels[k].x(), pixels[k].y(), config_.depth);
      if (!p) {
        ++noDepth;
        continue;
      }
      current_.push_back(*p);
      desired_.push_back(T.apply(initial_[id]));  // Eq. 5
    }
    output_.trackedNoDepth = noDepth;
    if (current_.size() >= std::max<std::size_t>(config_.minTracked, 3)) break;
    // Too few features: re-match once, keeping the remaining time of the trajectory.
    const double remaining = reference_.startTime() + reference_.duration() - time;
    if (attempt == 1 || justAcquired ||
        !acquire(depth, intrinsics, time, std::max(config_.replanMinDuration, remaining))) {
      stop(VisionState::ObjectLost);
      return output_;
    }
  }

  const ServoOutput s = servo_.compute(current_, desired_);  // Eq. 4
  for (int k = 0; k < 6; ++k) output_.twist[static_cast<std::size_t>(k)] = s.twist[k];
  output_.errorNorm = s.errorNorm;
  output_.tracked = static_cast<std::uint32_t>(s.featureCount);
  output_.trajectoryPhase = reference_.phase(time);
  output_.trajectoryEnded = reference_.ended(time);
  output_.graspReached = output_.trajectoryEnded && s.errorNorm < config_.epsilon;
  output_.objectLost = false;
  output_.state = VisionState::Servoing;
  return output_;
}

}  // namespace handover::core
