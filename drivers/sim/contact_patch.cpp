// Distributed LuGre soft contact: element geometry, implicit bristle update, Coulomb sweep.
#include "drivers/sim/contact_patch.hpp"

#include <cmath>
#include <numbers>

#include "drivers/sim/planar.hpp"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace handover::drivers::sim {
namespace {

// One element's viscous stress law, φ(u) = −c·g·tanh(β·A·|u| / (c·g))·û (g its Coulomb force,
// c the saturation), as its secant s: φ = −s·u. At slow slip s = β·A; c ≤ 0 is the linear law.
// The Newton step of the plant linearises with the secant, as it does the bristles with their
// divisor frozen: with the exact tangent (≈ 0 along û once saturated) next to the frozen
// bristles the iteration did not converge and fed energy into a spinning object.
double viscousSecant(double damping, double coulomb, double saturation, double speed) {
  if (!(saturation > 0.0) || !(coulomb > 0.0)) return damping;
  const double limit = saturation * coulomb;
  const double x = damping * speed / limit;
  if (x < 1e-6) return damping;
  return limit * std::tanh(x) / speed;
}

}  // namespace

ContactPatch::ContactPatch(const PadProperties& properties) : properties_(properties) {
  const int rings = std::max(properties.rings, 1);
  const int sectors = std::max(properties.sectors, 4);
  double totalWeight = 0.0;
  for (int ring = 0; ring < rings; ++ring) {
    const double inner = static_cast<double>(ring) / rings;
    const double outer = static_cast<double>(ring + 1) / rings;
    const double radius = 0.5 * (inner + outer);
    const double area = std::numbers::pi * (outer * outer - inner * inner) / sectors;
    // Mean of p̂(r) = (1 − r^k)^(1/k) over the ring, by a few sub-samples in r (the pressure falls
    // steeply at the rim); offsets stagger from ring to ring to avoid radial alignment.
    double pressure = 0.0;
    constexpr int kSubSamples = 8;
    double weight = 0.0;
    for (int s = 0; s < kSubSamples; ++s) {
      const double r = inner + (outer - inner) * (s + 0.5) / kSubSamples;
      pressure += r * std::pow(std::max(0.0, 1.0 - std::pow(r, properties.pressureExponent)),
                               1.0 / properties.pressureExponent);
      weight += r;
    }
    pressure /= weight;
    for (int sector = 0; sector < sectors; ++sector) {
      const double angle = 2.0 * std::numbers::pi * (sector + 0.5 * (ring % 2)) / sectors;
      unitOffsets_.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
      unitAreas_.push_back(area);
      loadShares_.push_back(pressure * area);
      totalWeight += pressure * area;
    }
  }
  for (double& share : loadShares_) share /= totalWeight;
  for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
    areaPerShare_.push_back(unitAreas_[j] / loadShares_[j]);
  }
  bristles_.assign(unitOffsets_.size(), Vector2::Zero());
  // Unit support of the element pattern, H(ξ) = Σ w_j·|v + (ω·ρ)·⊥r̂_j|, for twist directions
  // ξ = (v, ω·ρ) on a Fibonacci lattice of the unit sphere plus the two pure rotations.
  constexpr int kDirections = 600;
  for (int i = -1; i <= kDirections; ++i) {
    Vector2 velocity;
    double rate;
    if (i < 0 || i == kDirections) {
      velocity.setZero();
      rate = (i < 0) ? 1.0 : -1.0;
    } else {
      const double z = 1.0 - (2.0 * i + 1.0) / kDirections;
      const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
      velocity = Vector2(radius * std::cos(phi), radius * std::sin(phi));
      rate = z;
    }
    double support = 0.0;
    for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
      support += loadShares_[j] *
                 (velocity + rate * Vector2(-unitOffsets_[j].y(), unitOffsets_[j].x())).norm();
    }
    supportVelocity_.push_back(velocity);
    supportRate_.push_back(rate);
    supportValue_.push_back(support);
  }
}

