// `apibrm run` for experiment.algorithm = "lspi", "lsbrm" or "fqi_extra_trees" (offline): the same data as Method-1
// (experiments/offline_data.h: random episodes, or sampling.transitions), the baseline learner of
// core/rl/baselines/, and the same outputs as an API-BRMε run scored the same way: q_values.csv on
// finite domains, the evaluation tables on continuous ones, iterations.csv, transitions.csv,
// linear_model.json (the basis and its weights) or fqi_model.json (the ensemble's size) and manifest.json.
#pragma once

#include "config/config.h"
#include "experiments/run_output.h"

namespace apibrm::experiments {

RunOutput run_baseline_experiment(const Config& config);

}  // namespace apibrm::experiments
