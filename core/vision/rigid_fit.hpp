// Rigid fit of Eq. 6 (Ceres over a position and a unit quaternion) and the outlier removal of
// Eq. 7 (drop only the single largest residual and solve again while any exceeds ε_v).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <span>
#include <vector>

namespace handover::core {

// T = (R, t) acting on points: p' = R·p + t (the homogeneous T of Eqs. 5–6).
struct RigidTransform {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
  Eigen::Matrix4d matrix() const;
  RigidTransform inverse() const;
};

struct RigidFitOptions {
  double inlierThreshold = 0.002;  // ε_v (Eq. 7), m
  std::size_t minPoints = 4;       // never remove below this many features
  int maxSolverIterations = 100;
};

struct RigidFitResult {
  RigidTransform transform;          // T(t_f) of Eq. 6 over the inliers
  std::vector<std::size_t> inliers;  // indices into the input, ascending
  std::vector<std::size_t> removed;  // indices into the input, in removal order (Eq. 7)
  double maxResidual = 0.0;          // max_i ‖T·p_i(0) − p*_i‖ over the inliers, m
  double rmsResidual = 0.0;          // m
  int solves = 0;                    // number of Eq. 6 solves
  bool converged = false;            // every inlier residual ≤ ε_v with ≥ minPoints inliers
};

// Eq. 6: argmin_T ½ Σ ‖T·source_i − target_i‖². Sizes must match and be ≥ 3, else
// std::invalid_argument. Starts from `initial` (identity rotation and the centroid offset if
// omitted).
RigidTransform fitRigidTransform(std::span<const Eigen::Vector3d> source,
                                 std::span<const Eigen::Vector3d> target);
RigidTransform fitRigidTransform(std::span<const Eigen::Vector3d> source,
                                 std::span<const Eigen::Vector3d> target,
                                 const RigidTransform& initial, int maxIterations = 100);

// Eq. 6 + Eq. 7: solve; while some residual exceeds ε_v remove only the largest and solve again
// (warm-started), until all residuals are ≤ ε_v or only minPoints remain.
RigidFitResult fitRigidTransformRobust(std::span<const Eigen::Vector3d> source,
                                       std::span<const Eigen::Vector3d> target,
                                       const RigidFitOptions& options = {});

}  // namespace handover::core
