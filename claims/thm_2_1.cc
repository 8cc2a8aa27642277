// Theorem 2.1 (thesis lines 2290-2297): the API error bound
//   limsup_k ‖Q̂_k − Q*‖∞ ≤ (δ + 2γε)/(1 − γ)²,
// with ε = max_k ‖Q̂_k − Q^{π_k}‖∞ and δ = max_k ‖T^{π_{k+1}}Q̂_k − T*Q̂_k‖∞, exact on chain walk.
#include <algorithm>

#include "claims/ledger.h"

namespace apibrm::theory {

Claim claim_thm_2_1(const LedgerContext& c) {
  const TabularMdp& mdp = c.run.mdp;
  const double gamma = mdp.gamma();
  const int na = mdp.num_actions();
  double eps = 0, delta = 0, lhs_hat = 0, lhs_pi = 0;
  for (int k = 0; k < c.K; ++k) {
    const Matrix& qk = c.run.q[static_cast<size_t>(k)];
    eps = std::max(eps, (qk - mdp.evaluate(c.run.pi[static_cast<size_t>(k)])).cwiseAbs().maxCoeff());
    const TabularPolicy next = TabularMdp::to_stochastic(TabularMdp::greedy(qk), na);
    delta = std::max(delta, (mdp.bellman(qk, next) - mdp.bellman_optimal(qk)).cwiseAbs().maxCoeff());
    if (k >= c.K / 2) {  // the limsup over the second half of the iterations
      lhs_hat = std::max(lhs_hat, (qk - c.q_star).cwiseAbs().maxCoeff());
      lhs_pi = std::max(lhs_pi, (mdp.evaluate(next) - c.q_star).cwiseAbs().maxCoeff());
    }
  }
  const double rhs = (delta + 2 * gamma * eps) / ((1 - gamma) * (1 - gamma));
  return {"Thm 2.1", "API error bound: limsup ‖Q̂_k − Q*‖∞ ≤ (δ + 2γε)/(1 − γ)²", "2290-2297",
          "chain walk, 10 iterations; ε = max_k ‖Q̂_k − Q^{π_k}‖∞ and δ = max_k ‖T^{π_{k+1}}Q̂_k − T*Q̂_k‖∞ exact (greedy "
          "improvement: δ = 0); limsup over k = 6..10",
          lhs_hat <= rhs && lhs_pi <= rhs ? Verdict::holds : Verdict::fails,
          "ε = " + num(eps) + ", δ = " + num(delta) + ", bound " + num(rhs) + "; limsup ‖Q̂_k − Q*‖∞ = " + num(lhs_hat) +
              ", limsup ‖Q^{π_k} − Q*‖∞ = " + num(lhs_pi) + " (the bound is " + num(rhs / std::max(lhs_hat, 1e-300), 3) +
              "× the measured value)"};
}

}  // namespace apibrm::theory
