// The end of a run on a continuous domain, offline or online: the greedy policy, Q and V grids of
// the final Q̂ (policy_grid_T.csv, q_grid.csv, v_grid.csv), the score per initial state
// (evaluation.csv), the final trajectory (trajectory.csv), their manifest results and summary lines.
#pragma once

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "config/evaluation_settings.h"
#include "core/rl/evaluation.h"
#include "core/rl/q_function.h"
#include "experiments/run_output.h"

namespace apibrm::experiments {

struct FinalOutputContext {
  double final_time = 0.0;        // simulated seconds of the snapshot name policy_grid_T.csv
  long seed = 0;                  // the run's seed (the trajectory's stream derives from it)
  double support_fraction = 0.0;  // |S ∪ E| / n, for the headline
};

// Returns the headline of the summary's result line.
std::string continuous_final_outputs(const Domain& domain, const QFunction& q, const ContinuousSettings& cs,
                                     const EvaluationResult& ev, const FinalOutputContext& context, RunOutput& out,
                                     nlohmann::json& results, std::ostringstream& summary);

}  // namespace apibrm::experiments
