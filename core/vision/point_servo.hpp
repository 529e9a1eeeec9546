// The 3-D point servo of Eq. 4, v_c = −λ·L⁺·e with e = s − s*(t) (Eq. 1), built on ViSP's
// vpFeaturePoint3D features and vpServo (eye-in-hand, interaction matrix at the current points).
// A robot that can move the camera only along some directions (e.g. the planar simulated arm)
// gives them as a twist basis B (6×n): then q̇ = −λ·(L·B)⁺·e (vpServo's L·cVe·eJe form with
// eJe = B) and v_c = B·q̇, the best reachable motion instead of a projected full twist.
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

// How ‖e‖ is reported (docs/method.md §4: "tunable norm definition"); compared against ε_v.
enum class ServoErrorNorm : std::uint8_t {
  RmsPerFeature,  // sqrt(Σ‖p_i − p*_i‖² / N_f): independent of N_f (default)
  MaxPerFeature,  // max_i ‖p_i − p*_i‖
  Euclidean,      // ‖e‖ over the whole 3·N_f vector
  ReachableRms,  // RMS per feature of the part of e the robot can reduce, (L·B)(L·B)⁺·e: with a
                 // reduced basis the rest is estimation error no motion removes (planar world)
};

struct ServoOutput {
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();  // v_c (v, ω), camera
  double errorNorm = 0.0;                                                   // ‖e‖, m
  double reachableErrorNorm = 0.0;  // RMS per feature of (L·B)(L·B)⁺·e, m (B = I: all of e)
  std::size_t featureCount = 0;     // N_f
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
  // B, camera twists (v, ω) per unit of each available motion (columns, 1 ≤ n ≤ 6); an empty
  // matrix means all six. Throws std::invalid_argument for a non-finite or rank-deficient B.
  void setTwistBasis(const Eigen::Matrix<double, 6, Eigen::Dynamic>& basis);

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
  Eigen::Matrix<double, 6, Eigen::Dynamic> basis_;  // empty: all six camera DoFs
  std::unique_ptr<vpServo> task_;
  std::vector<std::unique_ptr<vpFeaturePoint3D>> features_;  // s
  std::vector<std::unique_ptr<vpFeaturePoint3D>> desired_;   // s*(t)
  std::size_t taskCount_ = 0;
};

}  // namespace handover::core
