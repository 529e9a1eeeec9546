// Depth-to-colour registration (depth_registration.hpp).
#include "drivers/camera/depth_registration.hpp"

#include <cmath>

namespace handover::drivers::camera {

DepthRegistration::DepthRegistration(const RgbdCalibration& calibration)
    : calibration_(calibration) {
  const PinholeIntrinsics& d = calibration_.depth;
  rayX_.resize(static_cast<std::size_t>(d.width));
  rayY_.resize(static_cast<std::size_t>(d.height));
  for (int u = 0; u < d.width; ++u)
    rayX_[static_cast<std::size_t>(u)] = static_cast<float>((u - d.cx) / d.fx);
  for (int v = 0; v < d.height; ++v)
    rayY_[static_cast<std::size_t>(v)] = static_cast<float>((v - d.cy) / d.fy);
}

void DepthRegistration::apply(const std::uint16_t* raw, vpImage<float>& out) const {
  const PinholeIntrinsics& c = calibration_.color;
  const PinholeIntrinsics& d = calibration_.depth;
  if (out.getWidth() != static_cast<unsigned>(c.width) ||
      out.getHeight() != static_cast<unsigned>(c.height)) {
    out.resize(static_cast<unsigned>(c.height), static_cast<unsigned>(c.width));
  }
  const auto unit = static_cast<float>(calibration_.depthUnit);
  float* target = out.bitmap;
  const std::size_t pixels = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  if (calibration_.depthAligned) {
    for (std::size_t i = 0; i < pixels; ++i) target[i] = static_cast<float>(raw[i]) * unit;
    return;
  }
  for (std::size_t i = 0; i < pixels; ++i) target[i] = 0.0f;
  const Eigen::Matrix3f R = calibration_.depthToColorRotation.cast<float>();
  const Eigen::Vector3f t = calibration_.depthToColorTranslation.cast<float>();
  const auto fx = static_cast<float>(c.fx), fy = static_cast<float>(c.fy);
  const auto cx = static_cast<float>(c.cx), cy = static_cast<float>(c.cy);
  for (int v = 0; v < d.height; ++v) {
    const float y = rayY_[static_cast<std::size_t>(v)];
    const std::uint16_t* row =
        raw + static_cast<std::size_t>(v) * static_cast<std::size_t>(d.width);
    for (int u = 0; u < d.width; ++u) {
      if (row[u] == 0) continue;
      const float z = static_cast<float>(row[u]) * unit;
      const Eigen::Vector3f p =
          R * Eigen::Vector3f(rayX_[static_cast<std::size_t>(u)] * z, y * z, z) + t;
      if (!(p.z() > 0.0f)) continue;
      // Bounds in floating point first: a point just in front of the camera projects far out.
      const float fu = std::round(fx * p.x() / p.z() + cx);
      const float fv = std::round(fy * p.y() / p.z() + cy);
      if (!(fu >= 0.0f) || !(fv >= 0.0f) || fu >= static_cast<float>(c.width) ||
          fv >= static_cast<float>(c.height)) {
        continue;
      }
      const int cu = static_cast<int>(fu), cv = static_cast<int>(fv);
      float& cell = target[static_cast<std::size_t>(cv) * static_cast<std::size_t>(c.width) +
                           static_cast<std::size_t>(cu)];
      if (cell == 0.0f || p.z() < cell) cell = p.z();
    }
  }
}

}  // namespace handover::drivers::camera
