// Batch solver of the API-BRMε dual (3.52): sequential minimal optimisation in the 2n variables
// (α, α*) with per-sample bias coefficient c_t and box bound C_t.
//   - Working-set selection: second order (Fan, Chen & Lin 2005, as in LIBSVM), on the variables
//     rescaled by |c_t| so that the equality constraint Σ c_t(α_t − α*_t) = 0 has unit coefficients.
//   - Stopping: the max-violating-pair gap m(β) − M(β) < tolerance (LIBSVM's -e, same units when c_t = 1).
//   - Shrinking (LIBSVM's rule, per sample), a kernel-row cache (KernelRowCache) unless rows are stored.
//   - Active-set polishing (with a bias) once a solve has made SmoSettings::polish_after pair steps
//     (10^5), then every polish_every (1000): the free variables solve the equality-constrained QP on
//     their face exactly (a (|F|+1)² system) and move toward it as far as the box allows, a smaller
//     face when a variable reaches its bound; f is recomputed from β before a polished solve stops.
//     A solve that converges in fewer than polish_after steps is plain SMO, bit for bit.
//   - Without bias (use_bias = false) there is no equality constraint: greedy coordinate descent on
//     single variables with the same stopping rule.
// A warm start (β, K̃β) replaces β = 0 (the decomposition solver's subproblems).
// Only f = K̃β (n values) is kept, not a 2n gradient: every variable's gradient is read off f.
#pragma once

#include "core/kernels/kernel_matrix.h"
#include "core/svr/problem.h"
#include "core/svr/settings.h"
#include "core/svr/solution.h"

namespace apibrm::svr {

// A feasible starting point: β with |β_t| ≤ C_t (and Σ c_t β_t = 0 with a bias), and f = K̃β.
// The decomposition solver (decomposition.h) starts each working set's solve from its current β.
struct WarmStart {
  Vector beta;
  Vector f;
};

// Solves from β = 0, or from `start`.
// requires: a valid problem and settings (ConfigError naming the value); a symmetric positive
//           semi-definite kernel of the problem's size and a start of that size inside the box
//           (std::logic_error otherwise: a caller's bug).
// ensures:  status converged (dual_gap below settings.tolerance), max_iter, or numerical_failure
//           when β or the objective is not finite; iterations = pairs updated.
Solution solve_smo(const KernelMatrix& kernel, const Problem& problem, const SmoSettings& settings = {},
                   const WarmStart* start = nullptr);

}  // namespace apibrm::svr
