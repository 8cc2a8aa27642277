#include "experiments/continuous_tables.h"

#include "core/rl/q_function.h"
#include "core/rl/result_columns.h"

namespace apibrm::experiments {

namespace {
Action greedy_of(const Vector& q) { return QFunction::argmax_lowest(q); }  // ties: the lowest index, as GreedyPolicy

Column<GridRow> greedy_column() {
  return bound<GridRow>(result_docs().greedy, [](const GridRow& r) { return static_cast<long>(greedy_of(r.q)); });
}
Column<GridRow> v_column() {
  return bound<GridRow>(result_docs().v, [](const GridRow& r) { return r.q.maxCoeff(); });
}
std::vector<Column<GridRow>> grid_states(const std::vector<std::string>& names) {
  return state_columns<GridRow>(names, "", "a state variable of the slice grid", [](const GridRow& r) -> const State& { return r.state; });
}
}  // namespace

Table<InitialStateResult> evaluation_table(const std::vector<std::string>& state_names) {
  using S = InitialStateResult;
  const EvaluationColumns& e = evaluation_columns();
  return {"evaluation.csv",
          "Continuous runs: the final score per initial state of the evaluation grid (the means over the rows are the "
          "manifest's score, balancing_steps and fractions).",
          concat_columns<S>({state_columns<S>(state_names, "", "a state variable of the initial state", [](const S& r) -> const State& { return r.state; }),
                             {e.mean_return, e.mean_steps, e.state_survived_fraction, e.state_goal_fraction}})};
}

Table<TrialRow> trials_table(const std::vector<std::string>& state_names) {
  using R = TrialRow;
  const ResultDocs& d = result_docs();
  return {"trials.csv",
          "Continuous online runs with output.trials: every learning transition (for the bicycle all seven state "
          "variables, x_b and y_b included).",
          concat_columns<R>({{bound<R>(d.step, [](const R& r) { return r.transition.step; }),
                              bound<R>(d.sim_time_s, [](const R& r) { return r.sim_time_s; }),
                              bound<R>(d.episode, [](const R& r) { return static_cast<long>(r.transition.episode); })},
                             state_columns<R>(state_names, "", "a state variable where the action was taken",
                                              [](const R& r) -> const State& { return *r.transition.state; }),
                             {bound<R>(d.action, [](const R& r) { return static_cast<long>(r.transition.action); }),
                              bound<R>(d.reward, [](const R& r) { return r.transition.reward; }),
                              bound<R>(d.terminal, [](const R& r) { return r.transition.terminal ? 1L : 0L; }),
                              bound<R>(d.exploration, [](const R& r) { return r.transition.exploration; })}})};
}

Table<TrajectoryRow> trajectory_table(const std::vector<std::string>& state_names) {
  using R = TrajectoryRow;
  const ResultDocs& d = result_docs();
  const auto unless_last = [](auto get) { return [get](const R& r) { return r.last ? Cell{} : Cell{get(r)}; }; };
  return {"trajectory.csv",
          "Continuous runs: the final greedy policy (acting on ψ_goal when riding) rolled out from output.trajectory_start; "
          "a last row holds the final state (the bicycle's (x_b, y_b) path of Figs. 5.23 and 5.25).",
          concat_columns<R>({{{"step", "", "the step t, 0-based", [](const R& r) { return Cell{r.step}; }},
                              bound<R>(d.sim_time_s, [](const R& r) { return r.sim_time_s; })},
                             state_columns<R>(state_names, "", "a state variable", [](const R& r) -> const State& { return r.state; }),
                             {{d.action.name, d.action.unit, d.action.meaning, unless_last([](const R& r) { return static_cast<long>(r.action); })},
                              {d.reward.name, d.reward.unit, d.reward.meaning, unless_last([](const R& r) { return r.reward; })},
                              {d.terminal.name, d.terminal.unit, d.terminal.meaning, unless_last([](const R& r) { return r.terminal ? 1L : 0L; })},
                              {"goal", "", "1 when the transition reached the goal, else 0", unless_last([](const R& r) { return r.goal ? 1L : 0L; })}}})};
}

Table<SimulateRow> simulate_table(const std::vector<std::string>& state_names) {
  using R = SimulateRow;
  const ResultDocs& d = result_docs();
  const auto unless_last = [](auto get) { return [get](const R& r) { return r.last ? Cell{} : Cell{get(r)}; }; };
  return {"apibrm simulate (stdout)",
          "apibrm simulate: the domain stepped by hand, one row per step; a last row holds the state reached.",
          concat_columns<R>({{{"step", "", "the step k, 0-based", [](const R& r) { return Cell{r.step}; }}},
                             state_columns<R>(state_names, "", "a state variable", [](const R& r) -> const State& { return r.state; }),
                             {{d.action.name, d.action.unit, d.action.meaning, unless_last([](const R& r) { return static_cast<long>(r.action); })},
                              {d.reward.name, d.reward.unit, d.reward.meaning, unless_last([](const R& r) { return r.reward; })},
                              bound<R>(d.terminal, [](const R& r) { return r.terminal ? 1L : 0L; })}})};
}

Table<GridRow> policy_grid_table(const std::vector<std::string>& state_names) {
  return {"policy_grid_T.csv",
          "Continuous runs: the greedy policy at simulated time T s on the slice grid (each of output.snapshot_times and "
          "the final time; offline runs the final Q̂ only, T the data's simulated time). apibrm reference writes "
          "policy_grid.csv, the reference controller's, in these columns (Fig. 5.14's near-optimal policy).",
          concat_columns<GridRow>({grid_states(state_names), {greedy_column(), v_column()}})};
}

Table<GridRow> v_grid_table(const std::vector<std::string>& state_names) {
  return {"v_grid.csv", "Continuous runs: the final V̂ = max_a Q̂ on the slice grid.",
          concat_columns<GridRow>({grid_states(state_names), {v_column(), greedy_column()}})};
}

Table<GridRow> q_grid_table(const std::vector<std::string>& state_names, const std::vector<std::string>& action_names) {
  std::vector<Column<GridRow>> q;
  for (size_t a = 0; a < action_names.size(); ++a)
    q.push_back({"q_" + action_names[a], "", "Q̂(s, a), one column per action",
                 [a](const GridRow& r) { return Cell{r.q(static_cast<Index>(a))}; }});
  return {"q_grid.csv", "Continuous runs: the final Q̂ on the slice grid.", concat_columns<GridRow>({grid_states(state_names), q})};
}

}  // namespace apibrm::experiments
