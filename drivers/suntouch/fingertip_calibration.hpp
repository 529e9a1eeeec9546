// A fingertip's calibration: from its 25 bias-free taxel voltages to the 6-D contact wrench in the
// fingertip frame (force N, torque N·m; core/grasp/grasp_wrench.hpp), as a linear map or a small
// dense network (inputs min/max-scaled to [−1, 1], tanh hidden layers, linear output scaled back
// from [−1, 1] to each component's min/max) — the authors fit such a network per finger.
// The file format is ours, plain text (docs/hardware.md, "Fingertip calibration"):
//   handover-studio fingertip-calibration 1
//   finger <name>
//   model linear                    |  model network
//   row fx c1 … c25 offset  (×6)    |  input_min v1 … v25
//                                   |  input_max v1 … v25
//                                   |  layer tanh|linear <outputs> <inputs>
//                                   |    (<outputs> lines of <inputs> weights and a bias)
//                                   |  … (the last layer linear, 6 outputs)
//                                   |  output_min f1 … f6
//                                   |  output_max f1 … f6
// '#' starts a comment. Loading throws std::runtime_error naming the file, the line and what was
// expected; evaluate() allocates nothing (driver thread, 500 Hz).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/grasp/grasp_wrench.hpp"
#include "drivers/suntouch/taxel_frame.hpp"

namespace handover::drivers::suntouch {

class FingertipCalibration {
 public:
  enum class Model { Linear, Network };

  static FingertipCalibration load(const std::string& path);
  static FingertipCalibration parse(const std::string& text, const std::string& sourceName);
  // A linear map (6 × 25 coefficients and 6 offsets), for tests and hand-made calibrations.
  static FingertipCalibration linear(const Eigen::Matrix<double, 6, kTaxels>& coefficients,
                                     const Eigen::Matrix<double, 6, 1>& offsets);

  Model model() const { return model_; }
  const std::string& fingerName() const { return fingerName_; }

  core::Wrench evaluate(const TaxelVolts& volts) const;

 private:
  struct Layer {
    bool tanh = true;
    Eigen::MatrixXd weights;  // outputs × inputs
    Eigen::VectorXd bias;
  };

  Model model_ = Model::Linear;
  std::string fingerName_;
  Eigen::Matrix<double, 6, kTaxels> linear_ = Eigen::Matrix<double, 6, kTaxels>::Zero();
  Eigen::Matrix<double, 6, 1> offsets_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, kTaxels, 1> inputMin_, inputMax_;
  Eigen::Matrix<double, 6, 1> outputMin_, outputMax_;
  std::vector<Layer> layers_;
  mutable std::vector<Eigen::VectorXd> activations_;  // one per layer, sized at load
};

}  // namespace handover::drivers::suntouch
