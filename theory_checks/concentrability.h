// Concentrability coefficients of the error propagation of Theorem 4.3 (thesis Definition 4.2,
// eqs. 4.14 and 4.16; Farahmand, Munos & Szepesvári 2010 [36], Theorem 3 with p = 1), exactly on a
// finite MDP. Distributions live on state-action pairs, index s·|A| + a, and propagate by
//   (μ P^π)(s', a') = Σ_{s,a} μ(s, a) P(s'|s, a) π(a'|s').
//   c_PI1,ρ,ν(m1, m2; π) = ( Σ_{(s,a)} μ(s,a)² / ν(s,a) )^{1/2},  μ = ρ (P^{π*})^{m1} (P^π)^{m2}
//     (= ‖dμ/dν‖_{2,ν}; ∞ when μ is not absolutely continuous w.r.t. ν). This is the FMS 2010
//     form. The thesis prints μ = ρ (P^{π*})^{m1} (P^{π*})^{m2} (line 6529, docs/DEVIATIONS.md T1),
//     which makes c independent of π; `ConcentrabilityForm::thesis` evaluates that reading.
//   C_PI,ρ,ν(K, r) = ((1 − γ)/2)² sup_{π'_0..π'_K} Σ_{k=0}^{K−1} a_k^{2(1−r)}
//       ( Σ_{m≥0} γ^m [ c(K − k − 1, m + 1; π'_{k+1}) + c(K − k, m; π'_k) ] )²,
//     a_k = (1 − γ) γ^{K−k−1} / (1 − γ^{K+1}). The sup runs over the deterministic policies
//     (|A|^{|S|} of them; a lower bound of the sup over stochastic ones), by dynamic programming
//     over k on the pairs (π'_k, π'_{k+1}). The series over m is truncated where its remainder is
//     below `tail` (c ≤ (max 1/ν)^{1/2} bounds every term).
//   requires: rho, nu distributions over the N·|A| pairs; policies |S| × |A| of the MDP;
//             m1, m2, K ≥ 0; r in [0, 1]; tail > 0; 0 ≤ k < K.
//   ensures:  c1 ≥ 0 (∞ when μ is not absolutely continuous w.r.t. ν); C_PI ≥ 0 with its maximiser
//             of K + 1 policies; a_k > 0 and Σ_k a_k < 1.
#pragma once

#include <vector>

#include "core/mdp/tabular_mdp.h"

namespace apibrm::theory {

enum class ConcentrabilityForm { fms2010, thesis };

// M[(s,a), (s',a')] = P(s'|s,a) π(a'|s').
Matrix state_action_kernel(const TabularMdp& mdp, const TabularPolicy& pi);

// c_PI1,ρ,ν(m1, m2; π); rho and nu are distributions over state-action pairs (size N·|A|).
double concentrability_c1(const TabularMdp& mdp, const Vector& rho, const Vector& nu, const TabularPolicy& pi_star,
                          const TabularPolicy& pi, int m1, int m2, ConcentrabilityForm form = ConcentrabilityForm::fms2010);

struct CpiResult {
  double value = 0.0;
  std::vector<DeterministicPolicy> maximiser;  // π'_0..π'_K
  int series_terms = 0;                         // m = 0..series_terms − 1
};

CpiResult concentrability_cpi(const TabularMdp& mdp, const Vector& rho, const Vector& nu, const TabularPolicy& pi_star,
                              int K, double r, ConcentrabilityForm form = ConcentrabilityForm::fms2010, double tail = 1e-10);
// The same for several r at once (the c series are computed once).
std::vector<CpiResult> concentrability_cpi(const TabularMdp& mdp, const Vector& rho, const Vector& nu,
                                           const TabularPolicy& pi_star, int K, const std::vector<double>& rs,
                                           ConcentrabilityForm form = ConcentrabilityForm::fms2010, double tail = 1e-10);

// a_k of Theorem 4.3, k = 0..K−1.
double error_propagation_weight(double gamma, int K, int k);

}  // namespace apibrm::theory
