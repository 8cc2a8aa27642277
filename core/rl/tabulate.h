// Q̂ on a finite domain as a table, and the exact quality of its greedy policy.
#pragma once

#include <string>
#include <vector>

#include "core/mdp/domain.h"
#include "core/mdp/tabular_mdp.h"
#include "core/rl/q_function.h"

namespace apibrm {

// Q(s, ·) on every state of a finite domain (num_states × |A|).
Matrix tabulate(const QFunction& q, const Domain& domain, Index num_states);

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
