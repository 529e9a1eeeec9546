// vpServo + vpFeaturePoint3D implementation of the Eq. 4 control law with a time-varying s*.
#include "core/vision/point_servo.hpp"

#include <visp3/visual_features/vpFeaturePoint3D.h>
#include <visp3/vs/vpServo.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handover::core {

PointServo::PointServo(double gain, ServoErrorNorm norm)
    : gain_(gain), norm_(norm), task_(std::make_unique<vpServo>()) {
  setGain(gain);
}

PointServo::~PointServo() = default;

void PointServo::setGain(double lambda) {
  if (!(lambda > 0.0) || !std::isfinite(lambda)) {
    throw std::invalid_argument("point servo (Eq. 4): gain λ must be finite and > 0");
  }
  gain_ = lambda;
  taskCount_ = 0;  // the next compute() rebuilds the task with the new gain
}

void PointServo::setTwistBasis(const Eigen::Matrix<double, 6, Eigen::Dynamic>& basis) {
  if (basis.cols() > 6 || !basis.allFinite() ||
      (basis.cols() > 0 && Eigen::FullPivLU<Eigen::MatrixXd>(basis).rank() !=
                               static_cast<Eigen::Index>(basis.cols()))) {
    throw std::invalid_argument(
        "point servo (Eq. 4): the twist basis must have 1 to 6 finite, independent columns");
  }
  basis_ = basis;
  taskCount_ = 0;  // rebuilt with the new basis at the next compute()
}

void PointServo::rebuildTask(std::size_t count) {
  while (features_.size() < count) {
    features_.push_back(std::make_unique<vpFeaturePoint3D>());
    desired_.push_back(std::make_unique<vpFeaturePoint3D>());
  }
  task_ = std::make_unique<vpServo>();
  if (basis_.cols() > 0) {
    // q̇ = −λ·(L·cVe·eJe)⁺·e with cVe = I and eJe = B: the camera moves only within B.
    task_->setServo(vpServo::EYEINHAND_L_cVe_eJe);
    task_->set_cVe(vpVelocityTwistMatrix());
    vpMatrix eJe(6, static_cast<unsigned int>(basis_.cols()));
    for (unsigned int r = 0; r < 6; ++r) {
      for (unsigned int c = 0; c < eJe.getCols(); ++c) eJe[r][c] = basis_(r, c);
    }
    task_->set_eJe(eJe);
  } else {
    task_->setServo(vpServo::EYEINHAND_CAMERA);
  }
  task_->setInteractionMatrixType(vpServo::CURRENT);  // L at the current points p_i
  task_->setLambda(gain_);
  for (std::size_t i = 0; i < count; ++i) task_->addFeature(*features_[i], *desired_[i]);
  taskCount_ = count;
}

double PointServo::errorNorm(std::span<const Eigen::Vector3d> current,
                             std::span<const Eigen::Vector3d> desired, ServoErrorNorm norm) {
  const std::size_t n = std::min(current.size(), desired.size());
  if (n == 0) return 0.0;
  double sumSq = 0.0;
  double maxNorm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d2 = (current[i] - desired[i]).squaredNorm();
    sumSq += d2;
    maxNorm = std::max(maxNorm, std::sqrt(d2));
  }
  switch (norm) {
    case ServoErrorNorm::MaxPerFeature:
      return maxNorm;
    case ServoErrorNorm::Euclidean:
      return std::sqrt(sumSq);
    case ServoErrorNorm::RmsPerFeature:
    case ServoErrorNorm::ReachableRms:  // needs L: PointServo::compute() reports it
      break;
  }
  return std::sqrt(sumSq / static_cast<double>(n));
}

ServoOutput PointServo::compute(std::span<const Eigen::Vector3d> current,
                                std::span<const Eigen::Vector3d> desired) {
  ServoOutput out;
  if (current.size() != desired.size() || current.size() < 3) return out;
  const std::size_t n = current.size();
  if (n != taskCount_) rebuildTask(n);
  for (std::size_t i = 0; i < n; ++i) {
    features_[i]->set_XYZ(current[i].x(), current[i].y(), current[i].z());  // s (Eq. 2)
    desired_[i]->set_XYZ(desired[i].x(), desired[i].y(), desired[i].z());   // s*(t) (Eq. 3, 5)
  }
  const vpColVector v = task_->computeControlLaw();  // −λ·L⁺·(s − s*) (Eq. 4), or q̇
  if (basis_.cols() > 0) {
    Eigen::VectorXd qdot(basis_.cols());
    for (Eigen::Index k = 0; k < qdot.size(); ++k) qdot[k] = v[static_cast<unsigned int>(k)];
    out.twist = basis_ * qdot;  // v_c = B·q̇
  } else {
    for (unsigned int k = 0; k < 6; ++k) out.twist[k] = v[k];
  }
  // The reachable part of e: J1·J1⁺·e with J1 = L (all DoFs) or L·B, as vpServo just formed them.
  const vpColVector reachable = task_->J1 * (task_->J1p * task_->error);
  out.reachableErrorNorm = std::sqrt(reachable.sumSquare() / static_cast<double>(n));
  out.errorNorm = norm_ == ServoErrorNorm::ReachableRms ? out.reachableErrorNorm
                                                        : errorNorm(current, desired, norm_);
  out.featureCount = n;
  return out;
}

}  // namespace handover::core
