// The end of a run on a continuous domain, offline or online, any learner: the greedy policy, Q and V grids of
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
  double support_fraction = 0.0;  // |S ∪ E| / n, for the headline (NaN: not a kernel learner, left out)
};

// Returns the headline of the summary's result line.
std::string continuous_final_outputs(const Domain& domain, const QFunction& q, const ContinuousSettings& cs,
                                     const EvaluationResult& ev, const FinalOutputContext& context, RunOutput& out,
                                     nlohmann::json& results, std::ostringstream& summary);

// The end of a run on a finite domain: π̂ = greedy(Q̂), its exact Q^π̂ and the optimal Q*
// (q_values.csv), the learned and optimal policies, the loss max_s V*(s) − V^π̂(s), max |Q̂ − Q^π̂|.
void finite_final_outputs(const Domain& domain, const TabularMdp& mdp, const QFunction& q, const Matrix& q_star, RunOutput& out,
                          nlohmann::json& results, std::ostringstream& summary);

}  // namespace apibrm::experiments
