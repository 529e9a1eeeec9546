// Quadrature behind the limit-surface curves: pressure constants, the closed-form angular
// integrals and a tanh-sinh radial rule. Runs at start-up only, never in the tick.
#include "core/contact/pressure_distribution.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace handover::core {
namespace {

constexpr double kPi = std::numbers::pi;

// Tanh-sinh (double-exponential) rule on [lo, hi]: robust to the algebraic endpoint singularity
// of p̂ at r = 1 and to the logarithmic one at r = c̃ when that is an endpoint.
template <typename Integrand>
auto tanhSinh(Integrand&& integrand, double lo, double hi) {
  constexpr double kStep = 1.0 / 16.0;
  constexpr double kLimit = 3.5;
  const double half = 0.5 * (hi - lo);
  decltype(integrand(lo)) sum{};
  for (double t = -kLimit; t <= kLimit + 1e-12; t += kStep) {
    const double u = 0.5 * kPi * std::sinh(t);
    const double x = std::tanh(u);
    const double coshU = std::cosh(u);
    const double weight = 0.5 * kPi * std::cosh(t) / (coshU * coshU);
    // Distance to the nearer endpoint computed without cancellation.
    const double complement = 1.0 / (std::exp(2.0 * std::abs(u)) + 1.0) * 2.0;  // 1 − |x|
    if (complement <= 0.0) continue;
    const double r = (x < 0.0) ? lo + half * complement : hi - half * complement;
    if (r <= lo || r >= hi) continue;
    sum += integrand(r) * weight;
  }
  return sum * (half * kStep);
}

// Angular integrals for a ring of radius a around the contact centre and a CoR at distance b:
//   forceRing = ∫₀^{2π} (a·cosθ − b)/D dθ,  torqueRing = ∫₀^{2π} (a − b·cosθ)/D dθ,
//   D = sqrt(a² + b² − 2ab·cosθ).
struct RingIntegrals {
  double force = 0.0;
  double torque = 0.0;
};

RingIntegrals ringIntegrals(double a, double b) {
  const double s = a + b;
  const double modulus = 2.0 * std::sqrt(a * b) / s;
  if (modulus < 0.05) {
    // Far from the singular ring: the periodic integrand is smooth and the trapezoid rule
    // converges geometrically (error ~ (min/max)^n).
    constexpr int kNodes = 64;
    RingIntegrals ring;
    for (int i = 0; i < kNodes; ++i) {
      const double theta = 2.0 * kPi * i / kNodes;
      const double c = std::cos(theta);
      const double d = std::sqrt(a * a + b * b - 2.0 * a * b * c);
      ring.force += (a * c - b) / d;
      ring.torque += (a - b * c) / d;
    }
    ring.force *= 2.0 * kPi / kNodes;
    ring.torque *= 2.0 * kPi / kNodes;
    return ring;
  }
  const CompleteEllipticIntegrals ke = completeEllipticIntegrals(modulus);
  const double m2 = modulus * modulus;
  const double j0 = 4.0 * ke.first / s;                                          // ∫ dθ/D
  const double j1 = 4.0 * ((2.0 - m2) * ke.first - 2.0 * ke.second) / (m2 * s);  // ∫ cosθ/D dθ
  return {a * j1 - b * j0, a * j0 - b * j1};
}

template <typename Integrand>
auto integrateRadius(Integrand&& integrand, double split) {
  if (split > 0.0 && split < 1.0) {
    return tanhSinh(integrand, 0.0, split) + tanhSinh(integrand, split, 1.0);
  }
  return tanhSinh(integrand, 0.0, 1.0);
}

}  // namespace

PressureConstants pressureConstants(double exponent) {
  if (!std::isfinite(exponent) || exponent < 1.0 || exponent > 1e4) {
    throw std::invalid_argument("pressure exponent k = " + std::to_string(exponent) +
                                " is out of range; allowed 1 … 10000");
  }
  const double k = exponent;
  PressureConstants constants;
  constants.exponent = k;
  // lgamma keeps large k (Γ(1/k) ~ k) well conditioned.
  constants.forceScale =
      1.5 * k * std::exp(std::lgamma(3.0 / k) - std::lgamma(1.0 / k) - std::lgamma(2.0 / k));
  constants.torqueScale =
      std::exp(std::lgamma(3.0 / k) + std::lgamma(1.0 / k + 1.0) - std::lgamma(4.0 / k + 1.0)) / k;
  constants.xi = 2.0 * constants.forceScale * constants.torqueScale;
  return constants;
}

double normalisedPressure(double radius, double exponent) {
  if (radius < 0.0 || radius >= 1.0) return 0.0;
  return std::pow(1.0 - std::pow(radius, exponent), 1.0 / exponent);
}

CompleteEllipticIntegrals completeEllipticIntegrals(double modulus) {
  // AGM: a₀ = 1, b₀ = sqrt(1 − m²), c₀ = m; K = π/(2·a_N), E = K·(1 − Σ 2^(n−1)·c_n²).
  double a = 1.0;
  double b = std::sqrt((1.0 - modulus) * (1.0 + modulus));
  double sum = 0.5 * modulus * modulus;
  double power = 0.5;
  for (int n = 0; n < 40 && std::abs(a - b) > 1e-16 * a; ++n) {
    const double c = 0.5 * (a - b);
    const double nextA = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = nextA;
    power *= 2.0;
    sum += power * c * c;
  }
  const double first = 0.5 * kPi / a;
  return {first, first * (1.0 - sum)};
}

NormalisedLimitLoad integrateNormalisedLimitLoad(double corDistance,
                                                 const PressureConstants& constants) {
  const double b = std::abs(corDistance);
  const double k = constants.exponent;
  if (b == 0.0) {
    // Pure rotation about the contact centre: f̃ = 0 by symmetry, τ̃ = 1 by the choice of ν_k.
    return {0.0, 1.0};
  }
  // Both integrands share the ring integrals: integrate them together as a complex pair.
  const std::complex<double> integrals = integrateRadius(
      [&](double r) {
        const RingIntegrals ring = ringIntegrals(r, b);
        const double weight = r * normalisedPressure(r, k);
        return std::complex<double>(ring.force * weight, ring.torque * r * weight);
      },
      b);
  NormalisedLimitLoad load;
  load.force = constants.forceScale / kPi * integrals.real();
  load.torque = integrals.imag() / (2.0 * kPi * constants.torqueScale);
  if (corDistance < 0.0) load.force = -load.force;  // f̃ odd, τ̃ even
  return load;
}

double integratePressureMoment(int power, double exponent) {
  return tanhSinh([&](double r) { return std::pow(r, power) * normalisedPressure(r, exponent); },
                  0.0, 1.0);
}

}  // namespace handover::core
