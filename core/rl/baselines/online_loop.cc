#include "core/rl/baselines/online_loop.h"

#include <chrono>

#include "core/error.h"
#include "core/rl/policy.h"

namespace apibrm {

long run_online_loop(const Domain& domain, OnlineLearner& learner, const OnlineOptions& options, Rng& rng,
                     const std::function<void(const OnlineLoopReport&)>& on_report,
                     const std::function<void(const OnlineTransition&)>& on_transition) {
  options.validate();
  if (options.method != OnlineMethod::online) throw ConfigError("experiment.method: the online baselines run Method-2 (\"online\") only");
  const auto t0 = std::chrono::steady_clock::now();
  const UniformPolicy uniform(domain.num_actions());
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  State s = domain.initial_state(rng);
  long in_episode = 0, episodes = 0;
  std::shared_ptr<const QFunction> current = learner.q();
  for (long k = 0; k < options.steps; ++k) {
    const double explore = behaviour_epsilon(options, k);
    const Action a = u01(rng) < explore ? uniform.sample(s, rng) : current->greedy_action(domain.acting_state(s));
    StepResult r = step_at(domain, s, a, rng, [&] { return "online step " + std::to_string(k + 1); });
    learner.observe({s, a, r.reward, r.next_state, r.terminal}, rng);
    if (on_transition) on_transition({k + 1, episodes, &s, a, r.reward, r.terminal, explore});
    if (r.terminal || ++in_episode >= options.episode_length) {
      s = domain.initial_state(rng);
      in_episode = 0;
      ++episodes;
    } else {
      s = std::move(r.next_state);
    }
    if ((k + 1) % options.policy_period == 0 || k + 1 == options.steps) {
      learner.improve();
      current = learner.q();
      on_report({k + 1, explore, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), current});
    }
  }
  return episodes;
}

}  // namespace apibrm
