// An RGB-D camera's calibration in a text format of our own: the colour and depth streams'
// pinhole intrinsics, the depth unit, and the depth camera's pose in the colour camera's frame —
// what registering depth to colour needs (depth_registration.hpp). Format, one item per line,
// '#' starts a comment:
//
//   handover-studio rgbd-calibration 1
//   color WIDTH HEIGHT FX FY CX CY          # pixels
//   depth WIDTH HEIGHT FX FY CX CY          # or: depth aligned  (already registered to colour)
//   depth_unit METRES                       # one raw depth step, e.g. 0.001 (Z16 in mm)
//   depth_to_color R11 R12 R13 R21 R22 R23 R31 R32 R33 TX TY TZ   # p_color = R·p_depth + t, m
//
// `depth_to_color` is left out when the depth is aligned. Errors name the file, the line and
// what is allowed.
#pragma once

#include <Eigen/Core>
#include <string>

namespace handover::drivers::camera {

struct PinholeIntrinsics {
  int width = 0, height = 0;  // pixels
  double fx = 0.0, fy = 0.0;  // pixels
  double cx = 0.0, cy = 0.0;  // pixels
};

struct RgbdCalibration {
  PinholeIntrinsics color;
  PinholeIntrinsics depth;    // = color when aligned
  bool depthAligned = false;  // the depth stream is already registered to colour
  double depthUnit = 0.001;   // m per raw depth step
  Eigen::Matrix3d depthToColorRotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d depthToColorTranslation = Eigen::Vector3d::Zero();  // m

  // Throws std::runtime_error "FILE:LINE: what is wrong (what is allowed)".
  static RgbdCalibration load(const std::string& path);
  static RgbdCalibration parse(const std::string& text, const std::string& source);
  // The text of this calibration in the format above (parse(format()) gives it back).
  std::string format() const;
};

}  // namespace handover::drivers::camera
