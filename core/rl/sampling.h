// Data collection with a behaviour policy through the generative model (thesis §3.2, §5.4
// Method-1: "data are generated offline using a random behavior policy").
// Each episode starts from the domain's initial-state distribution and runs `steps` transitions
// or until a terminal transition.
//   requires: episodes, steps ≥ 1 (n ≥ 0); a behaviour over the domain's actions.
//   ensures:  episodes·steps transitions at most (n exactly for collect_transitions), in episode
//             order, each checked by Domain::step (finite reward and next state).
#pragma once

#include "core/mdp/domain.h"
#include "core/mdp/transition.h"
#include "core/rl/policy.h"

namespace apibrm {

Dataset collect_episodes(const Domain& domain, const Policy& behaviour, int episodes, int steps, Rng& rng);

// Exactly n transitions: episodes of at most `steps` transitions until n are collected, the last
// one cut short. The same draws as collect_episodes with enough episodes, truncated to n.
Dataset collect_transitions(const Domain& domain, const Policy& behaviour, long n, int steps, Rng& rng);

}  // namespace apibrm
