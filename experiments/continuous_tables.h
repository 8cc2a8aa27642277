// The continuous domains' CSV tables, each described once (core/table.h), their state columns named
// by the domain: evaluation.csv, trials.csv, trajectory.csv and the slice grids (policy_grid_T.csv,
// v_grid.csv, q_grid.csv). REFERENCE passes kStateNames (core/table.h) and kActionNames.
#pragma once

#include <string>
#include <vector>

#include "core/mdp/domain.h"
#include "core/rl/evaluation.h"
#include "core/rl/online_api_brm.h"
#include "core/table.h"

namespace apibrm::experiments {

Table<InitialStateResult> evaluation_table(const std::vector<std::string>& state_names);

struct TrialRow {
  const OnlineTransition& transition;
  double sim_time_s = 0.0;  // when the action was taken
};
Table<TrialRow> trials_table(const std::vector<std::string>& state_names);

// One step of the greedy trajectory; the last row (the state reached) has no action.
struct TrajectoryRow {
  long step = 0;
  double sim_time_s = 0.0;
  const State& state;
  bool last = false;
  Action action = 0;
  double reward = 0.0;
  bool terminal = false, goal = false;
};
Table<TrajectoryRow> trajectory_table(const std::vector<std::string>& state_names);

// apibrm simulate's stdout: one row per step by hand; the last row holds the state reached (no
// action or reward; terminal: whether it is terminal).
struct SimulateRow {
  long step = 0;
  const State& state;
  bool last = false;
  Action action = 0;
  double reward = 0.0;
  bool terminal = false;
};
Table<SimulateRow> simulate_table(const std::vector<std::string>& state_names);

// One state of the slice grid with Q̂(s, ·).
struct GridRow {
  const State& state;
  const Vector& q;
};
Table<GridRow> policy_grid_table(const std::vector<std::string>& state_names);  // policy_grid_T.csv: greedy, v
Table<GridRow> v_grid_table(const std::vector<std::string>& state_names);       // v_grid.csv: v, greedy
// q_grid.csv: q_<action> per action.
inline const std::vector<std::string> kActionNames{"<action>"};
Table<GridRow> q_grid_table(const std::vector<std::string>& state_names, const std::vector<std::string>& action_names);

}  // namespace apibrm::experiments
