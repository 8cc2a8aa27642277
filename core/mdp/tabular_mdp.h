// A finite MDP with its exact model, and exact dynamic programming on it.
//   P[a](s, s') transition probabilities, R(s, a) expected reward, γ the discount.
//   Terminal states are absorbing with value 0 (Q(terminal, ·) = 0, docs/ARCHITECTURE.md).
// Policy evaluation solves the Bellman equation exactly: (I − γ P^π) V = R^π, then
// Q^π(s,a) = R(s,a) + γ Σ_s' P(s'|s,a) V^π(s')  (thesis §2.2; used as ground truth for Q̂).
// requires: |A| matrices |S| × |S|, each row a distribution; rewards |S| × |A|; γ in [0, 1);
//           policies |S| × |A| with rows distributions (deterministic: an action per state).
// ensures:  evaluate solves (I − γP^π)V = R^π exactly (LU); policy_iteration ends at an optimal
//           policy (Howard) with its Q*; greedy ties to the lowest action (or within tol).
#pragma once

#include <vector>

#include "core/types.h"

namespace apibrm {

// A stochastic policy on a finite MDP: pi(s, a) = π(a|s); rows sum to 1.
using TabularPolicy = Matrix;
// A deterministic policy: one action per state.
using DeterministicPolicy = std::vector<Action>;

class TabularMdp {
 public:
  TabularMdp(std::vector<Matrix> transitions, Matrix rewards, double gamma,
             std::vector<bool> terminal = {});

  Index num_states() const { return rewards_.rows(); }
  int num_actions() const { return static_cast<int>(transitions_.size()); }
  double gamma() const { return gamma_; }
  const Matrix& transition(Action a) const { return transitions_[static_cast<size_t>(a)]; }
  const Matrix& rewards() const { return rewards_; }
  bool is_terminal(Index s) const { return terminal_[static_cast<size_t>(s)]; }

  // Exact Q^π for a stochastic or deterministic policy (N × |A|).
  Matrix evaluate(const TabularPolicy& pi) const;
  Matrix evaluate(const DeterministicPolicy& pi) const;
  // Bellman operators on Q: (T^π Q)(s,a) = R(s,a) + γ Σ_s' P(s'|s,a) Σ_a' π(a'|s') Q(s',a');
  // (T* Q) with max over a'. Terminal states map to 0.
  Matrix bellman(const Matrix& q, const TabularPolicy& pi) const;
  Matrix bellman_optimal(const Matrix& q) const;

  struct ValueIterationResult {
    Matrix q;
    int iterations = 0;
    double residual = 0.0;  // ‖T*Q − Q‖∞ at exit
  };
  ValueIterationResult value_iteration(double tolerance = 1e-12, int max_iterations = 100000) const;

  struct PolicyIterationResult {
    Matrix q;
    DeterministicPolicy policy;
    int iterations = 0;
  };
  // Howard's policy iteration from `start` (all action 0 when empty); exact evaluation at each step.
  PolicyIterationResult policy_iteration(DeterministicPolicy start = {}, int max_iterations = 1000) const;

  static TabularPolicy to_stochastic(const DeterministicPolicy& pi, int num_actions);
  // argmax_a Q(s,a), ties to the lowest action index (within `tie` absolute tolerance).
  static DeterministicPolicy greedy(const Matrix& q, double tie = 0.0);
  // V(s) = Σ_a π(a|s) Q(s,a).
  static Vector state_values(const Matrix& q, const TabularPolicy& pi);

 private:
  std::vector<Matrix> transitions_;
  Matrix rewards_;
  double gamma_;
  std::vector<bool> terminal_;
};

}  // namespace apibrm
