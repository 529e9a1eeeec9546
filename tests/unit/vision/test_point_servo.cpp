// Tests of the Eq. 4 servo on ViSP 3-D point features: signs, gain, kinematic convergence.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "core/vision/point_servo.hpp"

namespace {

using handover::core::PointServo;
using handover::core::ServoErrorNorm;

std::vector<Eigen::Vector3d> grid() {
  std::vector<Eigen::Vector3d> p;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) p.emplace_back(0.02 * i, 0.02 * j, 0.3 + 0.005 * (i + j));
  }
  return p;
}

// Points fixed in the world seen from a camera moving with twist (v, ω) in its own frame:
// ṗ = −v − ω × p (the interaction L of a 3-D point).
void moveCamera(std::vector<Eigen::Vector3d>& points, const Eigen::Matrix<double, 6, 1>& twist,
                double dt) {
  const Eigen::Vector3d v = twist.head<3>();
  const Eigen::Vector3d w = twist.tail<3>();
  // exact rigid update of the camera by exp(twist·dt): p ← R⁻¹ (p − t)
  const double angle = w.norm() * dt;
  const Eigen::Matrix3d R = angle > 0 ? Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix()
                                      : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d t = v * dt;  // first order in dt for the coupling term
  for (auto& p : points) p = R.transpose() * (p - t);
}

TEST(PointServo, ZeroErrorGivesZeroTwist) {
  PointServo servo(1.0);
  const auto p = grid();
  const auto out = servo.compute(p, p);
  EXPECT_LT(out.twist.norm(), 1e-12);
  EXPECT_EQ(out.errorNorm, 0.0);
  EXPECT_EQ(out.featureCount, p.size());
}

TEST(PointServo, TranslationErrorGivesLambdaTimesError) {
  for (double lambda : {1.0, 2.5}) {
    PointServo servo(lambda);
    const auto desired = grid();
    auto current = desired;
    const Eigen::Vector3d d(0.01, -0.02, 0.03);
    for (auto& p : current) p += d;  // e_i = d for every feature
    const auto out = servo.compute(current, desired);
    // v_c = −λ L⁺ e with L = [−I  [p]×]: the camera moves by +λ·d, no rotation.
    EXPECT_LT((out.twist.head<3>() - lambda * d).norm(), 1e-9);
    EXPECT_LT(out.twist.tail<3>().norm(), 1e-9);
    EXPECT_NEAR(out.errorNorm, d.norm(), 1e-12);  // RMS per feature
  }
}

TEST(PointServo, ErrorNormDefinitions) {
  const std::vector<Eigen::Vector3d> a = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const std::vector<Eigen::Vector3d> b = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0.004, 0, 1}};
  EXPECT_NEAR(PointServo::errorNorm(b, a, ServoErrorNorm::RmsPerFeature), 0.002, 1e-12);
  EXPECT_NEAR(PointServo::errorNorm(b, a, ServoErrorNorm::MaxPerFeature), 0.004, 1e-12);
  EXPECT_NEAR(PointServo::errorNorm(b, a, ServoErrorNorm::Euclidean), 0.004, 1e-12);
}

TEST(PointServo, ClosedLoopConvergesExponentially) {
  const auto desired = grid();
  auto current = desired;
  // Offset the camera: rotate 10° and translate, then servo back.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.17, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()).toRotationMatrix();
  for (auto& p : current) p = R * p + Eigen::Vector3d(0.03, -0.01, 0.05);
  PointServo servo(1.0);
  const double dt = 0.01;
  const double e0 = servo.compute(current, desired).errorNorm;
  double e1 = 0.0;
  for (int k = 0; k < 100; ++k) {  // 1 s
    const auto out = servo.compute(current, desired);
    moveCamera(current, out.twist, dt);
    e1 = out.errorNorm;
  }
  // ė = −λ e for a perfect L: after 1 s, e ≈ e0·exp(−1).
  EXPECT_NEAR(e1 / e0, std::exp(-1.0), 0.05);
  for (int k = 0; k < 1000; ++k) moveCamera(current, servo.compute(current, desired).twist, dt);
  EXPECT_LT(PointServo::errorNorm(current, desired, ServoErrorNorm::MaxPerFeature), 1e-4);
}

