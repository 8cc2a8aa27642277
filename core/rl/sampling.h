// Data collection with a behaviour policy through the generative model (thesis §3.2, §5.4
// Method-1: "data are generated offline using a random behavior policy").
// Each episode starts from the domain's initial-state distribution and runs `steps` transitions
// or until a terminal transition. With next_state_draws = M > 1 every step (s, a) is followed by
// M − 1 more transitions from the same (s, a), next states drawn independently from the generative
// model (sampling.next_state_draws: the merged_sa formulation averages them in Ψ̂, the remedy of
// the single-sample bias of BRM, eq. 3.26); the episode continues from the first draw.
//   requires: episodes, steps ≥ 1 (n ≥ 0), next_state_draws ≥ 1; a behaviour over the domain's actions.
//   ensures:  episodes·steps·M transitions at most (n·M exactly for collect_transitions), in episode
//             order, each checked by Domain::step (finite reward and next state), each with its
//             episode (0-based) and draw (0: the behaviour's step); M = 1 draws the same stream as
//             before the option existed.
#pragma once

#include "core/mdp/domain.h"
#include "core/mdp/transition.h"
#include "core/rl/policy.h"

namespace apibrm {

Dataset collect_episodes(const Domain& domain, const Policy& behaviour, int episodes, int steps, Rng& rng, int next_state_draws = 1);

// Exactly n behaviour steps (n·M transitions): episodes of at most `steps` steps until n are
// collected, the last one cut short. The same draws as collect_episodes with enough episodes, truncated.
Dataset collect_transitions(const Domain& domain, const Policy& behaviour, long n, int steps, Rng& rng, int next_state_draws = 1);

}  // namespace apibrm
