// Per-frame costs of the visual-servo pipeline at 640×480 (docs/method.md §4): the simulated
// camera's frame (with and without its noise), initial matching, the Eq. 6/7 fit with outlier
// removal (50 and 200 points), one KLT tracking step, one servo step.
#include <benchmark/benchmark.h>

#include <visp3/core/vpImageConvert.h>

#include <Eigen/Geometry>

#include <random>
#include <vector>

#include "core/vision/keypoint_matcher.hpp"
#include "core/vision/point_servo.hpp"
#include "core/vision/point_tracker.hpp"
#include "core/vision/rigid_fit.hpp"
#include "drivers/sim_camera/sim_objects.hpp"
#include "drivers/sim_camera/sim_rgbd_camera.hpp"

namespace {

using namespace handover;

drivers::SimCameraConfig vga() {
  drivers::SimCameraConfig c;
  c.width = 640;
  c.height = 480;
  return c;
}

vpHomogeneousMatrix startPose() {  // 0.35 m, orbited 12° about the object y axis
  vpHomogeneousMatrix oMc = drivers::frontViewPose(0.35).inverse();
  const vpHomogeneousMatrix orbit(0, 0, 0, 0, 0.21, 0);
  return (orbit * oMc).inverse();
}

// One simulated RGB-D frame of the textured box at the servo's start pose: colour and depth of
// the faces seen, then (arg 1) the sensor noise on every pixel.
void BM_CameraRender(benchmark::State& state) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimRgbdCamera camera(obj.object, vga());
  drivers::RgbdFrame frame;
  const bool noise = state.range(0) != 0;
  for (auto _ : state) {
    camera.render(startPose(), frame, noise);
    benchmark::DoNotOptimize(frame.color.bitmap);
  }
}
BENCHMARK(BM_CameraRender)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_InitialMatching(benchmark::State& state) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimRgbdCamera camera(obj.object, vga());
  drivers::RgbdFrame targetFrame, frame;
  camera.render(obj.graspPose, targetFrame, false);
  camera.render(startPose(), frame);
  core::KeypointMatcher matcher;
  matcher.setTarget({targetFrame.color, targetFrame.depth, targetFrame.intrinsics});
  std::vector<core::Correspondence> pairs;
  for (auto _ : state) {
    matcher.match(frame.color, frame.depth, frame.intrinsics, pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["correspondences"] = static_cast<double>(pairs.size());
}
BENCHMARK(BM_InitialMatching)->Unit(benchmark::kMillisecond);

void BM_FitWithOutlierRemoval(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> box(-0.05, 0.05);
  std::normal_distribution<double> noise(0.0, 0.0003);
  core::RigidTransform T;
  T.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.35, Eigen::Vector3d(0, 1, 0.2).normalized()));
  T.translation = Eigen::Vector3d(0.02, 0.01, -0.04);
  std::vector<Eigen::Vector3d> src, dst;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(box(rng), box(rng), 0.3 + box(rng));
    src.push_back(p);
    Eigen::Vector3d q = T.apply(p) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (i % 5 == 0) q += Eigen::Vector3d(0.03, -0.02, 0.02);  // 20% gross outliers
    dst.push_back(q);
  }
  int solves = 0;
  for (auto _ : state) {
    const auto r = core::fitRigidTransformRobust(src, dst);
    solves = r.solves;
    benchmark::DoNotOptimize(r.transform.translation.data());
  }
  state.counters["solves"] = solves;
}
BENCHMARK(BM_FitWithOutlierRemoval)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_TrackingStep(benchmark::State& state) {
  const drivers::SimObject obj = drivers::simObject("box_textured");
  drivers::SimRgbdCamera camera(obj.object, vga());
  drivers::RgbdFrame a, b;
  const vpHomogeneousMatrix pose = startPose();
  camera.render(pose, a);
  camera.render(vpHomogeneousMatrix(0.002, 0.001, -0.003, 0, 0.004, 0) * pose, b);
  vpImage<unsigned char> ga, gb;
  vpImageConvert::convert(a.color, ga);
  vpImageConvert::convert(b.color, gb);
  drivers::RgbdFrame targetFrame;
  camera.render(obj.graspPose, targetFrame, false);
  core::KeypointMatcher matcher;
  matcher.setTarget({targetFrame.color, targetFrame.depth, targetFrame.intrinsics});
  std::vector<core::Correspondence> pairs;
  matcher.match(a.color, a.depth, a.intrinsics, pairs);
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& c : pairs) pixels.push_back(c.currentPixel);
  core::PointTracker tracker;
  std::size_t tracked = 0;
  for (auto _ : state) {
    state.PauseTiming();
    tracker.start(ga, pixels);
    state.ResumeTiming();
    tracked = tracker.track(gb);
  }
  state.counters["points"] = static_cast<double>(tracked);
}
BENCHMARK(BM_TrackingStep)->Unit(benchmark::kMillisecond);

void BM_ServoStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> box(-0.05, 0.05);
  std::vector<Eigen::Vector3d> cur, des;
  for (std::size_t i = 0; i < n; ++i) {
    des.emplace_back(box(rng), box(rng), 0.3 + box(rng));
    cur.push_back(des.back() + Eigen::Vector3d(0.01, -0.005, 0.02));
  }
  core::PointServo servo(1.0);
  for (auto _ : state) {
    const auto out = servo.compute(cur, des);
    benchmark::DoNotOptimize(out.twist.data());
  }
}
BENCHMARK(BM_ServoStep)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
