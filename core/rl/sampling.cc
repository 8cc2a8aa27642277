#include "core/rl/sampling.h"

#include <limits>

namespace apibrm {

namespace {

// Appends one episode of at most `steps` behaviour steps, stopping early once data holds `cap`
// transitions. Each step (s, a) is followed by draws − 1 more next states of the same (s, a) from
// the generative model (their transitions after it); the episode goes on from the first.
void append_episode(const Domain& domain, const Policy& behaviour, int steps, int draws, size_t cap, Rng& rng, long episode,
                    Dataset& data) {
  State s = domain.initial_state(rng);
  for (int k = 0; k < steps && data.size() < cap; ++k) {
    const Action a = behaviour.sample(s, rng);
    StepResult r = step_at(domain, s, a, rng, [&] { return "sampling: transition " + std::to_string(data.size() + 1); });
    data.push_back(Transition{s, a, r.reward, r.next_state, r.terminal, episode, 0});
    for (int m = 1; m < draws; ++m) {
      StepResult extra = step_at(domain, s, a, rng, [&] { return "sampling: transition " + std::to_string(data.size() + 1); });
      data.push_back(Transition{s, a, extra.reward, std::move(extra.next_state), extra.terminal, episode, m});
    }
    if (r.terminal) break;
    s = std::move(r.next_state);
  }
}

}  // namespace

Dataset collect_episodes(const Domain& domain, const Policy& behaviour, int episodes, int steps, Rng& rng, int next_state_draws) {
  Dataset data;
  data.reserve(static_cast<size_t>(episodes) * static_cast<size_t>(steps) * static_cast<size_t>(next_state_draws));
  for (int e = 0; e < episodes; ++e) append_episode(domain, behaviour, steps, next_state_draws, std::numeric_limits<size_t>::max(), rng, e, data);
  return data;
}

Dataset collect_transitions(const Domain& domain, const Policy& behaviour, long n, int steps, Rng& rng, int next_state_draws) {
  Dataset data;
  const size_t cap = static_cast<size_t>(n) * static_cast<size_t>(next_state_draws);
  data.reserve(cap);
  for (long e = 0; data.size() < cap; ++e) append_episode(domain, behaviour, steps, next_state_draws, cap, rng, e, data);
  return data;
}

}  // namespace apibrm
