// The offline target image of a grasp configuration (docs/method.md §4): colour, depth (m) and
// intrinsics, stored per object in resources/targets/<object>.hvt; loading validates sizes and
// intrinsics.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <optional>
#include <string>

namespace handover::core {

struct TargetImage {
  vpImage<vpRGBa> color;
  vpImage<float> depth;  // m along the optical axis; 0 = no depth
  vpCameraParameters intrinsics;
};

// What the live camera requires of a target (optional: checked when given).
struct TargetExpectation {
  unsigned int width = 0;
  unsigned int height = 0;
  std::optional<vpCameraParameters> intrinsics;
  double intrinsicsTolerance = 1e-3;  // relative, on px, py, u0, v0
};

inline constexpr unsigned int kTargetMinSide = 64;
inline constexpr unsigned int kTargetMaxSide = 4096;

// Binary format "HVTARGET" v1: header (size, px, py, u0, v0), RGB8 rows, depth as uint16 in
// 0.1 mm (0 = no depth). Throws std::runtime_error naming the file, what is wrong and what is
// allowed.
void saveTargetImage(const std::string& path, const TargetImage& target);
TargetImage loadTargetImage(const std::string& path,
                            const std::optional<TargetExpectation>& expected = std::nullopt);

}  // namespace handover::core
