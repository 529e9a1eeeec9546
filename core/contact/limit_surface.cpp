// Limit-surface table, CoR root find and the per-contact LS evaluation (docs/method.md §1, Eqs.
// 8–11).
#include "core/contact/limit_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace handover::core {
namespace {

constexpr double kGridScale = 0.05;  // c̃ = kGridScale·(e^s − 1): dense near 0, sparse far out
constexpr int kNodes = 1024;
constexpr double kNegativeInfinity = -std::numeric_limits<double>::infinity();

// A negative normal force is sensor noise around zero (no contact), not an invalid input; a
// negative tangential magnitude is.
bool isFiniteLoad(const ContactLoad& load) {
  return std::isfinite(load.normalForce) && std::isfinite(load.tangentialForce) &&
         std::isfinite(load.torsion) && load.tangentialForce >= 0.0;
}

}  // namespace

LimitSurfaceCurves::LimitSurfaceCurves(double pressureExponent)
    : constants_(pressureConstants(pressureExponent)) {
  gridStep_ = std::log1p(kMaxCor / kGridScale) / (kNodes - 1);
  force_.resize(kNodes);
  torque_.resize(kNodes);
  logForce_.resize(kNodes);
  logTorque_.resize(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    const NormalisedLimitLoad load = integrateNormalisedLimitLoad(nodeCor(i), constants_);
    force_[i] = std::abs(load.force);
    torque_[i] = load.torque;
    logForce_[i] = (i == 0) ? kNegativeInfinity : std::log(force_[i]);
    logTorque_[i] = std::log(torque_[i]);
  }
}

double LimitSurfaceCurves::nodeCor(int index) const {
  if (index >= kNodes - 1) return kMaxCor;  // exact end point despite rounding
  return kGridScale * std::expm1(index * gridStep_);
}

LimitSurfaceCurves::Interpolation LimitSurfaceCurves::locate(double corMagnitude) const {
  const double s = std::log1p(std::min(corMagnitude, kMaxCor) / kGridScale) / gridStep_;
  const int index = std::clamp(static_cast<int>(s), 0, kNodes - 2);
  return {index, std::clamp(s - index, 0.0, 1.0)};
}

double LimitSurfaceCurves::normalisedForce(double cor) const {
  if (!std::isfinite(cor)) return std::isnan(cor) ? cor : -std::copysign(force_.back(), cor);
  const Interpolation at = locate(std::abs(cor));
  const double magnitude =
      force_[at.index] + at.fraction * (force_[at.index + 1] - force_[at.index]);
  return -std::copysign(magnitude, cor);  // f̃_LS < 0 for c̃ > 0 (docs/method.md §1)
}

double LimitSurfaceCurves::normalisedTorque(double cor) const {
  if (!std::isfinite(cor)) return std::isnan(cor) ? cor : torque_.back();
  const Interpolation at = locate(std::abs(cor));
  return torque_[at.index] + at.fraction * (torque_[at.index + 1] - torque_[at.index]);
}

double LimitSurfaceCurves::sigma(double cor, double gamma) const {
  return std::pow(std::abs(normalisedForce(cor)), gamma + 1.0) / normalisedTorque(cor);
}

double LimitSurfaceCurves::logSigmaAtNode(int index, double gamma) const {
  return (gamma + 1.0) * logForce_[index] - logTorque_[index];
}

double LimitSurfaceCurves::solveCorMagnitude(double sigmaValue, double gamma) const {
  if (!(sigmaValue > 0.0)) return 0.0;  // also NaN → 0 (pure rotation), callers check inputs
  if (!std::isfinite(sigmaValue)) return kMaxCor;
  const double target = std::log(sigmaValue);
  if (target >= logSigmaAtNode(kNodes - 1, gamma)) return kMaxCor;
  // Bracket: the last node with ln σ_LS ≤ target (σ_LS is increasing along the table).
  int lo = 0;
  int hi = kNodes - 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (logSigmaAtNode(mid, gamma) <= target) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // Safeguarded Newton on the interpolated curve over the fraction u ∈ [0, 1] of [lo, lo+1]:
  // q(u) = (γ+1)·ln f(u) − ln t(u) − ln σ, increasing, with f, t linear in u. The start is the
  // linear interpolation of the node values, which is already close; two or three steps follow.
  const double f0 = force_[lo];
  const double df = force_[lo + 1] - f0;
  const double t0 = torque_[lo];
  const double dt = torque_[lo + 1] - t0;
  const double exponent = gamma + 1.0;
  double u0 = 0.0;
  double u1 = 1.0;
  double u = 0.5;
  const double qLo = logSigmaAtNode(lo, gamma);
  const double qHi = logSigmaAtNode(lo + 1, gamma);
  if (std::isfinite(qLo)) u = std::clamp((target - qLo) / (qHi - qLo), 0.0, 1.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double f = f0 + u * df;
    const double t = t0 + u * dt;
    const double q = exponent * std::log(f) - std::log(t) - target;
    if (q < 0.0) {
      u0 = u;
    } else {
      u1 = u;
    }
    if (std::abs(q) < 1e-13 || u1 - u0 < 1e-15) break;
    const double slope = exponent * df / f - dt / t;  // q'(u) > 0
    double next = u - q / slope;
    if (!(next > u0 && next < u1)) next = 0.5 * (u0 + u1);
    u = next;
  }
  const double s = (lo + u) * gridStep_;
  return std::min(kGridScale * std::expm1(s), kMaxCor);
}

