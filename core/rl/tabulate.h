// Q̂ on a finite domain as a table, and the exact quality of its greedy policy.
//   requires: a finite domain (tabular_index defined) with num_states states; v_star of them;
//             names one per action.
//   ensures:  tabulate gives num_states × |A|; greedy_quality's loss = max_s (V* − V^π) ≥ 0 to
//             rounding and score = mean_s V^π(s), both exact (policy evaluation of the MDP).
#pragma once

#include <string>
#include <vector>

#include "core/mdp/domain.h"
#include "core/mdp/tabular_mdp.h"
#include "core/rl/policy.h"
#include "core/rl/q_function.h"

namespace apibrm {

// Q(s, ·) on every state of a finite domain (num_states × |A|).
Matrix tabulate(const QFunction& q, const Domain& domain, Index num_states);

// The inverse of tabulate: Q(s, ·) = row tabular_index(s) of a table over a finite domain's states.
class TableQFunction final : public QFunction {
 public:
  TableQFunction(const Domain& d, Matrix q) : d_(d), q_(std::move(q)) {}
  Vector values(const State& s) const override { return q_.row(d_.tabular_index(s)).transpose(); }

 private:
  const Domain& d_;
  Matrix q_;
};

// π(·|s) = row tabular_index(s) of a TabularPolicy.
class TablePolicy final : public Policy {
 public:
  TablePolicy(const Domain& d, TabularPolicy pi) : d_(d), pi_(std::move(pi)) {}
  int num_actions() const override { return static_cast<int>(pi_.cols()); }
  Vector distribution(const State& s) const override { return pi_.row(d_.tabular_index(s)).transpose(); }

 private:
  const Domain& d_;
  TabularPolicy pi_;
};

// The policy as one action name per state ("RRRRLLLL").
std::string policy_string(const DeterministicPolicy& pi, const std::vector<std::string>& names);

// Exact quality of greedy(Q) on a finite MDP: loss max_s V* − V^π and score mean_s V^π(s).
struct GreedyQuality {
  DeterministicPolicy policy;
  double loss = 0.0;
  double score = 0.0;
};
GreedyQuality greedy_quality(const QFunction& q, const Domain& domain, const TabularMdp& mdp, const Vector& v_star);

}  // namespace apibrm
