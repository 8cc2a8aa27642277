// The baselines' CSV tables, each described once (core/table.h): LSPI's and LSBRM's iterations.csv,
// fitted Q iteration's iterations.csv and the online baselines' learning_curve.csv.
#pragma once

#include <limits>

#include "core/rl/baselines/fitted_q.h"
#include "core/rl/baselines/lspi.h"
#include "core/rl/baselines/online_loop.h"
#include "core/table.h"

namespace apibrm::experiments {

const Table<LspiIteration>& lspi_iterations_table();
const Table<FqiIteration>& fqi_iterations_table();
// The ensemble's node count: a column of fitted Q iteration's iterations.csv and fqi_model.json's field.
const ColumnDoc& fqi_nodes_doc();

// One report of an online baseline (LSPI, Q-learning): score and balancing_steps at evaluation
// points (finite domains: every row, exact), loss on finite domains; NaN is an empty cell.
struct BaselineCurveRow {
  const OnlineLoopReport& report;
  double sim_time_s = 0.0;
  double score = std::numeric_limits<double>::quiet_NaN();
  double balancing_steps = std::numeric_limits<double>::quiet_NaN();
  double loss = std::numeric_limits<double>::quiet_NaN();
};
const Table<BaselineCurveRow>& baseline_curve_table();

}  // namespace apibrm::experiments
