// Bellman-residual norms (thesis §3.7, eq. 3.23): BR = Q − T^π Q with
//   T^π Q(s, a) = E[r + γ (1 − d) Σ_a' π(a'|s') Q(s', a')], s' ~ P(·|s, a), d = 1 at a terminal transition.
//   Exact on a finite MDP, in sup norm and in L1(ν), L2(ν) for a distribution ν over (s, a) (uniform
//   when ν is empty).
//   Through a generative model (continuous domains): at every point (s_i, a_i) of a sample from ν,
//   m ≥ 2 independent next-state draws give residuals d_ik = Q(s_i, a_i) − r_ik − γ(1 − d) Σ π Q(s'_ik, ·).
//   ‖BR‖²_{2,ν} is estimated without the double-sampling bias by the U-statistic
//   (1/n) Σ_i [ (Σ_k d_ik)² − Σ_k d_ik² ] / (m(m − 1)), whose terms are products of independent
//   draws (E[d_k d_l] = BR², k ≠ l), while the naive mean of d² adds the variance of r + γQ(s').
//   ‖BR‖_{1,ν} is estimated by (1/n) Σ_i |mean_k d_ik| (biased upward by O(1/√m)) and the sup norm by
//   the largest |mean_k d_ik| over the sample. Interval: normal, over the points, for ‖BR‖²_{2,ν} only
//   (its coverage is measured by `check coverage`); ‖BR‖_{1,ν} has none, as its bias does not vanish
//   with n (docs/DEVIATIONS.md T12).
#pragma once

#include <utility>
#include <vector>

#include "core/mdp/domain.h"
#include "core/mdp/tabular_mdp.h"
#include "core/rl/policy.h"
#include "core/rl/q_function.h"

namespace apibrm::theory {

struct ResidualNorms {
  double sup = 0.0;
  double l1 = 0.0;
  double l2 = 0.0;
};

// The exact norms of BR = Q − T^π Q on a finite MDP.
//   requires: q of shape |S| × |A| (q(s, a)); pi of shape |S| × |A|, each row a distribution over
//             actions (TabularPolicy); nu empty (uniform over the |S|·|A| pairs) or |S| × |A|,
//             non-negative, summing to 1 (std::invalid_argument, a caller's bug, for another shape).
//   ensures:  sup = max |BR|, l1 = Σ ν |BR|, l2 = (Σ ν BR²)^½; each ≥ 0.
ResidualNorms bellman_residual(const TabularMdp& mdp, const Matrix& q, const TabularPolicy& pi,
                               const Matrix& nu = Matrix());

struct ResidualEstimate {
  double l1 = 0.0;                                 // ‖BR‖_{1,ν} estimate, biased upward by O(1/√m)
  double l2_squared = 0.0, l2_squared_half = 0.0;  // unbiased ‖BR‖²_{2,ν} and half-width
  double l2 = 0.0;                                 // √max(0, l2_squared)
  double naive_l2_squared = 0.0;                   // mean of d², biased by the next-state variance
  double sup = 0.0;                                // max_i |mean_k d_ik|
  long points = 0;
  int draws = 0;
};

// The estimated norms of BR on a sample from ν (a U-statistic over pairs of next-state draws).
//   requires: points a non-empty sample (s_i, a_i) from ν with states of domain.state_dim() and
//             actions in [0, num_actions); draws = m ≥ 2 next-state draws per point; level in (0, 1)
//             (InputError for no points, ConfigError naming draws or level).
//   ensures:  l2_squared unbiased for ‖BR‖²_{2,ν} with l2_squared_half its half-width at `level`;
//             points = |points|, draws = m.
ResidualEstimate estimate_bellman_residual(const Domain& domain, const QFunction& q, const Policy& pi,
                                           const std::vector<std::pair<State, Action>>& points, int draws, Rng& rng,
                                           double level = 0.95);

}  // namespace apibrm::theory
