// Policy evaluation by simulation (thesis §5.4, "score of a policy", after Ernst et al. 2005 [26]):
//   Score^π = (1/|S₀|) Σ_{s₀ ∈ S₀} R̂^π(s₀),  R̂^π(s₀) = mean over `runs` Monte-Carlo episodes of
//   Σ_{t < T} γ^t r_t from s₀, each capped at `max_steps` (the episode caps of §5.6-5.9).
// Also reported: the mean number of steps before a terminal transition or the cap (balancing
// steps), the fraction of episodes that survived to the cap without reaching a terminal state
// (balancing tasks), and the fraction that ended at the goal (StepResult::goal: the car at the top,
// the bicycle within the goal radius). The policy is given domain.acting_state(s) (§5.9's ψ_goal).
//   requires: options valid (validate(): S₀ non-empty, runs ≥ 1, max_steps ≥ 1, states of the
//             domain's state_dim()); the policy over the domain's actions; rollouts, horizon ≥ 1;
//             state_grid: lo, hi, counts of one length, counts ≥ 1.
//   ensures:  score the mean of per_state's mean_return; fractions in [0, 1]; episodes = |S₀|·runs;
//             the same result for any thread count and episode order; state_grid has Π counts
//             states, the first coordinate varying slowest.
#pragma once

#include <vector>

#include "core/mdp/domain.h"
#include "core/rl/policy.h"

namespace apibrm {

struct EvaluationOptions {
  std::vector<State> initial_states;  // S₀
  long runs_per_state = 10;
  long max_steps = 3000;
  void validate() const;
};

// The same statistics for one initial state.
struct InitialStateResult {
  State state;
  double mean_return = 0.0;
  double mean_steps = 0.0;
  double survived_fraction = 0.0;
  double goal_fraction = 0.0;
};

struct EvaluationResult {
  double score = 0.0;
  double mean_steps = 0.0;
  double survived_fraction = 0.0;
  double goal_fraction = 0.0;
  long episodes = 0;
  std::vector<InitialStateResult> per_state;  // in the order of options.initial_states
};

// Every evaluation episode draws from its own stream, derived from (seed, point, initial state,
// run): the score does not depend on the order in which episodes are run, and a saved model is
// re-scored exactly (`apibrm evaluate`). point names the evaluation within a run (its step).
struct EpisodeStreams {
  std::uint64_t seed = 0;
  long point = 0;
  Rng stream(long state, long run) const;
};

EvaluationResult evaluate_policy(const Domain& domain, const Policy& policy, const EvaluationOptions& options,
                                 const EpisodeStreams& streams);

// The Cartesian grid with counts[i] points evenly spaced on [lo[i], hi[i]] (one point: the midpoint).
// Q^π(s, a) by Monte Carlo: the mean over `rollouts` episodes that take a first and then follow π
// (given acting_state), of Σ_{t < T} γ^t r_t, T = the first terminal transition or `horizon`
// (choose γ^horizon below the accuracy needed).
double monte_carlo_q(const Domain& domain, const Policy& policy, const State& s, Action a, long rollouts, long horizon, Rng& rng);

std::vector<State> state_grid(const std::vector<double>& lo, const std::vector<double>& hi, const std::vector<double>& counts);

}  // namespace apibrm
