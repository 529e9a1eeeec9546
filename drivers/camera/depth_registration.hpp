// Depth-to-colour registration: every raw depth pixel back-projected with the depth camera's
// intrinsics, moved into the colour camera's frame (R, t of the calibration) and projected into
// the colour image; where two land on one colour pixel the nearer wins (a z-buffer). The result
// is the port's depth image: metres along the colour camera's optical axis, 0 where none landed.
// The rays are tabulated once; apply() allocates nothing once the output has its size.
#pragma once

#include <visp3/core/vpImage.h>

#include <cstdint>
#include <vector>

#include "drivers/camera/rgbd_calibration.hpp"

namespace handover::drivers::camera {

class DepthRegistration {
 public:
  explicit DepthRegistration(const RgbdCalibration& calibration);

  // `raw`: depth.width × depth.height raw steps, row by row (0 = no depth). `out` takes the
  // colour stream's size.
  void apply(const std::uint16_t* raw, vpImage<float>& out) const;

  const RgbdCalibration& calibration() const { return calibration_; }

 private:
  RgbdCalibration calibration_;
  std::vector<float> rayX_, rayY_;  // (u − cx)/fx and (v − cy)/fy of each depth pixel
};

}  // namespace handover::drivers::camera
