// Integration of the slipping-velocity observer, Eqs. 9–10.
#include "core/estimation/slip_observer.hpp"

#include <algorithm>
#include <cmath>

namespace handover::core {
namespace {

struct ObserverState {
  double zeta;
  double omega;
};

struct ObserverModel {
  double gain;       // l
  double stiffness;  // σ0
  double bound;      // g (floored)
  double torque;     // y
  double viscous;    // σ1

  // ζ̇ = ω − σ0/g·ζ·|ω| (Eq. 9), ω̇ = l·(−σ0·ζ − σ1·ω + y) (Eq. 10)
  ObserverState derivative(const ObserverState& x) const {
    return {x.omega - stiffness / bound * x.zeta * std::abs(x.omega),
            gain * (-stiffness * x.zeta - viscous * x.omega + torque)};
  }

  ObserverState rungeKutta4(const ObserverState& x, double h) const {
    const ObserverState k1 = derivative(x);
    const ObserverState k2 = derivative({x.zeta + 0.5 * h * k1.zeta, x.omega + 0.5 * h * k1.omega});
    const ObserverState k3 = derivative({x.zeta + 0.5 * h * k2.zeta, x.omega + 0.5 * h * k2.omega});
    const ObserverState k4 = derivative({x.zeta + h * k3.zeta, x.omega + h * k3.omega});
    return {x.zeta + h / 6.0 * (k1.zeta + 2.0 * k2.zeta + 2.0 * k3.zeta + k4.zeta),
            x.omega + h / 6.0 * (k1.omega + 2.0 * k2.omega + 2.0 * k3.omega + k4.omega)};
  }

  // Linearly implicit Euler: (I − h·J)·Δ = h·f(x), with the exact 2×2 Jacobian J.
  ObserverState rosenbrockEuler(const ObserverState& x, double h) const {
    const ObserverState f = derivative(x);
    const double signOmega = (x.omega > 0.0) - (x.omega < 0.0);
    const double j11 = -stiffness / bound * std::abs(x.omega);
    const double j12 = 1.0 - stiffness / bound * x.zeta * signOmega;
    const double j21 = -gain * stiffness;
    const double j22 = -gain * viscous;
    const double a11 = 1.0 - h * j11;
    const double a12 = -h * j12;
    const double a21 = -h * j21;
    const double a22 = 1.0 - h * j22;
    const double det = a11 * a22 - a12 * a21;
    const double b1 = h * f.zeta;
    const double b2 = h * f.omega;
    return {x.zeta + (b1 * a22 - a12 * b2) / det, x.omega + (a11 * b2 - a21 * b1) / det};
  }

  // Largest rate of the linearised step over the step, for choosing the substeps. Eq. 9's rate
  // σ0/g·|ω| grows with ω, and within one step ω can rise to about its quasi-steady value
  // (|y| + g)/σ1 (the bristle force σ0·ζ stays near the dry friction g): the rate at that speed,
  // not at the step's start — with the start's, a step that began near rest while the load left
  // the limit surface was taken by an unstable RK4 and ω ran to 1e40 and beyond.
  double stiffnessRate(const ObserverState& x) const {
    const double reach =
        std::max(std::abs(x.omega), (std::abs(torque) + bound) / std::max(viscous, 1e-12));
    return gain * viscous + stiffness / bound * reach + std::sqrt(gain * stiffness);
  }
};

constexpr double kRk4StableRate = 2.0;  // |λ|·h per RK4 substep kept below this (limit ≈ 2.78)

}  // namespace

void SlipObserver::reset() {
  zeta_ = 0.0;
  omega_ = 0.0;
  started_ = false;
  lastSubsteps_ = 0;
  lastImplicit_ = false;
}

SlipObserverStatus SlipObserver::step(const SlipObserverInput& input, double period) {
  if (!std::isfinite(input.frictionTorqueBound) || !std::isfinite(input.generalizedTorque) ||
      !std::isfinite(input.viscousCoefficient) || !std::isfinite(period) || period <= 0.0) {
    reset();
    return SlipObserverStatus::ResetNonFiniteInput;
  }
  const ObserverModel model{parameters_.gain, parameters_.bristleStiffness,
                            std::max(input.frictionTorqueBound, kMinFrictionTorqueBound),
                            input.generalizedTorque, std::max(input.viscousCoefficient, 0.0)};
  if (!started_) {
    // Initial state ω = 0, ζ = y/σ0 (docs/method.md §2), with the bristle force σ0·ζ limited to the
    // dry friction g: for a load inside the LS this is that initial state exactly; for a load
    // already outside it, ζ = y/σ0 would be a (non-physical) resting equilibrium of Eqs. 9–10 that
    // never slips, while the saturated bristle lets the slip build up as it must.
    zeta_ = std::clamp(model.torque, -model.bound, model.bound) / model.stiffness;
    omega_ = 0.0;
    started_ = true;
  }
  ObserverState x{zeta_, omega_};
  const double rate = model.stiffnessRate(x);
  // In double: a rate of 1e12 (no viscous term σ1) overflowed the int and took one RK4 step.
  const double rk4Substeps = std::ceil(rate * period / kRk4StableRate);
  lastImplicit_ = !(rk4Substeps <= kMaxSubsteps);
  lastSubsteps_ = lastImplicit_ ? kMaxSubsteps : std::max(static_cast<int>(rk4Substeps), 1);
  const double h = period / lastSubsteps_;
  for (int i = 0; i < lastSubsteps_; ++i) {
    x = lastImplicit_ ? model.rosenbrockEuler(x, h) : model.rungeKutta4(x, h);
  }
  if (!std::isfinite(x.zeta) || !std::isfinite(x.omega)) {
    reset();
    return SlipObserverStatus::ResetNonFiniteState;
  }
  zeta_ = x.zeta;
  omega_ = x.omega;
  return SlipObserverStatus::Ok;
}

}  // namespace handover::core
