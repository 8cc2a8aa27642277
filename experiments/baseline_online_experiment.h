// `apibrm run` for the online baselines (experiment.method = "online"): experiment.algorithm =
// "lspi" (online LSPI, core/rl/baselines/online_lspi.h) or "q_learning" (core/rl/baselines/
// q_learning.h), on the online loop of online API-BRMε (the same online.* schedule keys and seed),
// scored the same way: learning_curve.csv (sim_time_s, step, score, balancing_steps, exploration,
// wall_s, loss), q_values.csv on finite domains, the evaluation tables and trials.csv on
// continuous ones, linear_model.json and manifest.json.
#pragma once

#include "config/config.h"
#include "experiments/run_output.h"

namespace apibrm::experiments {

RunOutput run_baseline_online_experiment(const Config& config);

}  // namespace apibrm::experiments