ContactLimitSurface evaluateContact(const LimitSurfaceCurves& curves,
                                    const ContactFriction& friction, const ContactLoad& load,
                                    double previousCor) {
  ContactLimitSurface contact;
  contact.cor = std::isfinite(previousCor) ? previousCor : 0.0;
  if (!isFiniteLoad(load)) {
    contact.status = ContactStatus::InvalidInput;
    return contact;
  }
  if (load.normalForce < friction.contactThreshold) {
    contact.status = ContactStatus::NoContact;
    return contact;
  }
  const double mu = friction.mu;
  const double gamma = friction.gamma;
  const double xi = curves.xi();
  const double fn = load.normalForce;
  const double ft = load.tangentialForce;
  const double tau = load.torsion;

  contact.contactRadius = friction.delta * std::pow(fn, gamma);  // ρ = δ·f_n^γ
  contact.maxTangentialForce = mu * fn;                          // f_tmax, Eq. 8
  contact.maxTorsion = mu * xi * contact.contactRadius * fn;     // τ_nmax = μξδ f_n^(γ+1)
  contact.freePivotForce = ft / mu;

  if (ft == 0.0 && tau == 0.0) {
    contact.status = ContactStatus::NoLoad;
    contact.corDistance = contact.cor * contact.contactRadius;
    return contact;
  }
  contact.status = ContactStatus::Loaded;

  // CoR: σ = ξ·δ·f_t^(γ+1) / (μ^γ·|τ|) is independent of f_n; solve σ = σ_LS(c̃), then sign c̃.
  double corMagnitude = 0.0;
  if (tau == 0.0) {
    corMagnitude = LimitSurfaceCurves::kMaxCor;  // pure translation (c̃ = ∞, clamped)
  } else if (ft > 0.0) {
    const double sigma =
        xi * friction.delta * std::pow(ft, gamma + 1.0) / (std::pow(mu, gamma) * std::abs(tau));
    corMagnitude = curves.solveCorMagnitude(sigma, gamma);
  }
  // c̃ = −sign(f̃)·sign(τ̃) with f̃ ≥ 0 (a magnitude); τ = 0 counts as positive.
  const double cor = (tau > 0.0) ? -corMagnitude : corMagnitude;
  contact.cor = cor;
  contact.corDistance = cor * contact.contactRadius;

  const double limitForceNormalised = curves.normalisedForce(cor);    // f̃_LS(c̃)
  const double limitTorqueNormalised = curves.normalisedTorque(cor);  // τ̃_LS(c̃)
  contact.limitForce = limitForceNormalised * contact.maxTangentialForce;
  contact.limitTorque = limitTorqueNormalised * contact.maxTorsion;

  // f_nLS: from the tangential part where it is well conditioned, from the torsional part else.
  if (std::abs(limitForceNormalised) > 0.1) {
    contact.minGripForce = ft / (mu * std::abs(limitForceNormalised));
  } else {
    contact.minGripForce = std::pow(
        std::abs(tau) / (mu * xi * friction.delta * limitTorqueNormalised), 1.0 / (gamma + 1.0));
  }

  contact.frictionTorqueBound =
      std::abs(contact.corDistance * contact.limitForce) + std::abs(contact.limitTorque);
  contact.generalizedTorque = tau - contact.corDistance * ft;
  const double rho2 = contact.contactRadius * contact.contactRadius;
  // σ1 (Eq. 11) = π·ρ⁴·β_a·(c̃² + 1/2). With a fingertip's constant σ1,0 (docs/method.md §9.1, the
  // SIA5F rows) the constant stands for Eq. 11 at c̃ = 0 and the CoR factor is kept: σ1 = σ1,0·(1 +
  // 2c̃²). A constant for every CoR would make the rotational damping about a far CoR (a load that
  // is mostly a force) 2c̃² times too small — up to 2·10⁴ at the c̃ clamp — and ω would jump by about
  // 1 rad/s whenever the torsion's noise flips the CoR's side.
  contact.viscousCoefficient =
      friction.viscousCoefficient > 0.0
          ? friction.viscousCoefficient * (1.0 + 2.0 * cor * cor)
          : std::numbers::pi * rho2 * rho2 * friction.viscousPerArea * (cor * cor + 0.5);

  const double forceRatio = ft / contact.maxTangentialForce;  // f̃
  const double torqueRatio = tau / contact.maxTorsion;        // τ̃
  contact.inside =
      forceRatio * forceRatio + torqueRatio * torqueRatio <=
      limitForceNormalised * limitForceNormalised + limitTorqueNormalised * limitTorqueNormalised;
  return contact;
}

}  // namespace handover::core
