// What a run is built from: the validated domain, state-action map z = (φ(s), ψ(a)) and base
// kernel of a config (docs/ARCHITECTURE.md, "Data flow of a run").
#pragma once

#include <memory>

#include "config/config.h"
#include "core/kernels/state_action_rbf.h"
#include "core/mdp/domain.h"
#include "core/rl/bellman_samples.h"

namespace apibrm {

struct Setup {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<StateActionMap> map;
  std::unique_ptr<StateActionRbf> kernel;
  long seed = 0;
};

// Validates domain.*, kernel.* and experiment.seed; ConfigError names the key.
Setup make_setup(const Config& config);

// api.formulation with "auto" resolved: merged_sa (§3.11) on finite domains, per_transition otherwise.
Formulation formulation_of(const Config& config, bool finite);

}  // namespace apibrm
