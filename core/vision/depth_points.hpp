// 3-D feature points from an aligned depth image and pinhole intrinsics (the p_i of Eq. 2):
// a pixel without valid depth (0, out of range, or on a depth edge) yields no point.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>

#include <Eigen/Core>

#include <optional>

namespace handover::core {

struct DepthSampling {
  float minDepth = 0.05f;  // m; below (and 0 = no depth) is invalid
  float maxDepth = 3.0f;   // m
  float maxSpread = 0.01f;  // m; max − min over the 2×2 interpolation cell (depth edge → invalid)
};

// Bilinear depth at sub-pixel (u, v) = (column, row), back-projected: X = (u − u0)/px·Z,
// Y = (v − v0)/py·Z. nullopt when the depth is not valid.
std::optional<Eigen::Vector3d> pointFromDepth(const vpImage<float>& depth,
                                              const vpCameraParameters& intrinsics, double u,
                                              double v, const DepthSampling& sampling = {});

// Pinhole projection of a camera-frame point to (u, v); nullopt behind the camera.
std::optional<Eigen::Vector2d> projectPoint(const vpCameraParameters& intrinsics,
                                            const Eigen::Vector3d& p);

}  // namespace handover::core
