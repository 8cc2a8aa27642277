// The evaluation and output settings of a run on a continuous domain (evaluation.*, output.*),
// with the domain's defaults where a config leaves them empty or 0.
#pragma once

#include <vector>

#include "config/config.h"
#include "core/mdp/domain.h"
#include "core/rl/evaluation.h"

namespace apibrm {

struct ContinuousSettings {
  EvaluationOptions eval;
  std::vector<State> slice;
  std::vector<double> snapshots;  // simulated times, ascending
  State trajectory_start;
  long trajectory_steps = 0;
};

// ConfigError names the key of a bad value (wrong dimension, negative count or time).
ContinuousSettings continuous_settings(const Config& c, const Domain& domain);

}  // namespace apibrm
