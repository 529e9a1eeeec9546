// The slipping-velocity observer of Eqs. 9–11 (Cavallo et al. 2020): a LuGre bristle state ζ and
// the rotational slip velocity ω about the CoR, driven by the measured generalized torque y.
#pragma once

#include <cstdint>

namespace handover::core {

// Inputs of one observer step, held constant over the step (docs/method.md §2).
struct SlipObserverInput {
  double frictionTorqueBound = 0.0;  // g(f_n, c) = |c·f_tLS| + |τ_nLS| (Eq. 9), floored at 1e-3
  double generalizedTorque = 0.0;    // y = τ_n − c·f_t (Eq. 10)
  double viscousCoefficient = 0.0;   // σ1(f_n, c) (Eq. 11)
};

struct SlipObserverParameters {
  double gain = 4000.0;            // l (Eq. 10)
  double bristleStiffness = 50.0;  // σ0 (Eqs. 9–10)
};

enum class SlipObserverStatus : std::uint8_t {
  Ok,
  ResetNonFiniteInput,  // an input was not finite: the state was reset, ω reported as 0
  ResetNonFiniteState,  // the integration produced a non-finite state: reset
};

// Fixed-size, allocation-free. step() integrates one loop period with RK4 (the authors' choice),
// split into as many substeps as the stiffness of the step needs; where the Eq. 11 viscous term
// makes RK4 impractical (l·σ1·h large, e.g. a far CoR), the substeps are linearly implicit
// (Rosenbrock–Euler, L-stable), which still settles on the right quasi-steady slip velocity.
class SlipObserver {
 public:
  static constexpr double kMinFrictionTorqueBound = 1e-3;  // floor of g (docs/method.md §2)
  static constexpr int kMaxSubsteps = 16;

  explicit SlipObserver(SlipObserverParameters parameters = {}) : parameters_(parameters) {}

  void setParameters(const SlipObserverParameters& parameters) { parameters_ = parameters; }
  const SlipObserverParameters& parameters() const { return parameters_; }

  // Back to ω = 0 and "not started": the next step starts from ζ = y/σ0 (|σ0·ζ| ≤ g).
  void reset();
  SlipObserverStatus step(const SlipObserverInput& input, double period);

  double slipVelocity() const { return omega_; }  // ω (rad/s)
  double bristleState() const { return zeta_; }   // ζ
  bool started() const { return started_; }
  int lastSubsteps() const { return lastSubsteps_; }
  bool lastStepImplicit() const { return lastImplicit_; }

 private:
  SlipObserverParameters parameters_;
  double zeta_ = 0.0;
  double omega_ = 0.0;
  bool started_ = false;
  int lastSubsteps_ = 0;
  bool lastImplicit_ = false;
};

// ϑ = ∫ω dt (Eq. 18), the virtual sliding angle of the R2R giver.
class SlipAngleIntegrator {
 public:
  void reset() { angle_ = 0.0; }
  void step(double slipVelocity, double period) {
    if (slipVelocity == slipVelocity) angle_ += slipVelocity * period;  // NaN is skipped
  }
  double angle() const { return angle_; }

 private:
  double angle_ = 0.0;
};

}  // namespace handover::core
