// Tests of the Eq. 6 Ceres rigid fit and the Eq. 7 outlier removal loop.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/vision/rigid_fit.hpp"

namespace {

using handover::core::fitRigidTransform;
using handover::core::fitRigidTransformRobust;
using handover::core::RigidTransform;

constexpr double kDeg = std::numbers::pi / 180.0;

RigidTransform makeTransform(double angleDeg, const Eigen::Vector3d& axis,
                             const Eigen::Vector3d& t) {
  RigidTransform T;
  T.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angleDeg * kDeg, axis.normalized()));
  T.translation = t;
  return T;
}

double angleBetweenDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) / kDeg;
}

struct PointSet {
  std::vector<Eigen::Vector3d> source;
  std::vector<Eigen::Vector3d> target;
  std::set<std::size_t> outliers;
};

// Points on an object-sized cloud (10 cm) about 0.3 m in front of the camera; target = T·p plus
// isotropic noise σ; a fraction of the targets replaced by gross outliers (2–10 cm off).
PointSet makePoints(const RigidTransform& T, std::size_t n, double sigma, double outlierFraction,
                    unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> box(-0.05, 0.05);
  std::normal_distribution<double> noise(0.0, sigma);
  std::uniform_real_distribution<double> far(0.02, 0.10);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PointSet set;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(box(rng), box(rng), 0.3 + box(rng));
    set.source.push_back(p);
    set.target.push_back(T.apply(p) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  const auto count = static_cast<std::size_t>(std::round(outlierFraction * n));
  std::vector<std::size_t> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = i;
  std::shuffle(index.begin(), index.end(), rng);
  for (std::size_t k = 0; k < count; ++k) {
    Eigen::Vector3d dir(unit(rng), unit(rng), unit(rng));
    set.target[index[k]] += far(rng) * dir.normalized();
    set.outliers.insert(index[k]);
  }
  return set;
}

TEST(RigidFit, RecoversKnownTransformFromNoisyPoints) {
  const RigidTransform truth =
      makeTransform(25.0, Eigen::Vector3d(0.3, -1.0, 0.5), Eigen::Vector3d(0.03, -0.02, 0.05));
  const PointSet set = makePoints(truth, 100, 0.0003, 0.0, 7);
  const RigidTransform fit = fitRigidTransform(set.source, set.target);
  EXPECT_LT((fit.translation - truth.translation).norm(), 0.0005);
  EXPECT_LT(angleBetweenDeg(fit.rotation, truth.rotation), 0.1);
  EXPECT_NEAR(fit.rotation.norm(), 1.0, 1e-12);  // unit quaternion (manifold)
}

TEST(RigidFit, RecoversLargeRotation) {
  const RigidTransform truth =
      makeTransform(150.0, Eigen::Vector3d(1.0, 0.2, -0.4), Eigen::Vector3d(-0.1, 0.04, 0.2));
  const PointSet set = makePoints(truth, 60, 0.0003, 0.0, 11);
  const RigidTransform fit = fitRigidTransform(set.source, set.target);
  EXPECT_LT((fit.translation - truth.translation).norm(), 0.0005);
  EXPECT_LT(angleBetweenDeg(fit.rotation, truth.rotation), 0.1);
}

TEST(RigidFit, GrossOutliersBiasThePlainFit) {
  const RigidTransform truth =
      makeTransform(20.0, Eigen::Vector3d(0.0, 1.0, 0.2), Eigen::Vector3d(0.02, 0.01, -0.04));
  const PointSet set = makePoints(truth, 200, 0.0003, 0.2, 3);
  const RigidTransform fit = fitRigidTransform(set.source, set.target);
  // Without Eq. 7 the accuracy target is missed: the removal loop is needed.
  EXPECT_GT((fit.translation - truth.translation).norm(), 0.0005);
}

class RigidFitOutliers : public ::testing::TestWithParam<std::size_t> {};

TEST_P(RigidFitOutliers, RemovalLoopEndsWithOnlyInliersAndSameAccuracy) {
  const std::size_t n = GetParam();
  const RigidTransform truth =
      makeTransform(20.0, Eigen::Vector3d(0.0, 1.0, 0.2), Eigen::Vector3d(0.02, 0.01, -0.04));
  const PointSet set = makePoints(truth, n, 0.0003, 0.2, static_cast<unsigned>(n));
  const auto result = fitRigidTransformRobust(set.source, set.target);
  ASSERT_TRUE(result.converged);
  for (std::size_t i : result.inliers) EXPECT_EQ(set.outliers.count(i), 0u) << "outlier " << i;
  const std::set<std::size_t> removed(result.removed.begin(), result.removed.end());
  EXPECT_EQ(removed, set.outliers);  // exactly the outliers, no inlier lost
  EXPECT_EQ(result.inliers.size() + result.removed.size(), n);
  // Eq. 7: one feature removed per solve, then a final solve with every residual ≤ ε_v.
  EXPECT_EQ(result.solves, static_cast<int>(result.removed.size()) + 1);
  EXPECT_LE(result.maxResidual, 0.002);
  EXPECT_LT((result.transform.translation - truth.translation).norm(), 0.0005);
  EXPECT_LT(angleBetweenDeg(result.transform.rotation, truth.rotation), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Sizes, RigidFitOutliers, ::testing::Values(50u, 200u));

TEST(RigidFit, RemovesOnlyTheLargestResidualPerIteration) {
  // Two close mismatches: removing the worst lets the fit settle so the second one is still
  // detected on its own residual; inliers close to ε_v are not thrown away with it.
  const RigidTransform truth =
      makeTransform(10.0, Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.01));
  PointSet set = makePoints(truth, 40, 0.0001, 0.0, 5);
  set.target[3] += Eigen::Vector3d(0.05, 0.0, 0.0);
  set.target[17] += Eigen::Vector3d(0.0, 0.01, 0.0);
  const auto result = fitRigidTransformRobust(set.source, set.target);
  ASSERT_TRUE(result.converged);
  ASSERT_EQ(result.removed.size(), 2u);
  EXPECT_EQ(result.removed[0], 3u);
  EXPECT_EQ(result.removed[1], 17u);
  EXPECT_EQ(result.solves, 3);
}

TEST(RigidFit, NoOutliersMeansSingleSolve) {
  const RigidTransform truth =
      makeTransform(5.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.01, 0, 0));
  const PointSet set = makePoints(truth, 30, 0.0002, 0.0, 9);
  const auto result = fitRigidTransformRobust(set.source, set.target);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.solves, 1);
  EXPECT_TRUE(result.removed.empty());
  EXPECT_EQ(result.inliers.size(), 30u);
}

TEST(RigidFit, RejectsBadInput) {
  std::vector<Eigen::Vector3d> a(5, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> b(4, Eigen::Vector3d::Zero());
  EXPECT_THROW(fitRigidTransform(a, b), std::invalid_argument);
  std::vector<Eigen::Vector3d> two(2, Eigen::Vector3d::Zero());
  EXPECT_THROW(fitRigidTransformRobust(two, two), std::invalid_argument);
}

TEST(RigidFit, StopsAtMinimumPointsWhenNothingFits) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Vector3d> a;
  std::vector<Eigen::Vector3d> b;
  for (int i = 0; i < 12; ++i) {
    a.emplace_back(u(rng), u(rng), u(rng));
    b.emplace_back(u(rng), u(rng), u(rng));  // unrelated: no rigid transform fits
  }
  handover::core::RigidFitOptions options;
  options.minPoints = 6;
  const auto result = fitRigidTransformRobust(a, b, options);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.inliers.size(), 6u);
}

}  // namespace
