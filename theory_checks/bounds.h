// The error-propagation bound of Theorem 4.3 (thesis eq. 4.15; Farahmand, Munos & Szepesvári 2010,
// Theorem 3 with p = 1) evaluated with exact quantities on a finite MDP, against the measured
// performance loss ‖Q* − Q^{π_K}‖_{1,ρ} of the greedy policy π_K = greedy(Q_{K−1}).
//   FMS 2010:  2γ/(1−γ)² [ inf_r C_PI(K, r)^{1/2} (Σ_k a_k^{2r} ‖ε_k‖²_{2,ν})^{1/2} + γ^{K−1} R_max ]
//   thesis:    2γ/(1−γ)² [ inf_r C_PI(K, r)^{1/2}  Σ_k a_k^{2r} ‖ε_k‖_{2,ν}        + γ^{K−1} R_max ]
//              with the thesis' reading of c_PI1 (docs/DEVIATIONS.md T1-T3),
//   ε_k = Q_k − T^{π_k} Q_k exactly, k = 0..K−1; inf over r on a grid of [0, 1].
//   requires: q and pis of one length K ≥ 1, each N × |A| of the MDP; rho, nu distributions over
//             the N·|A| pairs (nu > 0 where rho's propagations put mass, else C_PI is ∞); r_max > 0;
//             r_grid ≥ 2.
//   ensures:  loss ≥ 0 and residual_l2 of K entries, exact; each side's rhs ≥ its horizon term and is
//             the minimum over the r grid (r = its argmin).
#pragma once

#include <vector>

#include "core/mdp/tabular_mdp.h"
#include "theory_checks/concentrability.h"

namespace apibrm::theory {

struct BoundSide {
  double rhs = 0.0;        // the bound, at the best r
  double r = 0.0;          // argmin over the grid
  double concentrability = 0.0;  // C_PI(K, r) there
  double residual_term = 0.0;    // the E factor there
  double horizon_term = 0.0;     // γ^{K−1} R_max
};

struct BoundCheck {
  int K = 0;
  double loss = 0.0;  // ‖Q* − Q^{π_K}‖_{1,ρ}
  std::vector<double> residual_l2;  // ‖ε_k‖_{2,ν}, k = 0..K−1
  BoundSide fms, thesis;
};

// q[k] = Q_k (N × |A|) and pis[k] = π_k, the policy Q_k evaluates, k = 0..K−1; rho, nu over
// state-action pairs (index s·|A| + a); r_grid points on [0, 1].
BoundCheck check_api_bound(const TabularMdp& mdp, const std::vector<Matrix>& q, const std::vector<TabularPolicy>& pis,
                           const Vector& rho, const Vector& nu, double r_max, int r_grid = 21);

// One side of the bound at its best r: rs the grid of r, cpi[i] = C_PI(K, rs[i]) in that form,
// residual_l2 = ‖ε_k‖_{2,ν} for k = 0..K−1 (K = its size).
BoundSide best_bound_side(ConcentrabilityForm form, double gamma, const std::vector<double>& residual_l2, const std::vector<double>& rs,
                          const std::vector<double>& cpi, double r_max);

}  // namespace apibrm::theory
