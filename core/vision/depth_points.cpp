// Depth sampling and back-projection for the 3-D point features.
#include "core/vision/depth_points.hpp"

#include <algorithm>
#include <cmath>

namespace handover::core {

std::optional<Eigen::Vector3d> pointFromDepth(const vpImage<float>& depth,
                                              const vpCameraParameters& intrinsics, double u,
                                              double v, const DepthSampling& sampling) {
  if (!std::isfinite(u) || !std::isfinite(v)) return std::nullopt;
  const int w = static_cast<int>(depth.getWidth());
  const int h = static_cast<int>(depth.getHeight());
  const int j0 = static_cast<int>(std::floor(u));
  const int i0 = static_cast<int>(std::floor(v));
  if (j0 < 0 || i0 < 0 || j0 + 1 >= w || i0 + 1 >= h) return std::nullopt;
  const float d00 = depth[i0][j0];
  const float d01 = depth[i0][j0 + 1];
  const float d10 = depth[i0 + 1][j0];
  const float d11 = depth[i0 + 1][j0 + 1];
  const float lo = std::min({d00, d01, d10, d11});
  const float hi = std::max({d00, d01, d10, d11});
  if (!std::isfinite(lo) || !std::isfinite(hi)) return std::nullopt;
  if (lo < sampling.minDepth || hi > sampling.maxDepth || hi - lo > sampling.maxSpread) {
    return std::nullopt;
  }
  const double a = u - j0;
  const double b = v - i0;
  const double z = (1 - b) * ((1 - a) * d00 + a * d01) + b * ((1 - a) * d10 + a * d11);
  const double x = (u - intrinsics.get_u0()) / intrinsics.get_px() * z;
  const double y = (v - intrinsics.get_v0()) / intrinsics.get_py() * z;
  return Eigen::Vector3d(x, y, z);
}

std::optional<Eigen::Vector2d> projectPoint(const vpCameraParameters& intrinsics,
                                            const Eigen::Vector3d& p) {
  if (!(p.z() > 1e-6)) return std::nullopt;
  return Eigen::Vector2d(intrinsics.get_u0() + intrinsics.get_px() * p.x() / p.z(),
                         intrinsics.get_v0() + intrinsics.get_py() * p.y() / p.z());
}

}  // namespace handover::core