TEST(PointServo, FeatureCountMayChangeBetweenSteps) {
  PointServo servo(1.0);
  auto desired = grid();
  auto current = desired;
  for (auto& p : current) p.x() += 0.01;
  EXPECT_EQ(servo.compute(current, desired).featureCount, 25u);
  current.resize(10);
  desired.resize(10);
  const auto out = servo.compute(current, desired);
  EXPECT_EQ(out.featureCount, 10u);
  EXPECT_NEAR(out.twist[0], 0.01, 1e-9);
  current.resize(2);
  desired.resize(2);
  EXPECT_EQ(servo.compute(current, desired).twist.norm(), 0.0);  // < 3 features: stop
}

}  // namespace

namespace {

// The planar-arm case: the camera may translate along x and y and turn about z only.
Eigen::Matrix<double, 6, Eigen::Dynamic> planarBasis() {
  Eigen::Matrix<double, 6, Eigen::Dynamic> b = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 3);
  b(0, 0) = 1.0;  // v_x
  b(1, 1) = 1.0;  // v_y
  b(5, 2) = 1.0;  // ω_z
  return b;
}

TEST(PointServo, ReducedBasisMovesOnlyWithinItAndConverges) {
  PointServo servo(1.0, ServoErrorNorm::ReachableRms);
  servo.setTwistBasis(planarBasis());
  const auto desired = grid();
  // The current view: off by a reachable motion (x, y, a turn about z) and an unreachable one
  // (along z, i.e. the optical axis, and a tilt about x).
  std::vector<Eigen::Vector3d> current = desired;
  Eigen::Matrix<double, 6, 1> offset;
  offset << 0.01, -0.008, 0.006, 0.03, 0.0, 0.05;
  moveCamera(current, offset, 1.0);
  double firstReachable = 0.0;
  for (int k = 0; k < 400; ++k) {
    const auto out = servo.compute(current, desired);
    EXPECT_NEAR(out.twist[2], 0.0, 1e-12);  // v_z, ω_x, ω_y: not in the basis
    EXPECT_NEAR(out.twist[3], 0.0, 1e-12);
    EXPECT_NEAR(out.twist[4], 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(out.errorNorm, out.reachableErrorNorm);
    if (k == 0) firstReachable = out.reachableErrorNorm;
    moveCamera(current, out.twist, 0.02);
  }
  const auto last = servo.compute(current, desired);
  // The reachable part has gone; what is left is the unreachable offset (~ the 6 mm along z).
  EXPECT_GT(firstReachable, 5e-3);
  EXPECT_LT(last.reachableErrorNorm, 1e-4);
  EXPECT_GT(PointServo::errorNorm(current, desired, ServoErrorNorm::RmsPerFeature), 4e-3);
}

TEST(PointServo, ErrorOutsideTheBasisIsNotReachable) {
  PointServo servo(1.0, ServoErrorNorm::ReachableRms);
  servo.setTwistBasis(planarBasis());
  const auto desired = grid();
  std::vector<Eigen::Vector3d> current = desired;
  for (auto& p : current) p.z() += 0.004;  // only along z: no x, y or z-turn motion reduces it
  const auto out = servo.compute(current, desired);
  EXPECT_LT(out.reachableErrorNorm, 1e-9);
  EXPECT_LT(out.twist.norm(), 1e-9);
  // Without a basis the same error is all reachable (the camera can move along z).
  PointServo full(1.0, ServoErrorNorm::ReachableRms);
  const auto all = full.compute(current, desired);
  EXPECT_NEAR(all.reachableErrorNorm, 0.004, 1e-9);
}

TEST(PointServo, RejectsABadTwistBasis) {
  PointServo servo;
  Eigen::Matrix<double, 6, Eigen::Dynamic> dependent = planarBasis();
  dependent.col(2) = dependent.col(0);
  EXPECT_THROW(servo.setTwistBasis(dependent), std::invalid_argument);
  Eigen::Matrix<double, 6, Eigen::Dynamic> nan = planarBasis();
  nan(0, 0) = std::nan("");
  EXPECT_THROW(servo.setTwistBasis(nan), std::invalid_argument);
}

}  // namespace
