#include "core/rl/evaluation.h"

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/parallel.h"

namespace apibrm {

void EvaluationOptions::validate() const {
  if (initial_states.empty()) throw ConfigError("evaluation: the grid of initial states is empty");
  require(runs_per_state >= 1, "evaluation.runs", static_cast<double>(runs_per_state), ">= 1");
  require(max_steps >= 1, "evaluation.max_steps", static_cast<double>(max_steps), ">= 1");
}

Rng EpisodeStreams::stream(long state, long run) const {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(point),
                    static_cast<std::uint32_t>(static_cast<std::uint64_t>(point) >> 32), static_cast<std::uint32_t>(state),
                    static_cast<std::uint32_t>(run), 0x65766131u /* "eva1" */};
  return Rng(seq);
}

namespace {

struct Episode {
  double ret = 0.0;
  long steps = 0;
  bool failed = false, reached = false;
};

Episode run_episode(const Domain& domain, const Policy& policy, const State& s0, long max_steps, Rng rng) {
  const double gamma = domain.discount();
  Episode e;
  State s = s0;
  double discount = 1.0;
  for (; e.steps < max_steps; ++e.steps) {
    const Action a = policy.sample(domain.acting_state(s), rng);
    const StepResult r = step_at(domain, s, a, rng, [&] { return "evaluation episode step " + std::to_string(e.steps + 1); });
    e.ret += discount * r.reward;
    discount *= gamma;
    if (r.terminal) {
      e.reached = r.goal;
      e.failed = !r.goal;
      ++e.steps;
      break;
    }
    s = r.next_state;
  }
  return e;
}

}  // namespace

// The episodes run in parallel, each into its own slot; the sums are then taken in the serial order
// (initial state, then run), so the result does not depend on the thread count (core/parallel.h).
EvaluationResult evaluate_policy(const Domain& domain, const Policy& policy, const EvaluationOptions& options,
                                 const EpisodeStreams& streams) {
  options.validate();
  for (const State& s0 : options.initial_states)
    if (s0.size() != domain.state_dim()) throw ConfigError("evaluation: an initial state has the wrong dimension");
  const long runs = options.runs_per_state, n_states = static_cast<long>(options.initial_states.size());
  std::vector<Episode> episodes(static_cast<size_t>(n_states * runs));
  parallel_for(n_states * runs, [&](long i) {
    const long k = i / runs, run = i % runs;
    episodes[static_cast<size_t>(i)] =
        run_episode(domain, policy, options.initial_states[static_cast<size_t>(k)], options.max_steps, streams.stream(k, run));
  });
  EvaluationResult res;
  double total_return = 0.0, total_steps = 0.0, survived = 0.0, goal = 0.0;
  for (long k = 0; k < n_states; ++k) {
    InitialStateResult here;
    here.state = options.initial_states[static_cast<size_t>(k)];
    for (long run = 0; run < runs; ++run) {
      const Episode& e = episodes[static_cast<size_t>(k * runs + run)];
      const double survives = (!e.failed && !e.reached) ? 1.0 : 0.0, reached = e.reached ? 1.0 : 0.0;
      total_return += e.ret;
      total_steps += static_cast<double>(e.steps);
      survived += survives;
      goal += reached;
      ++res.episodes;
      here.mean_return += e.ret;
      here.mean_steps += static_cast<double>(e.steps);
      here.survived_fraction += survives;
      here.goal_fraction += reached;
    }
    const double r = static_cast<double>(runs);
    here.mean_return /= r;
    here.mean_steps /= r;
    here.survived_fraction /= r;
    here.goal_fraction /= r;
    res.per_state.push_back(std::move(here));
  }
  const double n = static_cast<double>(res.episodes);
  res.score = total_return / n;
  res.mean_steps = total_steps / n;
  res.survived_fraction = survived / n;
  res.goal_fraction = goal / n;
  return res;
}

std::vector<State> state_grid(const std::vector<double>& lo, const std::vector<double>& hi, const std::vector<double>& counts) {
  if (lo.size() != hi.size() || lo.size() != counts.size() || lo.empty())
    throw ConfigError("evaluation.grid_low, grid_high and grid_counts must have one entry per state variable");
  std::vector<State> out{State(static_cast<Index>(lo.size()))};
  for (size_t d = 0; d < lo.size(); ++d) {
    require(counts[d] >= 1 && counts[d] == std::floor(counts[d]), "evaluation.grid_counts", counts[d], "integers >= 1");
    require(hi[d] >= lo[d], "evaluation.grid_high", hi[d], ">= grid_low");
    std::vector<State> next;
    const long k = static_cast<long>(counts[d]);
    for (const State& partial : out)
      for (long i = 0; i < k; ++i) {
        State s = partial;
        s(static_cast<Index>(d)) = k == 1 ? 0.5 * (lo[d] + hi[d]) : lo[d] + (hi[d] - lo[d]) * static_cast<double>(i) / static_cast<double>(k - 1);
        next.push_back(std::move(s));
      }
    out = std::move(next);
  }
  return out;
}

double monte_carlo_q(const Domain& domain, const Policy& policy, const State& s, Action a, long rollouts, long horizon, Rng& rng) {
  require(rollouts >= 1, "rollouts", static_cast<double>(rollouts), ">= 1");
  require(horizon >= 1, "horizon", static_cast<double>(horizon), ">= 1");
  const double gamma = domain.discount();
  double sum = 0;
  for (long k = 0; k < rollouts; ++k) {
    State x = s;
    Action act = a;
    double discount = 1, ret = 0;
    for (long t = 0; t < horizon; ++t) {
      StepResult r = domain.step(x, act, rng);
      ret += discount * r.reward;
      if (r.terminal) break;
      discount *= gamma;
      x = std::move(r.next_state);
      act = policy.sample(domain.acting_state(x), rng);
    }
    sum += ret;
  }
  return sum / static_cast<double>(rollouts);
}

}  // namespace apibrm