void ContactPatch::resetBristles() {
  for (Vector2& z : bristles_) z.setZero();
  fingertipLoad_ = PadLoad{};
}

double ContactPatch::contactRadius(double normalForce) const {
  if (!(normalForce > 0.0)) return 0.0;
  return properties_.radiusScale * std::pow(normalForce, properties_.radiusExponent);
}

// The element loop is where the simulation spends most of its time (a Newton step evaluates
// every element of every pad a few times per substep), so it runs on per-element constants laid
// out flat, two elements at a time in SSE2 lanes where the compiler has them, in
// plain numbers rather than Eigen's expression templates (which, in the sanitized test build,
// cost several times the arithmetic). Per element j, with o_j = ρ·ê_j its offset from the contact
// centre, u_j = v + ω·⊥o_j, σ0_j = k_b·A_j·ρ², g_j = μ·f_n·w_j (w_j its load share):
//   divisor d_j = 1 + h·σ0_j·|u_j|/g_j = 1 + |u_j|·(h·k_b·ρ²/(μ·f_n))·(A_j/w_j),
//   z_j⁺ = (z_j + h·u_j)/d_j,  f_j = −(σ0_j·z_j⁺ + s_j·u_j) on the object (s_j the viscous
//   secant, β_a·A_j·ρ² for the linear law),
// and with the divisor and the secant frozen, ∂f_j/∂u_j = −γ_j·I, γ_j = σ0_j·h/d_j + s_j, so the
// Jacobian is Σ γ_j·[[−1, 0, o_y], [0, −1, −o_x], [o_y, −o_x, −|o|²]] (u = v + ω·⊥o).
struct ContactPatch::ElementSums {
  double forceX = 0.0, forceY = 0.0, torsion = 0.0;           // on the object
  double gain = 0.0, gainY = 0.0, gainX = 0.0, gainR2 = 0.0;  // Σγ, Σγ·o_y, Σγ·o_x, Σγ·|o|²
};

