#include "core/rl/sampling.h"

namespace apibrm {

Dataset collect_episodes(const Domain& domain, const Policy& behaviour, int episodes, int steps, Rng& rng) {
  Dataset data;
  data.reserve(static_cast<size_t>(episodes) * static_cast<size_t>(steps));
  for (int e = 0; e < episodes; ++e) {
    State s = domain.initial_state(rng);
    for (int k = 0; k < steps; ++k) {
      const Action a = behaviour.sample(s, rng);
      StepResult r = domain.step(s, a, rng);
      data.push_back(Transition{s, a, r.reward, r.next_state, r.terminal});
      if (r.terminal) break;
      s = std::move(r.next_state);
    }
  }
  return data;
}

}  // namespace apibrm
