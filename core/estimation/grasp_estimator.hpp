// Step 2 of the worker's tick (DESIGN.md): from the two fingertip wrenches to everything the
// state machines and the grip controller use — per-finger limit surfaces (real and virtual μ),
// the grasp's f_n, f_nLS and f_t/μ, the object load in grasp and world frames, and the slip
// velocities ω and ω_g of the observer (Eqs. 8–11, 18).
#pragma once

#include <array>
#include <cstdint>

#include "core/contact/limit_surface.hpp"
#include "core/estimation/slip_observer.hpp"
#include "core/grasp/grasp_wrench.hpp"

namespace handover::core {

struct GraspEstimatorParameters {
  ContactFriction friction;           // μ, δ, γ, β_a of the fingertip–object pair
  double staticMargin = 1.1;          // m_s: f_nLS = m_s·(f_nLS,0 + f_nLS,1) (the authors' 1.1)
  double virtualFrictionScale = 0.9;  // κ: μ_virtual = κ·μ (R2R giver, Eq. 18)
  double fingerOffset = 0.05;         // distance between the contact centres (m)
  double guardFilterTime = 0.025;     // s, first-order low-pass of f_z^w and f_pull for the guards
                                   // (0: none): a 0.2 N mean sensor error must not fire Eqs. 14–20
  SlipObserverParameters observer;
};

enum class EstimateFault : std::uint8_t {
  None,
  NonFiniteWrench,  // a fingertip reported NaN/∞: estimates invalid, callers hold
  ObserverReset,    // the observer state went non-finite and was reset
};

struct FingerEstimate {
  ContactLoad load;
  ContactLimitSurface limitSurface;         // with μ
  ContactLimitSurface virtualLimitSurface;  // with κ·μ
};

struct GraspEstimate {
  std::array<FingerEstimate, 2> fingers;
  double gripForce = 0.0;                  // f_n = f_n,0 + f_n,1 (docs/method.md §1)
  double tangentialForce = 0.0;            // f_t,0 + f_t,1
  double minGripForce = 0.0;               // f_nLS = m_s·(f_nLS,0 + f_nLS,1)
  double freePivotForce = 0.0;             // (f_t,0 + f_t,1)/μ
  SlipObserverInput observerInput;         // g = g0 + g1, y = y0 − y1, σ1 = σ1,0 + σ1,1
  SlipObserverInput virtualObserverInput;  // the same with κ·μ
  double slipVelocity = 0.0;               // ω (rad/s)
  double virtualSlipVelocity = 0.0;        // ω_g (rad/s)
  bool insideLimitSurface = true;          // both loaded contacts inside their LS
  bool insideVirtualLimitSurface = true;   // and inside the contracted (κ·μ) LS
  int contacts = 0;                        // fingers in contact
  Wrench graspLoad;                        // object load in the grasp frame
  WorldLoad world;                         // f_z^w, f_pull of this sample
  WorldLoad guardLoad;  // the same low-passed (guardFilterTime): what the guards read
  bool valid = false;
  EstimateFault fault = EstimateFault::None;
};

// Holds the observers and the previous CoRs; step() neither allocates nor throws.
class GraspEstimator {
 public:
  // N: the guard filter takes a load component beyond this as this.
  static constexpr double kLargestLoad = 1e6;

  GraspEstimator(const LimitSurfaceCurves& curves, GraspEstimatorParameters parameters);

  void setParameters(const GraspEstimatorParameters& parameters);
  const GraspEstimatorParameters& parameters() const { return parameters_; }
  const LimitSurfaceCurves& curves() const { return *curves_; }  // the LS table f_nLS comes from
  void reset();

  const GraspEstimate& step(const Wrench& finger0, const Wrench& finger1,
                            const Eigen::Matrix3d& worldFromGrasp, double period);
  const GraspEstimate& estimate() const { return estimate_; }

 private:
  const LimitSurfaceCurves* curves_;
  GraspEstimatorParameters parameters_;
  SlipObserver observer_;
  SlipObserver virtualObserver_;
  GraspEstimate estimate_;
  bool guardStarted_ = false;
};

}  // namespace handover::core
