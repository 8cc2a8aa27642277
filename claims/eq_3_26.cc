// Eq. 3.26 (thesis lines 3467-3479), Jensen: E_{s'}[ℓ_ε(Q − T̂^πQ)] ≥ ℓ_ε(Q − T^πQ), with equality
// where every sample residual lies inside the tube; exact on chain walk for Q̂_1 and π_0.
#include <algorithm>
#include <cmath>

#include "claims/ledger.h"
#include "claims/losses.h"

namespace apibrm::theory {

Claim claim_eq_3_26(const LedgerContext& c) {
  const TabularMdp& mdp = c.run.mdp;
  const Index ns = mdp.num_states();
  const int na = mdp.num_actions();
  const Matrix& q1 = c.run.q.front();
  const double eps = c.base.number("svr.epsilon");
  const Vector v1 = TabularMdp::state_values(q1, c.run.pi.front());
  double empirical = 0, population = 0, inside_gap = 0;
  long inside = 0;
  for (Index s = 0; s < ns; ++s)
    for (int a = 0; a < na; ++a) {
      const double w = c.run.nu(s * na + a);
      double e_loss = 0, e_d = 0, max_abs = 0;
      for (Index t = 0; t < ns; ++t) {
        const double p = mdp.transition(a)(s, t);
        if (p == 0) continue;
        const double d = q1(s, a) - mdp.rewards()(s, a) - mdp.gamma() * v1(t);
        e_loss += p * eps_loss(d, eps);
        e_d += p * d;
        max_abs = std::max(max_abs, std::abs(d));
      }
      empirical += w * e_loss;
      population += w * eps_loss(e_d, eps);
      if (max_abs <= eps) {
        ++inside;
        inside_gap = std::max(inside_gap, std::abs(e_loss - eps_loss(e_d, eps)));
      }
    }
  return {"eq. 3.26", "the empirical ε-insensitive BR loss overestimates the true one (Jensen); unbiased inside the tube",
          "3467-3479", "exact on chain walk for Q̂_1 and π_0: ν-weighted E_{s'}[ℓ_ε(d)] against ℓ_ε(E_{s'} d)",
          empirical >= population - 1e-15 && inside_gap <= 1e-15 ? Verdict::holds : Verdict::fails,
          "E[L̂] = " + num(empirical) + " ≥ L = " + num(population) + " (bias " + num(empirical - population) + "); " +
              (inside > 0 ? std::to_string(inside) + " pairs have every sample residual inside the tube, largest gap there " +
                                num(inside_gap)
                          : std::string("no pair has all its sample residuals inside the tube here (the 0.1 slip noise "
                                        "spreads them), so the equality part is not exercised"))};
}

}  // namespace apibrm::theory
