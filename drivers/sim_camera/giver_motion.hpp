// A small motion profile of the human giver holding the object (paper §4.2): the object pose in
// the world over time, as smooth rotation and translation segments.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Core>

#include <vector>

namespace handover::drivers {

struct GiverMotionSegment {
  double start = 0.0;                                     // s
  double duration = 1.0;                                  // s
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // world frame, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();        // world axis through the object origin
  double angle = 0.0;                                     // rad
};

class GiverMotion {
 public:
  explicit GiverMotion(const vpHomogeneousMatrix& initialPose = vpHomogeneousMatrix());

  void add(const GiverMotionSegment& segment) { segments_.push_back(segment); }
  // wMo(t): segments applied in order with a smooth (cosine) time profile each.
  vpHomogeneousMatrix objectPose(double time) const;

  // §4.2: the giver rotates the object while the robot approaches, then moves it shortly
  // before the grasp.
  static GiverMotion paperScenario(const vpHomogeneousMatrix& initialPose, double rotateAt,
                                   double moveAt);

 private:
  vpHomogeneousMatrix initial_;
  std::vector<GiverMotionSegment> segments_;
};

}  // namespace handover::drivers
