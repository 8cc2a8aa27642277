// The learners' and the evaluation's results as columns, named once (core/table.h): the facts that
// several tables and the manifests share (ResultDocs), a policy iteration's record (api_brm.h), the
// score of a policy (evaluation.h) and one initial state's part of it. iterations.csv,
// learning_curve.csv, evaluation.csv, comparison.csv, the manifests and Python's dicts take them
// from here.
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include "core/rl/api_brm.h"
#include "core/rl/evaluation.h"
#include "core/table.h"

namespace apibrm {

// The facts held by more than one result type, each named once.
struct ResultDocs {
  ColumnDoc seed, config_hash, iteration, transitions, samples, step, sim_time_s, wall_s, exploration, loss;
  ColumnDoc score, balancing_steps, survived_fraction, goal_fraction;
  ColumnDoc state, action, reward, terminal, episode, draw, greedy, v;  // a transition's and a greedy policy's columns
};
const ResultDocs& result_docs();

struct RecordColumns {
  Column<PolicyIterationRecord> iteration, transitions, samples, points, rank;
};
// ensures: the record's counts; its solver Info is svr::info_columns().
const RecordColumns& record_columns();

// The score of a policy over the initial states S₀ (§5.4) and one state's share of it: the mean over
// S₀ of the per-state values (score of mean_return, balancing_steps of mean_steps, the fractions of
// the state's fractions, under the same names).
struct EvaluationColumns {
  Column<EvaluationResult> score, balancing_steps, survived_fraction, goal_fraction;
  Column<InitialStateResult> mean_return, mean_steps, state_survived_fraction, state_goal_fraction;
};
const EvaluationColumns& evaluation_columns();

}  // namespace apibrm
