// Least-squares policy iteration on a fixed data set (Lagoudakis & Parr 2003; thesis §2.8,
// lines 2315-2484) and its Bellman-residual twin LSBRM (thesis eq. 2.42's least-squares form).
// Policy k + 1 is greedy(Q_k) with Q_k = φᵀ w_k, w_0 = 0 (so π_1 takes action 0 everywhere: ties
// go to the lowest action index). Each evaluation solves A w = b with, over the transitions t,
//   LSTD-Q (lspi):  A = λI + Σ φ_t (φ_t − γ(1 − d_t) φ'_t)ᵀ,   b = Σ φ_t r_t
//   LSBRM (lsbrm):  A = λI + Σ u_t u_tᵀ,  u_t = φ_t − γ(1 − d_t) φ'_t,   b = Σ u_t r_t
// where φ_t = φ(s_t, a_t) and φ'_t = φ(s'_t, π(s'_t)); a terminal transition (d_t = 1) has no
// next-state term. λI is dlib's ridge (default λ = 0.01), and w = A⁺ b (a pseudo-inverse, as dlib).
// LSBRM with one sampled next state minimises the empirical squared residual, which is biased
// under stochastic transitions (thesis §2.8); it is the plain least-squares baseline.
// Stops when the greedy actions at the next states are unchanged (then the next iteration would
// return the same w), when ‖w_k − w_{k−1}‖ ≤ tolerance (dlib's test), or after max_iterations.
// requires: a non-empty data set of the basis' domain; γ in [0, 1); settings valid.
// ensures:  at most max_iterations records; the last w solves (A + λI) w = b for the last policy;
//           stop names the rule that ended the run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/mdp/transition.h"
#include "core/rl/baselines/linear_basis.h"

namespace apibrm {

enum class LinearFit { lstd_q, bellman_residual };

struct LspiSettings {
  double lambda = 0.01;     // ridge λ (dlib's default)
  int max_iterations = 20;  // policy iterations
  double tolerance = 1e-6;  // on ‖w_k − w_{k−1}‖₂ (0: only the policy test and the cap)
  LinearFit fit = LinearFit::lstd_q;
  void validate() const;    // ConfigError naming lspi.lambda, lspi.iterations, lspi.tolerance
};

struct LspiIteration {
  int iteration = 0;
  double weight_change = 0.0;  // ‖w_k − w_{k−1}‖₂
  long policy_changes = 0;     // transitions whose greedy next action changed with w_k
};

struct LspiResult {
  std::shared_ptr<const LinearQFunction> q;  // the last Q_k
  std::vector<LspiIteration> iterations;
  std::string stop;  // "policy unchanged", "weight change <= tolerance" or "iteration cap"
};

LspiResult lspi(const Dataset& data, const LinearBasis& basis, double gamma, const LspiSettings& settings);

}  // namespace apibrm
