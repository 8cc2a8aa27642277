// Online LSPI (Buşoniu, Ernst, De Schutter & Babuška 2010; thesis lines 8417-8442): every
// transition is processed once, into A = λI + Σ φ_t(φ_t − γ(1 − d_t) φ(s'_t, h(s'_t)))ᵀ and
// b = Σ φ_t r_t, with h the greedy policy current when the transition arrived; every policy period
// (K_θ = online.policy_period) the policy is improved: w = A⁻¹b, h = greedy(w). A⁻¹ is kept by
// Sherman–Morrison rank-one updates from A₀⁻¹ = I/λ, so a step costs O(r²), r the number of weights.
// requires: λ > 0; transitions of the basis' domain.
// ensures:  a_inverse() = (λI + Σ φ(φ − γφ')ᵀ)⁻¹ to rounding (Sherman–Morrison); q() greedy on
//           w = A⁻¹b after improve().
#pragma once

#include <memory>

#include "core/rl/baselines/linear_basis.h"
#include "core/rl/baselines/online_loop.h"

namespace apibrm {

class OnlineLspi final : public OnlineLearner {
 public:
  OnlineLspi(LinearBasis basis, double gamma, double lambda);  // λ > 0 (lspi.lambda)
  void observe(const Transition& t, Rng& rng) override;
  void improve() override;
  std::shared_ptr<const QFunction> q() const override { return q_; }
  const Matrix& a_inverse() const { return a_inv_; }
  const Vector& b() const { return b_; }

 private:
  LinearBasis basis_;
  double gamma_;
  Matrix a_inv_;
  Vector b_;
  std::shared_ptr<const LinearQFunction> q_;  // greedy h is greedy(q_)
};

}  // namespace apibrm
