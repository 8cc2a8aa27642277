// The manifest's `results` of a run, each field described once (core/table.h's ColumnDoc): a field
// that is also a column (score, loss, transitions) is that column's doc, a `_last` field the solver's
// column of the last policy evaluation. The writers put, the readers (comparison, Python) get, and
// REFERENCE's table of the fields is made from result_field_list().
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/rl/evaluation.h"
#include "core/table.h"

namespace apibrm::experiments {

struct ResultFields {
  // finite domains: the greedy policy against the exact Q* and Q^π
  ColumnDoc learned_policy, optimal_policy, loss, max_abs_q_error, max_abs_q_error_at;
  // continuous domains: the final evaluation and trajectory
  ColumnDoc score, balancing_steps, survived_fraction, goal_fraction, evaluation_states, evaluation_runs, evaluation_max_steps;
  ColumnDoc trajectory_steps, trajectory_terminal, trajectory_goal, trajectory_return;
  // API-BRMε: the data and the last policy evaluation's solver
  ColumnDoc transitions, episodes, samples_last, n_support_last, n_margin_last, n_error_last, support_fraction_last,
      margin_fraction_last, kkt_violation_last, solver_status, rank_last, formulation, api_solver, online_solver;
  ColumnDoc exact_q_gap_last, exact_agreement_last, exact_agreement_visited_last;
  // the baselines
  ColumnDoc algorithm, iterations, stop, model_size, diverged_at_step;
};
const ResultFields& result_fields();
std::vector<ColumnDoc> result_field_list();

// The manifest's `timings` (seconds of wall time), peak_memory_kb beside them.
struct TimingFields {
  ColumnDoc wall_s, sampling_s, learning_s, kernel_build_s, svr_solve_s, peak_memory_kb;
};
const TimingFields& timing_fields();

// The check commands' manifest results besides their tables' rows (`rows`: one object per CSV row).
struct CheckResultFields {
  ColumnDoc rows, claims, variables, r_max, discounted_series_finest;
  ColumnDoc bellman_residual_slope, bellman_residual_slope_ci, exact_residuals, loss_slope, reference_error, h_norm2;
};
const CheckResultFields& check_result_fields();

// results[field.name] = value.
template <class T>
void put(nlohmann::json& results, const ColumnDoc& field, const T& value) {
  results[field.name] = value;
}
// The number of results[field.name], NaN when absent or not a number.
double number_of(const nlohmann::json& results, const ColumnDoc& field);
// score, balancing_steps, survived_fraction, goal_fraction of ev.
void put_evaluation(nlohmann::json& results, const EvaluationResult& ev);

// A table's row as a manifest object: an empty cell is null.
nlohmann::json json_of(const std::vector<std::pair<std::string, Cell>>& cells);

// REFERENCE's tables of the results and timings fields.
std::string results_markdown();

}  // namespace apibrm::experiments
