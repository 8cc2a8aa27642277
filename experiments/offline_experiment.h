// `apibrm run` for experiment.method = "offline": thesis Method-1 (§5.4) with Algorithm 1.
// Collects D_n with the random behaviour policy, runs offline API-BRMε for api.iterations policy
// iterations, and for finite domains compares Q̂ with the exact Q^π̂ and Q* of the TabularMdp.
// Everything is computed before anything is written; the files then appear atomically.
#pragma once

#include "config/config.h"
#include "experiments/run_output.h"

namespace apibrm::experiments {

// Validates the config (ConfigError naming the key) and runs the experiment.
RunOutput run_offline_experiment(const Config& config);

}  // namespace apibrm::experiments
