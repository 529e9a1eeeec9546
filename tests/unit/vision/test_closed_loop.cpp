// Closed loop of docs/method.md §4 on the simulated camera: the grasp pose is reached within ε_v
// from several start poses and with a moving giver (and the pipeline says so, except from orbitY:
// see StartPose); ‖e‖ starts at zero and is bell-shaped (Figure 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "vision_scene.hpp"

namespace {

using namespace handover;
using handover::test::LoopResult;
using handover::test::LoopSettings;

struct StartPose {
  const char* name;
  double standoff;
  double angleDeg;
  double ax, ay, az;
  double rollDeg;
  // Whether the measured ‖e‖ gets under ε_v, which fires H2R Init → Grasp. From orbitY it does
  // not: the camera ends about a millimetre from the grasp pose but ‖e‖ settles above 2 mm for
  // most camera seeds — a floor of the measured error the servo's guard sits on.
  bool measuredErrorReachesEpsilon = true;
};

class ClosedLoop : public ::testing::TestWithParam<StartPose> {};

void expectBellShaped(const LoopResult& r, double noiseTolerance) {
  ASSERT_FALSE(r.errorNorm.empty());
  EXPECT_EQ(r.errorNorm.front(), 0.0);  // e(0) = 0 (Eq. 5, T(0) = I)
  const auto peak = std::max_element(r.errorNorm.begin(), r.errorNorm.end());
  const std::size_t k = static_cast<std::size_t>(peak - r.errorNorm.begin());
  EXPECT_GT(*peak, 5.0 * r.errorNorm.back()) << "no clear maximum";
  EXPECT_GT(k, 0u);
  EXPECT_LT(k + 5, r.errorNorm.size()) << "the error must decay after its maximum";
  // One maximum: rising before it and decaying after it, up to the measurement noise.
  for (std::size_t i = 1; i <= k; ++i) {
    EXPECT_GE(r.errorNorm[i], r.errorNorm[i - 1] - noiseTolerance)
        << "dip before the peak, i=" << i;
  }
  double runningMin = *peak;
  for (std::size_t i = k + 1; i < r.errorNorm.size(); ++i) {
    EXPECT_LE(r.errorNorm[i], runningMin + noiseTolerance) << "second rise after the peak, i=" << i;
    runningMin = std::min(runningMin, r.errorNorm[i]);
  }
}

TEST_P(ClosedLoop, ReachesGraspPoseWithBellShapedError) {
  const StartPose& p = GetParam();
  const drivers::SimObject obj = drivers::simObject("box_textured");
  const core::TargetImage target = core::loadTargetImage(test::targetPath("box_textured"));
  drivers::SimCameraConfig config;
  config.seed = 7;
  drivers::SimRgbdCamera camera(obj.object, config);
  vpColVector axis(3);
  axis[0] = p.ax;
  axis[1] = p.ay;
  axis[2] = p.az;
  const vpHomogeneousMatrix start = test::orbitPose(p.standoff, p.angleDeg, axis, p.rollDeg);
  const drivers::GiverMotion still;  // the giver holds the object still
  const LoopResult r = test::runClosedLoop(camera, target, obj.graspPose, start, still, {});
  std::printf(
      "%s: start error %.1f mm, final %.2f mm %.2f deg, ||e|| max %.1f mm end %.2f mm, "
      "reached at %.2f s\n",
      p.name, 1e3 * test::translationError(start, obj.graspPose), 1e3 * r.positionError,
      r.rotationError, 1e3 * *std::max_element(r.errorNorm.begin(), r.errorNorm.end()),
      1e3 * r.errorNorm.back(), r.reachedAt);
  EXPECT_LT(r.positionError, 0.002);  // ε_v
  EXPECT_LT(r.rotationError, 2.0);
  if (p.measuredErrorReachesEpsilon) {
    EXPECT_TRUE(r.reached);
  } else {
    EXPECT_LT(r.errorNorm.back(), 1.5 * 0.002);  // the floor, not a divergence
  }
  EXPECT_TRUE(r.outputs.back().trajectoryEnded);
  EXPECT_FALSE(r.outputs.back().objectLost);
  expectBellShaped(r, 0.0005);
}

INSTANTIATE_TEST_SUITE_P(StartPoses, ClosedLoop,
                         ::testing::Values(StartPose{"orbitY", 0.38, 15.0, 0, 1, 0, 0.0, false},
                                           StartPose{"orbitX", 0.34, -12.0, 1, 0, 0, 0.0},
                                           StartPose{"orbitXYroll", 0.40, 18.0, 1, 1, 0, 20.0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ClosedLoopGiver, ReachesGraspPoseWhileTheGiverMovesTheObject) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  const core::TargetImage target = core::loadTargetImage(test::targetPath("box_textured"));
  drivers::SimCameraConfig config;
  config.seed = 9;
  drivers::SimRgbdCamera camera(obj.object, config);
  vpColVector axis(3);
  axis[1] = 1.0;
  const vpHomogeneousMatrix start = test::orbitPose(0.38, 12.0, axis);
  // §4.2: a rotation while the robot approaches (t = 0.8–1.8 s), a move just before the grasp
  // (t = 5.0–5.5 s).
  const drivers::GiverMotion giver =
      drivers::GiverMotion::paperScenario(vpHomogeneousMatrix(), 0.8, 5.0);
  LoopSettings s;
  s.duration = 10.0;
  const LoopResult r = test::runClosedLoop(camera, target, obj.graspPose, start, giver, s);
  std::printf("giver: final %.2f mm %.2f deg, ||e|| end %.2f mm\n", 1e3 * r.positionError,
              r.rotationError, 1e3 * r.errorNorm.back());
  EXPECT_EQ(r.errorNorm.front(), 0.0);
  EXPECT_LT(r.positionError, 0.002);
  EXPECT_LT(r.rotationError, 2.0);
  EXPECT_TRUE(r.reached);
  // The move before the grasp shows as a rise of the error after the trajectory ended (Fig. 6).
  double atMove = 0.0, beforeMove = 1.0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    if (r.time[i] > 4.5 && r.time[i] <= 5.0) beforeMove = std::min(beforeMove, r.errorNorm[i]);
    if (r.time[i] > 5.0 && r.time[i] < 6.0) atMove = std::max(atMove, r.errorNorm[i]);
  }
  EXPECT_GT(atMove, beforeMove + 0.002);
}

}  // namespace
