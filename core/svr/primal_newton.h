// The primal solver of Appendix 3B: API-BRMε's policy evaluation (3.103) with the ε-Δ loss, by the
// finite Newton method (eqs. 3.107-3.110), on the same Problem / Settings / Solution contract as
// the dual solvers (smo.h, incremental.h). With per-sample c_t and C_t as in the dual (3.52):
//   min_{β, b}  P(β, b) = ½ βᵀK̃β + Σ_t C_t ℓ̃(z_t),   z = K̃β + c b − r,
// ℓ̃ = ℓ_{ε,Δ}/(2(Δ − ε)) for finite Δ, ℓ_{ε,∞} for Δ = ∞ (eps_delta_loss.h; DEVIATIONS T7). This is
// (3.103) times 1/(2λ) with λ = 1/(2nC) (eq. 3.16), b kept (the thesis drops it, line 5414).
// Its dual is (3.52) on the kernel K̃ + diag((Δ − ε)/C_t) (for Δ = ∞: + diag(1/(2C_t)), no box):
// the smoothing is a ridge on the dual, so as Δ → ε the solution meets the dual's, and at
// finite Δ it equals SMO on the shifted kernel (tests/core/svr/primal_newton_test.cc).
// Each Newton step (3.110, in Chapelle's form: the step premultiplied by K̃⁻¹) sets
//   β'_t = −C_t sign(z_t)               on the linear part (SV2: |β| = C, the dual's E),
//   β'_t = 0                            in the tube (nSV: the dual's R),
//   (K̃_QQ + diag(1/D_t)) β'_Q + c_Q b' = r_Q + ε s_Q − K̃_QL β'_L,   Σ_t c_t β'_t = 0
// on the quadratic part Q (SV1: the dual's S), D_t = C_t ℓ̃'' (1/D_t = (Δ − ε)/C_t), solved by a
// Cholesky factorisation of K̃_QQ + diag(1/D_t) (positive definite; LDLᵀ if rounding says otherwise)
// and the Schur complement in b'. An exact line search on the piecewise-quadratic P along the step
// follows, then an exact search in b alone (which the step cannot move when Q is empty). When a full
// step leaves every sample on its part, the point is the exact minimiser: finite termination.
#pragma once

#include "core/kernels/kernel_matrix.h"
#include "core/svr/eps_delta_loss.h"
#include "core/svr/problem.h"
#include "core/svr/settings.h"
#include "core/svr/solution.h"

namespace apibrm::svr {

// A starting point (β, b): a warm start from the previous policy's solution.
struct PrimalStart {
  Vector beta;
  double bias = 0.0;
};

// Solves from β = 0, b = 0 (with continuation in Δ, PrimalSettings::continuation) or from `start`.
// The returned Info has: iterations = Newton steps; objective = the dual objective (3.52) at β, as
// the dual solvers report it; kkt_violation = the stationarity of P in units of z (the largest
// distance from z_t to the residuals β_t allows: the tube at β_t = 0, ε + (|β_t|/C_t)(Δ − ε) inside,
// beyond Δ at |β_t| = C_t) and |∂P/∂b| / Σ_t c_t C_t; dual_gap = P(β, b) + D_Δ(β) ≥ 0, the duality gap of the smoothed
// problem (D_Δ the dual on the shifted kernel); sets from the loss parts of z (linear → error,
// quadratic → margin, tube → remaining).
// requires: settings and problem valid (ConfigError naming the value otherwise); kernel.size() ==
//           problem.size() and a start of that size (std::logic_error otherwise: a caller's bug).
// ensures:  status converged, max_iter, or numerical_failure when β or the objective is not finite.
Solution solve_primal_newton(const KernelMatrix& kernel, const Problem& problem, const PrimalSettings& settings = {},
                             const PrimalStart* start = nullptr);

// P(β, b) with the given loss (recomputes K̃β): what the solver minimises.
double primal_objective(const KernelMatrix& kernel, const Problem& problem, const EpsDeltaLoss& loss,
                        const Eigen::Ref<const Vector>& beta, double bias);

// The loss a problem and settings define: ε from the problem, Δ from the settings.
EpsDeltaLoss primal_loss(const Problem& problem, const PrimalSettings& settings);

}  // namespace apibrm::svr
