// Ceres implementation of the Eq. 6 rigid fit and the Eq. 7 single-feature removal loop.
#include "core/vision/rigid_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handover::core {

Eigen::Matrix4d RigidTransform::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

RigidTransform RigidTransform::inverse() const {
  RigidTransform inv;
  inv.rotation = rotation.conjugate();
  inv.translation = -(inv.rotation * translation);
  return inv;
}

namespace {

// One term of Eq. 6: r = R(q)·p_i(0) + t − p*_i; q in Eigen's (x, y, z, w) memory order.
struct PointResidual {
  Eigen::Vector3d source;
  Eigen::Vector3d target;

  template <typename T>
  bool operator()(const T* q, const T* t, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(q);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> translation(t);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = rotation * source.cast<T>() + translation - target.cast<T>();
    return true;
  }
};

void checkSizes(std::span<const Eigen::Vector3d> source, std::span<const Eigen::Vector3d> target) {
  if (source.size() != target.size()) {
    throw std::invalid_argument("rigid fit (Eq. 6): " + std::to_string(source.size()) +
                                " source points but " + std::to_string(target.size()) +
                                " target points; the counts must match");
  }
  if (source.size() < 3) {
    throw std::invalid_argument("rigid fit (Eq. 6): " + std::to_string(source.size()) +
                                " point pairs; at least 3 are needed");
  }
}

RigidTransform centroidGuess(std::span<const Eigen::Vector3d> source,
                             std::span<const Eigen::Vector3d> target) {
  Eigen::Vector3d cs = Eigen::Vector3d::Zero();
  Eigen::Vector3d ct = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < source.size(); ++i) {
    cs += source[i];
    ct += target[i];
  }
  RigidTransform guess;
  guess.translation = (ct - cs) / static_cast<double>(source.size());
  return guess;
}

ceres::Solver::Options solverOptions(int maxIterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = maxIterations;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  return options;
}

// Parameter blocks of T: quaternion (x, y, z, w) on the unit sphere and position.
struct Parameters {
  double q[4];
  double t[3];

  explicit Parameters(const RigidTransform& initial) {
    const Eigen::Quaterniond n = initial.rotation.normalized();
    q[0] = n.x();
    q[1] = n.y();
    q[2] = n.z();
    q[3] = n.w();
    t[0] = initial.translation.x();
    t[1] = initial.translation.y();
    t[2] = initial.translation.z();
  }
  RigidTransform transform() const {
    RigidTransform out;
    out.rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    out.translation = Eigen::Vector3d(t[0], t[1], t[2]);
    return out;
  }
};

ceres::ResidualBlockId addResidual(ceres::Problem& problem, Parameters& p,
                                   const Eigen::Vector3d& source, const Eigen::Vector3d& target) {
  auto* cost =
      new ceres::AutoDiffCostFunction<PointResidual, 3, 4, 3>(new PointResidual{source, target});
  return problem.AddResidualBlock(cost, nullptr, p.q, p.t);
}

}  // namespace

RigidTransform fitRigidTransform(std::span<const Eigen::Vector3d> source,
                                 std::span<const Eigen::Vector3d> target) {
  checkSizes(source, target);
  return fitRigidTransform(source, target, centroidGuess(source, target));
}

RigidTransform fitRigidTransform(std::span<const Eigen::Vector3d> source,
                                 std::span<const Eigen::Vector3d> target,
                                 const RigidTransform& initial, int maxIterations) {
  checkSizes(source, target);
  Parameters p(initial);
  ceres::Problem problem;
  for (std::size_t i = 0; i < source.size(); ++i) addResidual(problem, p, source[i], target[i]);
  problem.SetManifold(p.q, new ceres::EigenQuaternionManifold);
  ceres::Solver::Summary summary;
  ceres::Solve(solverOptions(maxIterations), &problem, &summary);
  return p.transform();
}

RigidFitResult fitRigidTransformRobust(std::span<const Eigen::Vector3d> source,
                                       std::span<const Eigen::Vector3d> target,
                                       const RigidFitOptions& options) {
  checkSizes(source, target);
  if (!(options.inlierThreshold > 0.0)) {
    throw std::invalid_argument("rigid fit (Eq. 7): inlierThreshold (ε_v) must be > 0");
  }
  const std::size_t n = source.size();
  const std::size_t minPoints = std::max<std::size_t>(options.minPoints, 3);

  Parameters p(centroidGuess(source, target));
  ceres::Problem::Options problemOptions;
  problemOptions.enable_fast_removal = true;  // the Eq. 7 loop removes one block per solve
  ceres::Problem problem(problemOptions);
  std::vector<ceres::ResidualBlockId> blocks(n);
  std::vector<bool> active(n, true);
  for (std::size_t i = 0; i < n; ++i) blocks[i] = addResidual(problem, p, source[i], target[i]);
  problem.SetManifold(p.q, new ceres::EigenQuaternionManifold);

  const ceres::Solver::Options solver = solverOptions(options.maxSolverIterations);
  RigidFitResult result;
  std::size_t activeCount = n;
  while (true) {
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);  // Eq. 6, warm-started from the last solution
    ++result.solves;
    const RigidTransform T = p.transform();
    double worst = -1.0;
    std::size_t worstIndex = 0;
    double sumSq = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!active[i]) continue;
      const double r = (T.apply(source[i]) - target[i]).norm();
      sumSq += r * r;
      if (r > worst) {
        worst = r;
        worstIndex = i;
      }
    }
    result.transform = T;
    result.maxResidual = worst;
    result.rmsResidual = std::sqrt(sumSq / static_cast<double>(activeCount));
    if (worst <= options.inlierThreshold) {  // Eq. 7 no longer holds: stop
      result.converged = true;
      break;
    }
    if (activeCount <= minPoints) break;  // cannot remove more: not converged
    // Eq. 7 holds: remove only the feature with the largest residual.
    problem.RemoveResidualBlock(blocks[worstIndex]);
    active[worstIndex] = false;
    --activeCount;
    result.removed.push_back(worstIndex);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (active[i]) result.inliers.push_back(i);
  }
  return result;
}

}  // namespace handover::core
