// Test/bench helper: a reference for the batch solver (core/svr/smo.h) on the API-BRMε dual (3.52).
// It is the textbook second-order SMO of Fan, Chen & Lin (2005, working-set selection 2, as in
// LIBSVM's Solver) with no shrinking and no cache, written independently and plainly: the 2n
// variables x = (α, α*) with labels y = (+1, −1), rescaled by c_t (x̄ = c x) so that the equality
// constraint Σ c_t β_t = 0 reads Σ y x̄ = 0, on a dense matrix, with the explicit gradient
// G = Q̄ x̄ + p̄ of all 2n variables. Q̄_ab = y_a y_b K_ab / (c_a c_b), p̄ = (ε ∓ r)/c, box c_t C_t.
// Its stopping rule is LIBSVM's (m − M < tolerance, the same units as core/svr/smo.h).
#pragma once

#include "core/svr/problem.h"
#include "core/types.h"

namespace apibrm::testing {

struct ReferenceSmoResult {
  Vector beta;           // α − α*
  double bias = 0.0;     // the mean v over free variables, else the middle of the allowed interval
  long iterations = 0;   // pair steps made
  bool converged = false;
  double gap = 0.0;      // m − M at exit
  double objective = 0;  // ½ βᵀKβ + ε Σ(α + α*) − rᵀβ
};

// The problem must have a bias (Σ c_t β_t = 0). Stops when m − M < tolerance or after max_iterations.
ReferenceSmoResult reference_smo(const Matrix& kernel, const svr::Problem& problem, double tolerance, long max_iterations);

}  // namespace apibrm::testing
