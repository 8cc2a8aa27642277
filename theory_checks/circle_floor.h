// The single-sample bias of the BRM loss on the circle, measured (thesis eq. 3.26; docs/DEVIATIONS.md
// T15): the population minimisers of API-BRMε's first policy evaluation (π₀ = action 0) at the
// regularisation λ_n of Theorem 4.2's rule, by a deterministic quadrature of the population over
// the states x_i = (i + ½)/S and every action:
//   "one sample"  — M next states x_i + d_a + σ z_m (mod 1) per (x_i, a), the equal-probability
//                   Gaussian nodes z_m = Φ⁻¹((m − ½)/M), each its own sample (per_transition): the
//                   minimiser of E_ξ ℓ_ε(r + γQ(x′, π₀) − Q(x, a)) + λ‖Q‖², what the single-sample
//                   BRM tends to as n → ∞ at λ;
//   "expectation" — one sample per (x_i, a) whose next-state term is the exact expectation
//                   (sampling.next_state = "expectation", law points): the minimiser of
//                   ℓ_ε(r + γ E Q(x′, π₀) − Q(x, a)) + λ‖Q‖², the generative-model remedy's limit.
// C = 1/(2 |D_q| λ) with |D_q| the quadrature's samples (S·A·M or S·A), so each objective is the
// population one at λ. The residual and the error against Q^{π₀} are exact (circle_rate.h).
//   requires: the circle with kernel.type = "periodic"; n ≥ 1; states ≥ 8, nodes ≥ 2; h_norm2 > 0.
//   ensures:  two rows, "one sample" first; residual, q_error ≥ 0.
#pragma once

#include <string>
#include <vector>

#include "config/config.h"

namespace apibrm::theory {

struct FloorRow {
  std::string next_states;  // "one sample" or "expectation"
  long n = 0;               // the λ_n rule's n
  double lambda = 0.0, C = 0.0, residual = 0.0, q_error = 0.0;
};

std::vector<FloorRow> circle_floor(const Config& config, long n, int states, int nodes);

}  // namespace apibrm::theory
