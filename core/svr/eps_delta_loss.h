// The ε-Δ loss family of Appendix 3B (thesis line 5505, after [52]) in one place: the primal
// finite-Newton solver (primal_newton.h) minimises it and the ledger's Table 3.1 row checks its limits.
//   ℓ_{ε,Δ}(z) = 0                       for |z| ≤ ε
//              = (|z| − ε)²               for ε < |z| < Δ
//              = (Δ − ε)(2|z| − Δ − ε)    for |z| ≥ Δ.
// As printed, ℓ_{ε,Δ} → 0 as Δ → ε (Table 3.1's "linear" rows do not hold; docs/DEVIATIONS.md T7).
// The solver uses the rescaled loss ℓ̃ = ℓ_{ε,Δ} / (2(Δ − ε)) for finite Δ, whose slope outside Δ
// is ±1: as Δ → ε it tends to the ε-insensitive loss ℓ_ε(z) = (|z| − ε)₊ from below
// (ℓ_ε − (Δ − ε)/2 ≤ ℓ̃ ≤ ℓ_ε), so with the same C the primal meets the dual (3.52). For Δ = ∞
// there is no linear part and the scale is 1: ℓ̃ = (|z| − ε)₊², the quadratic-insensitive loss
// (kernel ridge regression at ε = 0, with ridge 1/(2C) = nλ, eq. 3.16).
//   requires: 0 ≤ ε < Δ (Δ may be +∞).
//   ensures:  value ≥ 0, 0 in the tube; value convex and continuously differentiable; derivative
//             odd in z, |derivative| ≤ 1 for finite Δ; curvature ≥ 0.
#pragma once

#include <cmath>
#include <limits>

namespace apibrm::svr {

// The printed ℓ_{ε,Δ} (line 5505); Δ may be +∞.
inline double eps_delta_loss(double z, double eps, double delta) {
  const double a = std::abs(z);
  if (a <= eps) return 0.0;
  if (a < delta) return (a - eps) * (a - eps);
  return (delta - eps) * (2 * a - delta - eps);
}

// Where z falls: inside the tube (a non-support sample, nSV), on the quadratic part (SV1) or on the
// linear part (SV2) of the loss.
enum class LossPart { tube, quadratic, linear };

// The solver's loss ℓ̃ = ℓ_{ε,Δ} / scale, scale = 2(Δ − ε) for finite Δ and 1 for Δ = ∞.
struct EpsDeltaLoss {
  double epsilon = 0.0;
  double delta = std::numeric_limits<double>::infinity();  // Δ > ε

  bool quadratic_only() const { return std::isinf(delta); }
  double scale() const { return quadratic_only() ? 1.0 : 2.0 * (delta - epsilon); }
  LossPart part(double z) const {
    const double a = std::abs(z);
    if (a <= epsilon) return LossPart::tube;
    return a < delta ? LossPart::quadratic : LossPart::linear;
  }
  double value(double z) const { return eps_delta_loss(z, epsilon, delta) / scale(); }
  // ℓ̃'(z): 0 in the tube, 2 sign(z)(|z| − ε)/scale on the quadratic part, ±2(Δ − ε)/scale = ±1 beyond.
  double derivative(double z) const {
    const double a = std::abs(z), s = z < 0 ? -1.0 : 1.0;
    if (a <= epsilon) return 0.0;
    if (a < delta) return 2.0 * s * (a - epsilon) / scale();
    return s * 2.0 * (delta - epsilon) / scale();
  }
  // The generalised second derivative (eq. 3.109's diagonal): 2/scale on the quadratic part, else 0.
  double curvature(double z) const { return part(z) == LossPart::quadratic ? 2.0 / scale() : 0.0; }
};

}  // namespace apibrm::svr
