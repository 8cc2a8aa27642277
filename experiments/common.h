// Pieces every experiment shares: the validated domain / state-action map / kernel of a config,
// exact evaluation helpers for finite domains, number formatting.
#pragma once

#include <memory>
#include <string>

#include "core/kernels/state_action_rbf.h"
#include "core/mdp/domain.h"
#include "core/rl/q_function.h"
#include "experiments/config.h"

namespace apibrm::experiments {

struct Setup {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<StateActionMap> map;
  std::unique_ptr<StateActionRbf> kernel;
  long seed = 0;
};

// Validates domain.*, kernel.* and experiment.seed; ConfigError names the key.
Setup make_setup(const Config& config);

std::string fmt(double v);
std::string policy_string(const DeterministicPolicy& pi, const std::vector<std::string>& names);
// Q(s, ·) on every state of a finite domain.
Matrix tabulate(const QFunction& q, const Domain& domain, Index num_states);

// Exact quality of greedy(Q) on a finite MDP: loss max_s V* − V^π and score mean_s V^π(s).
struct GreedyQuality {
  DeterministicPolicy policy;
  double loss = 0.0;
  double score = 0.0;
};
GreedyQuality greedy_quality(const QFunction& q, const Domain& domain, const TabularMdp& mdp, const Vector& v_star);

}  // namespace apibrm::experiments
