// `apibrm run` for experiment.method = "online" (Method-2, Algorithm 3) or "growth" (Method-3).
// Writes learning_curve.csv (one row per policy refresh, every K_P steps) and, for finite domains,
// q_values.csv with the final Q̂ against the exact Q^π̂ and Q*.
#pragma once

#include "experiments/offline_experiment.h"

namespace apibrm::experiments {

RunOutput run_online_experiment(const Config& config);

}  // namespace apibrm::experiments