void ContactPatch::sumElements(double normalForce, double rho, const Vector2& velocity,
                               double angularRate, double h, Vector2* updatedBristles,
                               ElementSums& sums) const {
  const double rho2 = rho * rho;
  const double stiffnessScale = properties_.bristleStiffnessPerArea * rho2;  // σ0_j / A_j
  const double dampingScale = properties_.viscousPerArea * rho2;             // β_a·ρ²
  const double divisorScale = h * stiffnessScale / (properties_.friction * normalForce);
  const double coulombScale = properties_.friction * normalForce;  // g_j / w_j
  const double saturation = properties_.viscousSaturation;
  const bool linearViscous = !(saturation > 0.0);
  const double vx = velocity.x(), vy = velocity.y();
  const std::size_t count = unitOffsets_.size();
  std::size_t j = 0;
#ifdef __SSE2__
  if (linearViscous) {
    const __m128d one = _mm_set1_pd(1.0), hh = _mm_set1_pd(h), r = _mm_set1_pd(rho);
    const __m128d w = _mm_set1_pd(angularRate), vvx = _mm_set1_pd(vx), vvy = _mm_set1_pd(vy);
    const __m128d kStiffness = _mm_set1_pd(stiffnessScale), kDamping = _mm_set1_pd(dampingScale);
    const __m128d kDivisor = _mm_set1_pd(divisorScale);
    __m128d fx = _mm_setzero_pd(), fy = fx, tq = fx, g = fx, gy = fx, gx = fx, gr2 = fx;
    for (; j + 2 <= count; j += 2) {
      // Offsets and bristles are stored as (x, y) pairs: regrouped into x's and y's.
      const __m128d e0 = _mm_loadu_pd(unitOffsets_[j].data());
      const __m128d e1 = _mm_loadu_pd(unitOffsets_[j + 1].data());
      const __m128d ox = _mm_mul_pd(r, _mm_unpacklo_pd(e0, e1));
      const __m128d oy = _mm_mul_pd(r, _mm_unpackhi_pd(e0, e1));
      const __m128d area = _mm_loadu_pd(&unitAreas_[j]);
      const __m128d ux = _mm_sub_pd(vvx, _mm_mul_pd(w, oy));
      const __m128d uy = _mm_add_pd(vvy, _mm_mul_pd(w, ox));
      const __m128d speed = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(ux, ux), _mm_mul_pd(uy, uy)));
      const __m128d divisor =
          _mm_add_pd(one, _mm_mul_pd(speed, _mm_mul_pd(kDivisor, _mm_loadu_pd(&areaPerShare_[j]))));
      const __m128d inverse = _mm_div_pd(one, divisor);
      const __m128d z0 = _mm_loadu_pd(bristles_[j].data());
      const __m128d z1 = _mm_loadu_pd(bristles_[j + 1].data());
      const __m128d zx =
          _mm_mul_pd(_mm_add_pd(_mm_unpacklo_pd(z0, z1), _mm_mul_pd(hh, ux)), inverse);
      const __m128d zy =
          _mm_mul_pd(_mm_add_pd(_mm_unpackhi_pd(z0, z1), _mm_mul_pd(hh, uy)), inverse);
      if (updatedBristles != nullptr) {
        _mm_storeu_pd(updatedBristles[j].data(), _mm_unpacklo_pd(zx, zy));
        _mm_storeu_pd(updatedBristles[j + 1].data(), _mm_unpackhi_pd(zx, zy));
      }
      const __m128d stiffness = _mm_mul_pd(kStiffness, area);
      const __m128d damping = _mm_mul_pd(kDamping, area);
      const __m128d ex = _mm_add_pd(_mm_mul_pd(stiffness, zx), _mm_mul_pd(damping, ux));  // −f_x
      const __m128d ey = _mm_add_pd(_mm_mul_pd(stiffness, zy), _mm_mul_pd(damping, uy));  // −f_y
      fx = _mm_sub_pd(fx, ex);
      fy = _mm_sub_pd(fy, ey);
      tq = _mm_sub_pd(tq, _mm_sub_pd(_mm_mul_pd(ox, ey), _mm_mul_pd(oy, ex)));
      const __m128d gain = _mm_add_pd(_mm_mul_pd(_mm_mul_pd(stiffness, hh), inverse), damping);
      g = _mm_add_pd(g, gain);
      gy = _mm_add_pd(gy, _mm_mul_pd(gain, oy));
      gx = _mm_add_pd(gx, _mm_mul_pd(gain, ox));
      gr2 = _mm_add_pd(gr2, _mm_mul_pd(gain, _mm_add_pd(_mm_mul_pd(ox, ox), _mm_mul_pd(oy, oy))));
    }
    const auto total = [](__m128d lanes) {
      return _mm_cvtsd_f64(_mm_add_sd(lanes, _mm_unpackhi_pd(lanes, lanes)));
    };
    sums.forceX = total(fx);
    sums.forceY = total(fy);
    sums.torsion = total(tq);
    sums.gain = total(g);
    sums.gainY = total(gy);
    sums.gainX = total(gx);
    sums.gainR2 = total(gr2);
  }
#endif
  // The rest (or every element without SSE2, or with the saturating viscous law), one at a time.
  for (; j < count; ++j) {
    const double ox = rho * unitOffsets_[j].x(), oy = rho * unitOffsets_[j].y();
    const double ux = vx - angularRate * oy, uy = vy + angularRate * ox;
    const double speed = std::sqrt(ux * ux + uy * uy);
    const double inverse = 1.0 / (1.0 + speed * (divisorScale * areaPerShare_[j]));
    const double zx = (bristles_[j].x() + h * ux) * inverse;
    const double zy = (bristles_[j].y() + h * uy) * inverse;
    if (updatedBristles != nullptr) updatedBristles[j] = Vector2(zx, zy);
    const double stiffness = stiffnessScale * unitAreas_[j];
    const double damping = dampingScale * unitAreas_[j];
    const double viscous =
        linearViscous ? damping
                      : viscousSecant(damping, coulombScale * loadShares_[j], saturation, speed);
    const double ex = stiffness * zx + viscous * ux;  // −f_x on the object
    const double ey = stiffness * zy + viscous * uy;
    sums.forceX -= ex;
    sums.forceY -= ey;
    sums.torsion -= ox * ey - oy * ex;
    const double gain = stiffness * h * inverse + viscous;
    sums.gain += gain;
    sums.gainY += gain * oy;
    sums.gainX += gain * ox;
    sums.gainR2 += gain * (ox * ox + oy * oy);
  }
}

