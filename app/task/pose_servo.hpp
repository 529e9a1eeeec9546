// The simulated stand-in for the visual servo of SPEC §4 while the camera pipeline is not wired
// into the runtime: the same time-varying reference (Eq. 5: from the start pose to the grasp pose
// over t_f, translation linear, rotation interpolated) and the same law v = ṗ* + λ·(p* − p)
// (Eq. 4 with a pose feature), but the grasp pose comes from the simulated world's truth instead
// of tracked keypoints. Planar, like the simulated world.
#pragma once

#include "drivers/sim/planar.hpp"

namespace handover::app {

using drivers::sim::PlanarPose;
using drivers::sim::PlanarTwist;

class PoseServo {
 public:
  // Starts a trajectory from `current` to `target` lasting `duration` (t_f).
  void start(double time, const PlanarPose& current, const PlanarPose& target, double duration);
  bool active() const { return active_; }
  void stop() { active_ = false; }

  struct Output {
    PlanarTwist twist;       // commanded end-effector twist (plane)
    double errorNorm = 0.0;  // ‖e‖ = |p*(t) − p| (m)
    bool trajectoryEnded = false;
  };
  // `target` is the grasp pose now (the object may move): the reference keeps the initial offset
  // shrinking linearly to zero, so it follows the object.
  Output step(double time, const PlanarPose& current, const PlanarPose& target, double gain);

 private:
  bool active_ = false;
  double startTime_ = 0.0;
  double duration_ = 1.0;
  PlanarPose initialOffset_;  // current − target at the start
};

}  // namespace handover::app
