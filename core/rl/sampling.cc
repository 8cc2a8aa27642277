#include "core/rl/sampling.h"

#include <limits>

namespace apibrm {

namespace {

// Appends one episode of at most `steps` transitions, stopping early once data holds `cap`.
void append_episode(const Domain& domain, const Policy& behaviour, int steps, size_t cap, Rng& rng, Dataset& data) {
  State s = domain.initial_state(rng);
  for (int k = 0; k < steps && data.size() < cap; ++k) {
    const Action a = behaviour.sample(s, rng);
    StepResult r = step_at(domain, s, a, rng, [&] { return "sampling: transition " + std::to_string(data.size() + 1); });
    data.push_back(Transition{s, a, r.reward, r.next_state, r.terminal});
    if (r.terminal) break;
    s = std::move(r.next_state);
  }
}

}  // namespace

Dataset collect_episodes(const Domain& domain, const Policy& behaviour, int episodes, int steps, Rng& rng) {
  Dataset data;
  data.reserve(static_cast<size_t>(episodes) * static_cast<size_t>(steps));
  for (int e = 0; e < episodes; ++e) append_episode(domain, behaviour, steps, std::numeric_limits<size_t>::max(), rng, data);
  return data;
}

Dataset collect_transitions(const Domain& domain, const Policy& behaviour, long n, int steps, Rng& rng) {
  Dataset data;
  data.reserve(static_cast<size_t>(n));
  while (data.size() < static_cast<size_t>(n)) append_episode(domain, behaviour, steps, static_cast<size_t>(n), rng, data);
  return data;
}

}  // namespace apibrm
