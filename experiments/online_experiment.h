// `apibrm run` for experiment.method = "online" (Method-2, Algorithm 3) or "growth" (Method-3).
// Writes learning_curve.csv (one row per policy refresh, every K_P steps) and, for finite domains,
// q_values.csv with the final Q̂ against the exact Q^π̂ and Q*.
#pragma once

#include "experiments/offline_experiment.h"
#include "experiments/run_checkpoint.h"

namespace apibrm::experiments {

// With control.out and checkpoint.* set, the run saves OUT.checkpoint as it goes
// (experiments/run_checkpoint.h); with control.resume it continues from one.
RunOutput run_online_experiment(const Config& config, const RunControl& control = {});

}  // namespace apibrm::experiments
