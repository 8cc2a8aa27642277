// Theorem 4.3 (thesis lines 6528-6580), error propagation:
//   ‖Q* − Q^{π_K}‖_{1,ρ} ≤ 2γ/(1 − γ)² [C_PI^{1/2} E(ε) + γ^{K−1} R_max],
// on the chain-walk run's iterations K = 1..10, with exact concentrability and residuals.
#include <algorithm>

#include "theory_checks/bounds.h"
#include "claims/ledger.h"

namespace apibrm::theory {

Claim claim_thm_4_3(const LedgerContext& c) {
  const TabularMdp& mdp = c.run.mdp;
  const Index np = mdp.num_states() * mdp.num_actions();
  const Vector rho = Vector::Constant(np, 1.0 / static_cast<double>(np));
  const double r_max = std::max(1e-300, mdp.rewards().cwiseAbs().maxCoeff());
  bool all_fms = true, all_thesis = true;
  double max_ratio = 0, loss_k = 0, rhs_k = 0;
  for (int k = 1; k <= c.K; ++k) {
    const BoundCheck b = check_api_bound(mdp, std::vector<Matrix>(c.run.q.begin(), c.run.q.begin() + k),
                                         std::vector<TabularPolicy>(c.run.pi.begin(), c.run.pi.begin() + k), rho, c.run.nu, r_max);
    all_fms = all_fms && b.loss <= b.fms.rhs;
    all_thesis = all_thesis && b.loss <= b.thesis.rhs;
    max_ratio = std::max(max_ratio, b.loss / b.fms.rhs);
    if (k == c.K) {
      loss_k = b.loss;
      rhs_k = b.fms.rhs;
    }
  }
  return {"Thm 4.3", "error propagation: ‖Q* − Q^{π_K}‖_{1,ρ} ≤ 2γ/(1 − γ)² [C_PI^{1/2} E(ε) + γ^{K−1} R_max]", "6528-6580",
          "chain walk, K = 1..10, exact C_PI,ρ,ν(K, r) (sup over deterministic policies), exact ‖ε_k‖_{2,ν}, ρ uniform, ν the "
          "data (also `apibrm check bound`)",
          all_fms && all_thesis ? Verdict::holds : Verdict::fails,
          "holds for every K in the FMS 2010 and the printed form; largest loss/bound ratio " + num(max_ratio, 3) +
              "; at K = 10 loss " + num(loss_k) + ", bound " + num(rhs_k) + " (vacuous: a loss is at most R_max/(1 − γ) = " +
              num(r_max / (1 - mdp.gamma())) + ")",
          {},
          {},
          {},
          {{"one sample", Verdict::not_run, "`apibrm check bound` does not run on the circle yet (C_PI for the von Mises ρ is exact there)"}}};
}

}  // namespace apibrm::theory
