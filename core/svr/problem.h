// The API-BRMε dual (thesis eq. 3.52, with per-sample bias coefficients c_t and per-sample box
// bounds C_t; docs/ARCHITECTURE.md, "The math contract", and docs/DEVIATIONS.md K1):
//   min_β  ½ βᵀ K̃ β + ε Σ_t |β_t| − Σ_t r_t β_t
//   s.t.   Σ_t c_t β_t = 0   (only with a bias term),   −C_t ≤ β_t ≤ C_t,
// where β_t = α_t − α*_t. The primal model is D̂Q(z_t) = ⟨Ψ̂_t, w⟩ + c_t b, w = Σ_t β_t Ψ̂_t.
// With all c_t equal and all C_t = C this is LIBSVM's ε-SVR (-s 3) on a precomputed kernel.
//   requires: target, bias_coef, box of one length n ≥ 1 (validate() checks every field).
//   ensures:  validate() returns only for a well-posed dual (a ConfigError names the first bad field).
#pragma once

#include "core/svr/settings.h"
#include "core/types.h"

namespace apibrm::svr {

struct Problem {
  Vector target;     // r_t
  Vector bias_coef;  // c_t > 0 (all 1 for plain ε-SVR; 1 − γ(1 − d_t) for API-BRMε)
  Vector box;        // C_t > 0
  ProblemSettings settings;  // ε and the bias switch

  Index size() const { return target.size(); }
  // Throws ConfigError naming the first bad field (sizes, C_t ≤ 0, ε < 0, c_t ≤ 0, non-finite values).
  void validate() const;
  // All c_t = 1, all C_t = C.
  static Problem uniform(Vector target, double C, double epsilon, bool use_bias = true);
};

}  // namespace apibrm::svr
