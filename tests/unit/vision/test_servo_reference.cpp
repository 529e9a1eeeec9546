// Tests of the Eq. 5 time-varying reference: e(0) = 0, T(t_f) reached, shortest-arc slerp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/vision/servo_reference.hpp"

namespace {

using handover::core::RigidTransform;
using handover::core::ServoReference;

constexpr double kDeg = std::numbers::pi / 180.0;

RigidTransform makeFinal(double angleDeg, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  RigidTransform T;
  T.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angleDeg * kDeg, axis.normalized()));
  T.translation = t;
  return T;
}

std::vector<Eigen::Vector3d> somePoints() {
  return {{0.01, 0.02, 0.3}, {-0.04, 0.01, 0.32}, {0.03, -0.05, 0.28}, {0.0, 0.0, 0.35}};
}

TEST(ServoReference, StartsAtIdentitySoInitialErrorIsZero) {
  ServoReference ref;
  ref.start(makeFinal(40.0, {0, 1, 0}, {0.1, -0.05, 0.2}), 3.0, 10.0);
  const auto p0 = somePoints();
  std::vector<Eigen::Vector3d> desired(p0.size());
  ref.desiredPoints(p0, 10.0, desired);  // t = t0
  for (std::size_t i = 0; i < p0.size(); ++i)
    EXPECT_EQ(desired[i], p0[i]);  // e(0) = s(0) − s*(0) = 0
  EXPECT_FALSE(ref.ended(10.0));
  EXPECT_DOUBLE_EQ(ref.phase(9.0), 0.0);
}

TEST(ServoReference, ReachesTheFitAtTf) {
  const RigidTransform final = makeFinal(40.0, {0.2, 1, 0}, {0.1, -0.05, 0.2});
  ServoReference ref;
  ref.start(final, 2.5, 1.0);
  const auto p0 = somePoints();
  std::vector<Eigen::Vector3d> desired(p0.size());
  for (double t : {3.5, 4.0, 100.0}) {  // t0 + t_f and after: stays at T(t_f)
    ref.desiredPoints(p0, t, desired);
    for (std::size_t i = 0; i < p0.size(); ++i) {
      EXPECT_LT((desired[i] - final.apply(p0[i])).norm(), 1e-12);
    }
    EXPECT_TRUE(ref.ended(t));
  }
  EXPECT_FALSE(ref.ended(3.49));
}

TEST(ServoReference, TranslationLinearRotationConstantRate) {
  const RigidTransform final = makeFinal(60.0, {1, 1, 0}, {0.2, 0.0, -0.1});
  ServoReference ref;
  ref.start(final, 2.0, 0.0);
  for (double tau : {0.1, 0.25, 0.5, 0.8}) {
    const RigidTransform T = ref.at(tau * 2.0);
    EXPECT_LT((T.translation - tau * final.translation).norm(), 1e-12);
    EXPECT_NEAR(T.rotation.angularDistance(Eigen::Quaterniond::Identity()), tau * 60.0 * kDeg,
                1e-9);
    // the rotation axis is the final one (slerp stays on the great circle)
    const Eigen::AngleAxisd aa(T.rotation);
    EXPECT_LT((aa.axis() - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-9);
  }
}

TEST(ServoReference, SlerpTakesTheShortestArc) {
  // 200° about z is the same rotation as −160°: halfway must be −80°, never +100°.
  ServoReference ref;
  ref.start(makeFinal(200.0, {0, 0, 1}, Eigen::Vector3d::Zero()), 1.0, 0.0);
  const RigidTransform half = ref.at(0.5);
  EXPECT_NEAR(half.rotation.angularDistance(Eigen::Quaterniond::Identity()), 80.0 * kDeg, 1e-9);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(-80.0 * kDeg, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(half.rotation.angularDistance(expected), 0.0, 1e-9);

  // The same rotation given with the opposite quaternion sign gives the same path.
  RigidTransform negated = makeFinal(30.0, {0, 1, 0}, Eigen::Vector3d::Zero());
  negated.rotation.coeffs() = -negated.rotation.coeffs();
  ref.start(negated, 1.0, 0.0);
  EXPECT_NEAR(ref.at(0.5).rotation.angularDistance(Eigen::Quaterniond::Identity()), 15.0 * kDeg,
              1e-9);
}

TEST(ServoReference, RejectsNonPositiveDuration) {
  ServoReference ref;
  EXPECT_THROW(ref.start(RigidTransform{}, 0.0, 0.0), std::invalid_argument);
  EXPECT_FALSE(ref.started());
  EXPECT_TRUE(ref.at(1.0).translation.isZero());  // not started: identity
}

}  // namespace
