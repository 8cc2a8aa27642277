// The exact line search of the primal solvers (primal_newton.h, low_rank_primal.h) on their
// piecewise-quadratic objective P(x + ρh) = φ(ρ), x = (β or θ, b):
//   φ'(ρ) = a + ρq + Σ_t C_t ℓ̃'(z_t + ρ dz_t) dz_t,
// where a + ρq is the regulariser's slope (a = hᵀK̃β, q = hᵀK̃h for the kernel expansion; a = hᵀθ,
// q = hᵀh in an orthonormal basis) and dz the residuals' change per unit ρ. φ' is continuous,
// piecewise linear and non-decreasing (ℓ̃ is convex with a piecewise-constant ℓ̃'').
//   requires: z, dz, C of one length; q ≥ 0; h a descent direction (φ'(0) < 0) for a step > 0.
//   ensures:  exact_step ≥ 0 with φ'(ρ) = 0 to rounding; 0 when φ'(0) ≥ 0 to rounding (no descent).
#pragma once

#include "core/svr/eps_delta_loss.h"
#include "core/types.h"

namespace apibrm::svr {

struct Line {
  const Vector& z;
  const Vector& dz;
  const Vector& C;
  double a, q;
  const EpsDeltaLoss& loss;

  // φ'(ρ); with scale, also the sum of the magnitudes of its terms (rounding's yardstick).
  double slope(double rho, double* scale = nullptr) const;
  double curvature(double rho) const;  // φ'' on the piece to the right of ρ
};

// The exact minimiser ρ ≥ 0 of φ: the root of φ', by Newton's method on its linear pieces inside a
// bracket (bisection when a step leaves it). ρ = 1 is returned exactly when φ'(1) is zero to
// rounding (or the root is within 1e-8 of 1), so that a full Newton step is recognised as one.
double exact_step(const Line& line);

}  // namespace apibrm::svr
