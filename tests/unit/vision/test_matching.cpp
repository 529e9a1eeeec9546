// Tests of the initial matching on the simulated camera: depth-less points are dropped and
// counted; on the twin-face object real mismatches occur and Eq. 7 removes them (Figure 2).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/vision/depth_points.hpp"
#include "core/vision/keypoint_matcher.hpp"
#include "core/vision/rigid_fit.hpp"
#include "vision_scene.hpp"

namespace {

using namespace handover;

Eigen::Vector3d transformPoint(const vpHomogeneousMatrix& M, const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  for (unsigned int i = 0; i < 3; ++i) {
    q[i] = M[i][0] * p.x() + M[i][1] * p.y() + M[i][2] * p.z() + M[i][3];
  }
  return q;
}

TEST(DepthPoints, InvalidDepthGivesNoPoint) {
  vpImage<float> depth(10, 10, 0.5f);
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(100, 100, 5, 5);
  const auto p = core::pointFromDepth(depth, cam, 6.0, 5.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 0.005, 1e-12);
  EXPECT_NEAR(p->z(), 0.5, 1e-7);
  depth[5][6] = 0.0f;  // no depth in the 2×2 cell
  EXPECT_FALSE(core::pointFromDepth(depth, cam, 6.0, 5.0).has_value());
  depth[5][6] = 0.9f;  // a depth edge
  EXPECT_FALSE(core::pointFromDepth(depth, cam, 6.0, 5.0).has_value());
  EXPECT_FALSE(core::pointFromDepth(depth, cam, 9.5, 5.0).has_value());  // border
}

TEST(Matching, PointsWithoutDepthAreDroppedAndCounted) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  const core::TargetImage target = core::loadTargetImage(test::targetPath("box_textured"));
  drivers::SimCameraConfig config;
  config.depthHoleFraction = 0.15;  // many pixels without depth
  drivers::SimRgbdCamera camera(obj.object, config);
  vpColVector axis(3);
  axis[1] = 1.0;
  drivers::RgbdFrame frame;
  camera.render(test::orbitPose(0.33, 10.0, axis), frame);

  core::KeypointMatcher matcher;
  matcher.setTarget(target);
  std::vector<core::Correspondence> pairs;
  matcher.match(frame.color, frame.depth, frame.intrinsics, pairs);
  const core::MatchStats& s = matcher.stats();
  EXPECT_GT(s.matches, 30u);
  EXPECT_GT(s.droppedNoDepth, 0u);
  EXPECT_EQ(s.correspondences + s.droppedNoDepth, s.matches);
  EXPECT_EQ(pairs.size(), s.correspondences);
  for (const auto& c : pairs) {
    EXPECT_TRUE(
        core::pointFromDepth(frame.depth, frame.intrinsics, c.currentPixel.x(), c.currentPixel.y())
            .has_value());
  }
}

TEST(Matching, TwinFacesMismatchAndEq7RemovesThem) {
  const drivers::SimObject obj = drivers::simObject("box_twin");
  const core::TargetImage target = core::loadTargetImage(test::targetPath("box_twin"));
  drivers::SimRgbdCamera camera(obj.object);
  vpColVector axis(3);
  axis[1] = 1.0;
  // Orbited towards +x: the front and the near-identical +x side are both in view.
  const vpHomogeneousMatrix cMo = test::orbitPose(0.32, 32.0, axis);
  drivers::RgbdFrame frame;
  camera.render(cMo, frame);

  core::KeypointMatcher matcher;
  matcher.setTarget(target);
  std::vector<core::Correspondence> pairs;
  matcher.match(frame.color, frame.depth, frame.intrinsics, pairs);
  ASSERT_GT(pairs.size(), 20u);

  // Ground truth: where each current point really is in the target (grasp) camera frame.
  const vpHomogeneousMatrix targetFromCurrent = obj.graspPose * cMo.inverse();
  std::vector<bool> wrong(pairs.size());
  std::size_t mismatches = 0, onTwinFace = 0;
  std::vector<Eigen::Vector3d> src, dst;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Eigen::Vector3d truth = transformPoint(targetFromCurrent, pairs[i].current);
    wrong[i] = (truth - pairs[i].target).norm() > 0.005;
    mismatches += wrong[i];
    if (wrong[i] && camera.faceAt(cMo, pairs[i].currentPixel.x(), pairs[i].currentPixel.y()) == 2) {
      ++onTwinFace;  // a side+x keypoint matched to the front's copy of its texture
    }
    src.push_back(pairs[i].current);
    dst.push_back(pairs[i].target);
  }
  std::printf("twin: %zu pairs, %zu mismatches (%zu from the twin face)\n", pairs.size(),
              mismatches, onTwinFace);
  EXPECT_GT(mismatches, 0u) << "the twin faces must produce real mismatches";
  EXPECT_GT(onTwinFace, 0u);

  const core::RigidFitResult fit = core::fitRigidTransformRobust(src, dst);
  ASSERT_TRUE(fit.converged);
  std::size_t kept = 0;
  for (std::size_t i : fit.inliers) kept += wrong[i];
  EXPECT_EQ(kept, 0u) << "Eq. 7 left mismatches among the inliers";
  EXPECT_GE(fit.removed.size(), mismatches);
  EXPECT_GE(fit.inliers.size(), 8u);
  // The fit is the true relative motion current → target camera.
  for (std::size_t i : fit.inliers) {
    EXPECT_LT((fit.transform.apply(src[i]) - transformPoint(targetFromCurrent, src[i])).norm(),
              0.003);
  }
}

}  // namespace
