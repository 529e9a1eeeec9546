// Tests of the VisionPipeline states: acquisition, the object-lost state when the object leaves
// the view (zero twist, no grasp), re-acquisition, and publication through the triple buffer.
#include <gtest/gtest.h>

#include "vision_scene.hpp"

namespace {

using namespace handover;

TEST(VisionPipeline, NoTargetAndSearchingGiveNoCommand) {
  core::VisionPipeline pipeline;
  drivers::SimRgbdCamera camera(drivers::simObject("box_textured").object);
  drivers::RgbdFrame frame;
  vpHomogeneousMatrix away;  // object 1 m to the side: not in view
  away[0][3] = 1.0;
  away[2][3] = 0.3;
  camera.render(away, frame);
  EXPECT_EQ(pipeline.processFrame(frame, 0.0).state, core::VisionState::NoTarget);
  pipeline.setTarget(core::loadTargetImage(test::targetPath("box_textured")));
  const core::VisionOutput& out = pipeline.processFrame(frame, 0.1);
  EXPECT_EQ(out.state, core::VisionState::Searching);
  EXPECT_TRUE(out.objectLost);
  EXPECT_EQ(out.twist, (std::array<double, 6>{}));
}

TEST(VisionPipeline, ObjectLeavingTheViewIsLostThenReacquired) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimRgbdCamera camera(obj.object);
  core::VisionPipeline pipeline;
  pipeline.setTarget(core::loadTargetImage(test::targetPath("box_textured")));
  core::VisionOutputBuffer buffer;  // what the worker would read
  vpColVector axis(3);
  axis[1] = 1.0;
  const vpHomogeneousMatrix cMo0 = test::orbitPose(0.36, 10.0, axis);
  const vpHomogeneousMatrix wMc = cMo0.inverse();  // camera held still, object moves
  drivers::RgbdFrame frame;
  double t = 0.0;
  auto step = [&](const vpHomogeneousMatrix& wMo) {
    camera.setPoses(wMc, wMo, t);
    camera.grab(frame);
    buffer.publish(pipeline.processFrame(frame, t));
    t += 1.0 / 30.0;
    return buffer.readLatest();
  };
  core::VisionOutput out = step(vpHomogeneousMatrix());
  ASSERT_EQ(out.state, core::VisionState::Servoing);
  EXPECT_FALSE(out.objectLost);
  EXPECT_EQ(out.errorNorm, 0.0);
  EXPECT_GE(out.inliers, 8u);
  for (int k = 0; k < 5; ++k) out = step(vpHomogeneousMatrix());
  EXPECT_EQ(out.state, core::VisionState::Servoing);
  EXPECT_GT(out.tracked, 8u);
  const std::uint32_t matchingsBefore = out.matchings;

  // The giver pulls the object out of the field of view (0.5 m sideways over a few frames).
  bool lost = false;
  for (int k = 1; k <= 12 && !lost; ++k) {
    vpHomogeneousMatrix wMo;
    wMo[0][3] = 0.05 * k;
    out = step(wMo);
    lost = out.objectLost;
  }
  ASSERT_TRUE(lost);
  EXPECT_EQ(out.state, core::VisionState::ObjectLost);
  EXPECT_EQ(out.twist, (std::array<double, 6>{}));  // the safe command: stop
  EXPECT_FALSE(out.graspReached);                   // never close on a lost object
  EXPECT_GT(out.matchings, matchingsBefore);        // a re-match was tried before giving up

  // Still out of view: stays lost.
  vpHomogeneousMatrix far;
  far[0][3] = 1.0;
  out = step(far);
  EXPECT_EQ(out.state, core::VisionState::ObjectLost);
  // Back in view: re-acquired, the new reference starts at e = 0 again.
  out = step(vpHomogeneousMatrix());
  EXPECT_EQ(out.state, core::VisionState::Servoing);
  EXPECT_FALSE(out.objectLost);
  EXPECT_EQ(out.errorNorm, 0.0);
}

}  // namespace