ContactPatch::Response ContactPatch::respond(double normalForce, const Vector2& velocity,
                                             double angularRate, double h) const {
  Response response;
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) return response;
  ElementSums sums;
  sumElements(normalForce, rho, velocity, angularRate, h, nullptr, sums);
  response.onObject.force = Vector2(sums.forceX, sums.forceY);
  response.onObject.torsion = sums.torsion;
  response.jacobian << -sums.gain, 0.0, sums.gainY, 0.0, -sums.gain, -sums.gainX, sums.gainY,
      -sums.gainX, -sums.gainR2;
  return response;
}

void ContactPatch::commit(double normalForce, const Vector2& velocity, double angularRate,
                          double h) {
  fingertipLoad_ = PadLoad{};
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) {
    resetBristles();  // out of contact: the bristles relax
    return;
  }
  ElementSums sums;
  sumElements(normalForce, rho, velocity, angularRate, h, bristles_.data(), sums);
  fingertipLoad_.force = Vector2(-sums.forceX, -sums.forceY);  // on the finger: the reaction
  fingertipLoad_.torsion = -sums.torsion;
}

bool ContactPatch::holds(double normalForce, const PadLoad& load) const {
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) return load.force.squaredNorm() == 0.0 && load.torsion == 0.0;
  // L·ξ ≤ h(ξ) for every twist direction ξ = (v, ω·ρ): h scales as μ·f_n times the unit
  // support H(ξ) of the element pattern (precomputed), because the pattern scales with ρ.
  const double scale = properties_.friction * normalForce;
  for (std::size_t i = 0; i < supportVelocity_.size(); ++i) {
    const double power = load.force.dot(supportVelocity_[i]) + load.torsion * supportRate_[i] / rho;
    if (power > scale * supportValue_[i]) return false;
  }
  return true;
}

double ContactPatch::minimumNormalForce(const PadLoad& load, double maxForce) const {
  if (!holds(maxForce, load)) return maxForce;
  double lo = 0.0;
  double hi = maxForce;
  while (hi - lo > 1e-4 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (holds(mid, load)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

double ContactPatch::bristleEnergy(double normalForce) const {
  const double rho = contactRadius(normalForce);
  double energy = 0.0;
  for (std::size_t j = 0; j < bristles_.size(); ++j) {
    energy += 0.5 * properties_.bristleStiffnessPerArea * unitAreas_[j] * rho * rho *
              bristles_[j].squaredNorm();
  }
  return energy;
}

PadLoad ContactPatch::coulombLoad(double normalForce, const Vector2& velocity,
                                  double angularRate) const {
  PadLoad load;
  const double rho = contactRadius(normalForce);
  if (rho <= 0.0) return load;
  for (std::size_t j = 0; j < unitOffsets_.size(); ++j) {
    const Vector2 offset = rho * unitOffsets_[j];
    const Vector2 u = velocity + angularRate * perpendicular(offset);
    const double speed = u.norm();
    if (speed <= 0.0) continue;
    const Vector2 force = -properties_.friction * normalForce * loadShares_[j] * u / speed;
    load.force += force;
    load.torsion += cross2(offset, force);
  }
  return load;
}

}  // namespace handover::drivers::sim
