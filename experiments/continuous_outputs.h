// The tables an online run on a continuous domain writes besides learning_curve.csv
// (docs/REFERENCE.md, "Output files"):
//   policy_grid_T.csv  the greedy policy π̂(s) of Q̂ at simulated time T on a state grid (a 2-D
//                      slice for the 4- and 5-D domains; thesis Figs. 5.6, 5.11, 5.17);
//   q_grid.csv         Q̂(s, a) of the final Q̂ on that grid, one column per action (Figs. 5.5, 5.10, 5.16);
//   v_grid.csv         V̂(s) = max_a Q̂(s, a) and the greedy action on that grid;
//   evaluation.csv     the final score per initial state of the grid (mean return, steps, survived, goal);
//   trials.csv         states and actions of every learning transition (Figs. 5.8, 5.13, 5.19–5.20, 5.23);
//   trajectory.csv     the final greedy policy rolled out from one initial state (Fig. 5.18; for the
//                      bicycle the (x_b, y_b) path of Figs. 5.23 and 5.25).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "core/mdp/domain.h"
#include "core/rl/evaluation.h"
#include "core/rl/online_api_brm.h"
#include "core/rl/q_function.h"
#include "core/table.h"
#include "experiments/continuous_tables.h"

namespace apibrm::experiments {

// The file name policy_grid_T.csv for a simulated time T in seconds (integers without decimals).
std::string policy_grid_name(double sim_time_s);

// Columns: the state variables, greedy (action index), v; one row per grid state.
std::string policy_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid);
// Columns: the state variables, q_<action name> per action.
std::string q_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid);
// Columns: the state variables, v, greedy.
std::string v_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid);

// Columns: the state variables, mean_return, mean_steps, survived_fraction, goal_fraction.
std::string evaluation_csv(const Domain& domain, const EvaluationResult& result);

// trials.csv, filled one transition at a time: step, sim_time_s, episode, the state variables,
// action, reward, terminal, exploration.
class TrialsTable {
 public:
  explicit TrialsTable(const Domain& domain);
  void add(const OnlineTransition& t);
  std::string str() const { return out_.str(); }
  // A checkpoint's rows (str() of the saved table) to continue from.
  void restore(const std::string& rows) {
    out_.str(rows);
    out_.seekp(0, std::ios_base::end);
  }

 private:
  const Domain& domain_;
  Table<TrialRow> table_;
  std::ostringstream out_;
};

struct TrajectoryResult {
  std::string csv;     // step, sim_time_s, the state variables, action, reward, terminal, goal
  long steps = 0;      // transitions simulated
  bool terminal = false;
  bool goal = false;   // ended at the goal
  double discounted_return = 0.0;
};

// Rolls the greedy policy of q (acting on domain.acting_state) from s0 for at most max_steps steps.
TrajectoryResult greedy_trajectory(const Domain& domain, const QFunction& q, const State& s0, long max_steps, Rng& rng);

}  // namespace apibrm::experiments
