// docs/method.md §6 checked live, the core part: the fingertips' force bias and noise over a window
// of samples (successive differences: a slowly changing load does not count as noise), and the
// noise σ_g that is left on the guards' f_z^w and f_pull — checked against the grasp estimator's
// own guard filter —, and the check's verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/estimation/grasp_estimator.hpp"
#include "core/estimation/sensor_noise.hpp"

namespace handover::core {
namespace {

TEST(SensorNoise, BiasAndNoiseOfEachComponentWhileTheLoadDrifts) {
  constexpr int kWindow = 400;
  SensorNoiseEstimator estimator(kWindow);
  std::mt19937 rng(3);
  const Eigen::Vector3d sigma0(0.2, 0.3, 0.5), sigma1(0.1, 0.4, 0.25);
  const Eigen::Vector3d bias0(0.05, -0.1, 0.3), bias1(-0.2, 0.0, 0.15);
  std::normal_distribution<double> n01(0.0, 1.0);
  Eigen::Vector3d mean0 = Eigen::Vector3d::Zero(), mean1 = Eigen::Vector3d::Zero();
  for (int k = 0; k < kWindow + 50; ++k) {
    // A load that ramps by 2 N over the window (an arm moving, an object held) under the noise.
    const double drift = 2.0 * k / kWindow;
    Wrench f0, f1;
    for (int a = 0; a < 3; ++a) {
      f0.force[a] = bias0[a] + drift + sigma0[a] * n01(rng);
      f1.force[a] = bias1[a] - drift + sigma1[a] * n01(rng);
    }
    if (k < kWindow) {
      mean0 += f0.force / kWindow;
      mean1 += f1.force / kWindow;
    }
    EXPECT_EQ(estimator.estimate().ready, k >= kWindow) << k;
    estimator.add(f0, f1);  // ignored once the window is full
  }
  const SensorNoiseEstimate& e = estimator.estimate();
  EXPECT_EQ(e.samples, kWindow);
  for (int a = 0; a < 3; ++a) {
    // The successive-difference σ has a relative sampling error ≈ 1/√n ≈ 5 %.
    EXPECT_NEAR(e.forceSigma[0][a], sigma0[a], 0.12 * sigma0[a]) << a;
    EXPECT_NEAR(e.forceSigma[1][a], sigma1[a], 0.12 * sigma1[a]) << a;
    EXPECT_NEAR(e.forceBias[0][a], mean0[a], 1e-12);  // the window's mean
    EXPECT_NEAR(e.forceBias[1][a], mean1[a], 1e-12);
  }
  EXPECT_DOUBLE_EQ(e.largestForceSigma,
                   std::max(e.forceSigma[0].maxCoeff(), e.forceSigma[1].maxCoeff()));
  EXPECT_NEAR(e.largestForceSigma, 0.5, 0.06);
  estimator.reset(10);
  EXPECT_FALSE(estimator.estimate().ready);
  EXPECT_EQ(estimator.estimate().samples, 0);
}

// σ_g = √2·σ_f·√(α/(2 − α)) is the spread of what the guards read: the grasp estimator's
// low-passed f_pull and f_z^w of a still object held with fingertip noise σ_f on each component.
TEST(SensorNoise, GuardSignalNoiseIsTheSpreadOfTheEstimatorsGuardLoad) {
  static const LimitSurfaceCurves curves(4.0);
  GraspEstimatorParameters p;
  p.friction = ContactFriction{0.85, 1.83e-3, 0.254, 3.47e8, 0.03};
  p.fingerOffset = 0.05;
  GraspEstimator estimator(curves, p);
  Eigen::Matrix3d side;  // grasp y along world x (the pull), grasp z along world y, x down
  side.col(0) = Eigen::Vector3d(0, 0, -1);
  side.col(1) = Eigen::Vector3d(1, 0, 0);
  side.col(2) = Eigen::Vector3d(0, 1, 0);
  constexpr double kSigma = 0.4, kPeriod = 0.002;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, kSigma);
  double pullSum = 0.0, pullSquares = 0.0, zSum = 0.0, zSquares = 0.0;
  int n = 0;
  for (int k = 0; k < 60000; ++k) {
    Wrench f0, f1;
    f0.force = Eigen::Vector3d(1.4 + noise(rng), noise(rng), 6.0 + noise(rng));
    f1.force = Eigen::Vector3d(-1.4 + noise(rng), noise(rng), 6.0 + noise(rng));
    const GraspEstimate& e = estimator.step(f0, f1, side, kPeriod);
    if (k < 500) continue;  // the filter's start
    pullSum += e.guardLoad.pullForce;
    pullSquares += e.guardLoad.pullForce * e.guardLoad.pullForce;
    zSum += e.guardLoad.verticalForce;
    zSquares += e.guardLoad.verticalForce * e.guardLoad.verticalForce;
    ++n;
  }
  const double pullSpread = std::sqrt(pullSquares / n - (pullSum / n) * (pullSum / n));
  const double zSpread = std::sqrt(zSquares / n - (zSum / n) * (zSum / n));
  const double predicted = guardSignalNoise(kSigma, p.guardFilterTime, kPeriod);
  EXPECT_NEAR(predicted, kSigma * std::sqrt(2.0) * 0.196, 0.01);  // τ = 25 ms at 500 Hz
  EXPECT_NEAR(pullSpread, predicted, 0.1 * predicted);
  EXPECT_NEAR(zSpread, predicted, 0.1 * predicted);
  EXPECT_DOUBLE_EQ(guardSignalNoise(kSigma, 0.0, kPeriod), std::sqrt(2.0) * kSigma);  // no filter
}

// The verdict: nothing before the window ends; ψ_p refused when k_n·σ_g reaches it; otherwise the
// R2H band, once, when f_z,i^w is known; the first verdict stays; k_n = 0 measures only.
TEST(SensorNoise, ForceNoiseCheckRefusesTheFirstForceTheNoiseHides) {
  ControlParameters p;  // ψ_p 0.6 N, ν_w − ν_s = 0.48, k_n 3, T_n 0.2 s at 500 Hz: 100 samples
  std::mt19937 rng(11);
  const auto run = [&](ForceNoiseCheck& check, double sigma, int samples,
                       const ControlParameters& q) {
    std::normal_distribution<double> noise(0.0, sigma);
    for (int k = 0; k < samples; ++k) {
      Wrench f0, f1;
      for (int a = 0; a < 3; ++a) {
        f0.force[a] = noise(rng);
        f1.force[a] = noise(rng);
      }
      check.step(&f0, &f1, q, 0.002);
      check.step(nullptr, nullptr, q, 0.002);  // a tick without a fresh sample counts nothing
    }
  };
  ForceNoiseCheck loud;
  loud.reset(p);
  run(loud, 2.0, 99, p);
  EXPECT_EQ(loud.guardNoise(), 0.0);
  EXPECT_EQ(loud.refusal(), NoiseRefusal::None);
  run(loud, 2.0, 1, p);
  EXPECT_NEAR(loud.guardNoise(), guardSignalNoise(2.0, p.guardFilterTime, 0.002), 0.15);
  EXPECT_EQ(loud.refusal(), NoiseRefusal::PullThreshold);
  EXPECT_DOUBLE_EQ(loud.hiddenForce(), p.pullThreshold);
  EXPECT_DOUBLE_EQ(loud.limit(), p.noiseMargin * loud.guardNoise());
  loud.checkSharingBand(-0.5, p);
  EXPECT_EQ(loud.refusal(), NoiseRefusal::PullThreshold);  // the first verdict stays

  // 0.55 N: ψ_p passes (3σ_g ≈ 0.46 N), a 0.8 N weight's band (0.38 N) does not, a 2.8 N one's
  // does.
  ForceNoiseCheck light, heavy;
  light.reset(p);
  heavy.reset(p);
  light.checkSharingBand(-0.8, p);  // before the window: not yet checked
  EXPECT_FALSE(light.sharingBandChecked());
  run(light, 0.55, 100, p);
  run(heavy, 0.55, 100, p);
  EXPECT_EQ(light.refusal(), NoiseRefusal::None);
  light.checkSharingBand(-0.8, p);
  heavy.checkSharingBand(-2.8, p);
  EXPECT_EQ(light.refusal(), NoiseRefusal::SharingBand);
  EXPECT_NEAR(light.hiddenForce(), 0.48 * 0.8, 1e-12);
  EXPECT_EQ(heavy.refusal(), NoiseRefusal::None);

  ControlParameters off = p;
  off.noiseMargin = 0.0;
  ForceNoiseCheck unchecked;
  unchecked.reset(off);
  run(unchecked, 2.0, 100, off);
  unchecked.checkSharingBand(-0.1, off);
  EXPECT_GT(unchecked.guardNoise(), 0.4);
  EXPECT_EQ(unchecked.refusal(), NoiseRefusal::None);
}

}  // namespace
}  // namespace handover::core
