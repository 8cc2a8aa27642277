// Pieces every experiment shares: the validated domain / state-action map / kernel of a config,
// exact evaluation helpers for finite domains, number formatting.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/kernels/state_action_rbf.h"
#include "core/mdp/domain.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/q_function.h"
#include "experiments/config.h"

namespace apibrm::experiments {

struct RunOutput {
  std::map<std::string, std::string> files;  // name → content (CSV tables, manifest.json)
  std::string summary;                       // the human-readable result summary
  nlohmann::json results;                    // headline numbers (also inside manifest.json)
};

// Adds manifest.json (resolved config, seed, version, compiler, results, timings, peak memory,
// file list) to out, and sets out.results.
void add_manifest(RunOutput& out, const Config& config, long seed, const nlohmann::json& results,
                  const nlohmann::json& timings);

// q_values.csv of a finite domain: Q̂, exact Q^π̂ of the learned greedy policy, Q*, both policies.
std::string q_values_csv(const Domain& domain, const Matrix& q_hat, const Matrix& q_pi_hat, const Matrix& q_star,
                         const DeterministicPolicy& pi_hat, const DeterministicPolicy& pi_star);

// api.formulation with "auto" resolved: merged_sa (§3.11) on finite domains, per_transition otherwise.
Formulation formulation_of(const Config& config, bool finite);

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
