// Batch solver of the API-BRMε dual (3.52): sequential minimal optimisation in the 2n variables
// (α, α*) with per-sample bias coefficient c_t and box bound C_t.
//   - Working-set selection: second order (Fan, Chen & Lin 2005, as in LIBSVM), on the variables
//     rescaled by |c_t| so that the equality constraint Σ c_t(α_t − α*_t) = 0 has unit coefficients.
//   - Stopping: the max-violating-pair gap m(β) − M(β) < tolerance (LIBSVM's -e, same units when c_t = 1).
//   - Shrinking (LIBSVM's rule, per sample), a kernel-row cache (KernelRowCache) unless rows are stored.
//   - Without bias (use_bias = false) there is no equality constraint: greedy coordinate descent on
//     single variables with the same stopping rule.
// Only f = K̃β (n values) is kept, not a 2n gradient: every variable's gradient is read off f.
#pragma once

#include "core/kernels/kernel_matrix.h"
#include "core/svr/problem.h"
#include "core/svr/settings.h"
#include "core/svr/solution.h"

namespace apibrm::svr {

// Solves from β = 0. The kernel must be symmetric positive semi-definite.
Solution solve_smo(const KernelMatrix& kernel, const Problem& problem, const SmoSettings& settings = {});

}  // namespace apibrm::svr
