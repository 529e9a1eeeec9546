// The per-frame visual-servo pipeline of docs/method.md §4: initial keypoint matching against the
// target, Eq. 6/7 fit, Eq. 5 reference, KLT tracking, Eq. 4 servo; called by the vision thread
// (app/) with each RGB-D frame, it produces a fixed-size VisionOutput for the triple buffer.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vision/keypoint_matcher.hpp"
#include "core/vision/point_servo.hpp"
#include "core/vision/point_tracker.hpp"
#include "core/vision/rigid_fit.hpp"
#include "core/vision/servo_reference.hpp"
#include "core/vision/target_image.hpp"
#include "core/vision/triple_buffer.hpp"

namespace handover::core {

enum class VisionState : std::uint8_t {
  NoTarget,    // setTarget() not called yet
  Searching,   // object not acquired yet (matching every frame)
  Servoing,    // tracking + Eq. 4 servo
  ObjectLost,  // was acquired, too few features left and re-matching failed
};

const char* toString(VisionState state);

// What the vision thread publishes each frame (trivially copyable, fixed size).
struct VisionOutput {
  double stamp = 0.0;            // frame time, s
  std::uint32_t frameCount = 0;  // frames processed
  VisionState state = VisionState::NoTarget;
  std::array<double, 6> twist{};  // v_c (Eq. 4) in the camera frame: vx vy vz ωx ωy ωz; 0 unless
                                  // Servoing (the safe command: stop)
  double errorNorm = 0.0;         // ‖e‖ (Eq. 1) in the configured norm, m
  double trajectoryPhase = 0.0;   // (t − t0)/t_f of Eq. 5, in [0, 1]
  bool trajectoryEnded = false;   // Eq. 5 trajectory over
  bool graspReached = false;      // trajectoryEnded ∧ ‖e‖ < ε_v (H2R Init → Grasp)
  bool objectLost = true;         // no valid servo command (Searching or ObjectLost): keep the
                                  // last safe command, do not close
  std::uint32_t matched = 0;      // correspondences of the last matching (with depth)
  std::uint32_t inliers = 0;      // kept by Eq. 7
  std::uint32_t outliersRemoved = 0;  // removed by Eq. 7
  std::uint32_t droppedNoDepth = 0;   // matches dropped for lack of depth (last matching)
  std::uint32_t tracked = 0;          // features used by the servo this frame
  std::uint32_t trackedNoDepth = 0;   // tracked this frame but without valid depth
  std::uint32_t matchings = 0;        // matchings run since reset (initial + re-matches)
  double fitMaxResidual = 0.0;        // m, last Eq. 6 fit
};

using VisionOutputBuffer = TripleBuffer<VisionOutput>;

struct VisionPipelineConfig {
  double trajectoryDuration = 3.0;  // t_f (Eq. 5), s
  double gain = 1.0;                // λ (Eq. 4)
  double epsilon = 0.002;           // ε_v (Eq. 7 and the grasp guard), m
  ServoErrorNorm errorNorm = ServoErrorNorm::RmsPerFeature;
  // The camera motions the robot can make (PointServo::setTwistBasis); empty: all six.
  Eigen::Matrix<double, 6, Eigen::Dynamic> twistBasis;
  std::size_t minInliers = 8;      // a matching is accepted with at least this many inliers
  std::size_t minTracked = 6;      // fewer tracked features with depth → re-match
  double replanMinDuration = 0.5;  // s, shortest t_f of a re-planned reference
  KeypointMatcherConfig matcher;
  PointTrackerConfig tracker;
  DepthSampling depth;
};

class VisionPipeline {
 public:
  explicit VisionPipeline(const VisionPipelineConfig& config = {});

  void setTarget(const TargetImage& target);
  // Forgets the acquisition (next frame matches again); keeps the target.
  void reset();

  const VisionOutput& processFrame(const vpImage<vpRGBa>& color, const vpImage<float>& depth,
                                   const vpCameraParameters& intrinsics, double time);
  // Any frame type with .color, .depth and .intrinsics (e.g. drivers::RgbdFrame): core does not
  // depend on the drivers.
  template <typename Frame>
  const VisionOutput& processFrame(const Frame& frame, double time) {
    return processFrame(frame.color, frame.depth, frame.intrinsics, time);
  }

  const VisionOutput& output() const { return output_; }
  const VisionPipelineConfig& config() const { return config_; }
  // For the camera view and the tests.
  const std::vector<Correspondence>& correspondences() const { return inliers_; }
  const std::vector<Correspondence>& rejected() const { return rejected_; }
  const MatchStats& lastMatchStats() const { return matcher_.stats(); }
  const RigidFitResult& lastFit() const { return fit_; }
  const ServoReference& reference() const { return reference_; }
  const PointTracker& tracker() const { return tracker_; }
  // s and s*(t) of the last servoed frame (camera frame, m), one pair per feature used.
  const std::vector<Eigen::Vector3d>& currentPoints() const { return current_; }
  const std::vector<Eigen::Vector3d>& desiredPoints() const { return desired_; }

 private:
  bool acquire(const vpImage<float>& depth, const vpCameraParameters& intrinsics, double time,
               double duration);
  void stop(VisionState state);

  VisionPipelineConfig config_;
  KeypointMatcher matcher_;
  PointTracker tracker_;
  PointServo servo_;
  ServoReference reference_;
  RigidFitResult fit_;
  VisionOutput output_;
  vpImage<unsigned char> gray_;
  std::vector<Correspondence> matches_;
  std::vector<Correspondence> inliers_;   // the features being servoed, by tracker id
  std::vector<Correspondence> rejected_;  // removed by Eq. 7 at the last matching
  std::vector<Eigen::Vector3d> initial_;  // p_i(0) of the reference
  std::vector<Eigen::Vector3d> current_;  // s this frame
  std::vector<Eigen::Vector3d> desired_;  // s*(t) this frame
  std::vector<Eigen::Vector3d> scratchA_;
  std::vector<Eigen::Vector3d> scratchB_;
};

}  // namespace handover::core
