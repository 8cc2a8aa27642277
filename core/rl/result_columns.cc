#include "core/rl/result_columns.h"

namespace apibrm {

const ResultDocs& result_docs() {
  static const ResultDocs d{
      {"seed", "", "the run's seed (experiment.seed): every random stream of the run derives from it"},
      {"config_hash", "", "the hash of the run's resolved config (manifest.json, the model files, sweep.csv, checkpoints)"},
      {"iteration", "", "the iteration k = 1..K (a policy iteration; fitted Q iteration: Q_k = regression of the targets of Q_{k−1})"},
      {"transitions", "", "the transitions n of the data"},
      {"samples", "", "the SVR samples (after merging)"},
      {"step", "", "the transitions so far (D₀ included)"},
      {"sim_time_s", "s", "the simulated time (chain walk: the step count)"},
      {"wall_s", "s", "the wall time since the run started"},
      {"exploration", "", "the behaviour policy's current ε"},
      {"loss", "", "finite domains: max_s V*(s) − V^π(s) of the greedy policy, exact"},
      {"score", "", "the mean over S₀ of the discounted return (finite domains: mean_s V^π(s), exact)"},
      {"balancing_steps", "steps", "the mean episode length over S₀"},
      {"survived_fraction", "", "the fraction of episodes that reached the step cap without failing"},
      {"goal_fraction", "", "the fraction of episodes that reached the goal"},
      {"state", "", "finite domains: the state s (thesis numbering 1..N)"},
      {"action", "", "the action index a (domain's action order)"},
      {"reward", "", "the reward r of the transition"},
      {"terminal", "", "1 when the transition ended the episode, else 0"},
      {"episode", "", "the episode the transition belongs to, 0-based (online runs: the learning trial; −1: not known, a file written "
                      "without the column)"},
      {"draw", "", "0 for the behaviour's step; m = 1..M−1 for the generative model's further next states of the same (s, a) "
                   "(sampling.next_state_draws = M), which are not steps of the path"},
      {"greedy", "", "the greedy action argmax_a Q̂(s, a) (ties: the lowest index)"},
      {"v", "", "V̂(s) = max_a Q̂(s, a)"},
  };
  return d;
}

const RecordColumns& record_columns() {
  using R = PolicyIterationRecord;
  const ResultDocs& d = result_docs();
  static const RecordColumns c{
      bound<R>(d.iteration, [](const R& r) { return static_cast<long>(r.iteration); }),
      bound<R>(d.transitions, [](const R& r) { return static_cast<long>(r.transitions); }),
      bound<R>(d.samples, [](const R& r) { return static_cast<long>(r.samples); }),
      {"points", "", "the unique state-action points of Q̂'s expansion", [](const R& r) { return Cell{static_cast<long>(r.points)}; }},
      {"rank", "", "api.solver = \"low_rank\": the landmarks", [](const R& r) { return Cell{static_cast<long>(r.rank)}; }},
  };
  return c;
}

const EvaluationColumns& evaluation_columns() {
  using E = EvaluationResult;
  using S = InitialStateResult;
  const ResultDocs& d = result_docs();
  static const EvaluationColumns c{
      bound<E>(d.score, [](const E& r) { return r.score; }),
      bound<E>(d.balancing_steps, [](const E& r) { return r.mean_steps; }),
      bound<E>(d.survived_fraction, [](const E& r) { return r.survived_fraction; }),
      bound<E>(d.goal_fraction, [](const E& r) { return r.goal_fraction; }),
      {"mean_return", "", "the mean discounted return from this state", [](const S& r) { return Cell{r.mean_return}; }},
      {"mean_steps", "steps", "the mean episode length from this state", [](const S& r) { return Cell{r.mean_steps}; }},
      bound<S>(d.survived_fraction, [](const S& r) { return r.survived_fraction; }),
      bound<S>(d.goal_fraction, [](const S& r) { return r.goal_fraction; }),
  };
  return c;
}

}  // namespace apibrm
