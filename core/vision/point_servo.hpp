// The 3-D point servo of Eq. 4, v_c = −λ·L⁺·e with e = s − s*(t) (Eq. 1), built on ViSP's
// vpFeaturePoint3D features and vpServo (eye-in-hand, interaction matrix at the current points).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

class vpServo;
class vpFeaturePoint3D;

namespace handover::core {

// How ‖e‖ is reported (SPEC §4: "tunable norm definition"); compared against ε_v.
enum class ServoErrorNorm : std::uint8_t {
  RmsPerFeature,  // sqrt(Σ‖p_i − p*_i‖² / N_f): independent of N_f (default)
  MaxPerFeature,  // max_i ‖p_i − p*_i‖
  Euclidean,      // ‖e‖ over the whole 3·N_f vector
};

struct ServoOutput {
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();  // v_c (v, ω), camera
  double errorNorm = 0.0;                                                   // ‖e‖, m
  std::size_t featureCount = 0;                                             // N_f
};

class PointServo {
 public:
  explicit PointServo(double gain = 1.0, ServoErrorNorm norm = ServoErrorNorm::RmsPerFeature);
  ~PointServo();
  PointServo(const PointServo&) = delete;
  PointServo& operator=(const PointServo&) = delete;

  double gain() const { return gain_; }
  void setGain(double lambda);  // λ > 0 (Eq. 4)
  void setErrorNorm(ServoErrorNorm norm) { norm_ = norm; }

  // One Eq. 4 step: s = current points, s* = desired points (camera frame, m). Rebuilds the
  // ViSP task only when N_f changes; s* is updated every call (time-varying reference). Fewer
  // than 3 points or a size mismatch → zero twist.
  ServoOutput compute(std::span<const Eigen::Vector3d> current,
                      std::span<const Eigen::Vector3d> desired);

  static double errorNorm(std::span<const Eigen::Vector3d> current,
                          std::span<const Eigen::Vector3d> desired, ServoErrorNorm norm);

 private:
  void rebuildTask(std::size_t count);

  double gain_;
  ServoErrorNorm norm_;
  std::unique_ptr<vpServo> task_;
  std::vector<std::unique_ptr<vpFeaturePoint3D>> features_;  // s
  std::vector<std::unique_ptr<vpFeaturePoint3D>> desired_;   // s*(t)
  std::size_t taskCount_ = 0;
};

}  // namespace handover::core
