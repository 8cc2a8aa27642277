// The run folder's CSV tables, each described once (core/table.h): the header, the rows and
// REFERENCE's column tables are made from these. The columns that other results share (the solver's
// Info, the record's counts, the score) come from core/svr/info_columns.h and core/rl/result_columns.h.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/rl/api_brm.h"
#include "core/rl/evaluation.h"
#include "core/rl/online_api_brm.h"
#include "core/table.h"

namespace apibrm::experiments {

// An EvaluationResult whose numbers are all NaN: "not scored here" (empty cells).
EvaluationResult unscored();

// iterations.csv of an offline API-BRMε run: one row per policy iteration.
struct IterationRow {
  const PolicyIterationRecord& record;
  std::string policy_evaluated;                                        // finite: the policy's actions; else greedy(Q_{k-1})
  double bellman_residual_sup = std::numeric_limits<double>::quiet_NaN();  // finite domains, exact
  double loss_greedy = std::numeric_limits<double>::quiet_NaN();           // finite domains, exact
  Index resolved_samples = 0;
  EvaluationResult score = unscored();  // evaluation.every_iteration on a continuous domain
};
const Table<IterationRow>& iterations_table();

// learning_curve.csv of an online API-BRMε run: one row per policy refresh.
struct CurveRow {
  const OnlineReport& report;
  double sim_time_s = 0.0;
  EvaluationResult score = unscored();  // finite: every row; continuous: at evaluation points
  double loss = std::numeric_limits<double>::quiet_NaN();  // finite domains, exact
};
const Table<CurveRow>& learning_curve_table();

// q_values.csv of a finite domain: one row per (state, action).
struct QValueRow {
  double state = 0.0;  // thesis numbering 1..N
  Index action = 0;
  double q_learned = 0.0, q_exact_learned_policy = 0.0, q_exact_optimal = 0.0;
  Action greedy_learned = 0, greedy_optimal = 0;
};
const Table<QValueRow>& q_values_table();

}  // namespace apibrm::experiments
