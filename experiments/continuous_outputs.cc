#include "experiments/continuous_outputs.h"

#include <cmath>

#include "core/text.h"
#include "experiments/continuous_tables.h"

namespace apibrm::experiments {

std::string policy_grid_name(double t) {
  const double r = std::round(t);
  return "policy_grid_" + (std::abs(t - r) < 1e-9 ? std::to_string(static_cast<long>(r)) : fmt(t)) + ".csv";
}

namespace {
// One row per grid state of `table`.
std::string grid_csv(const Table<GridRow>& table, const QFunction& q, const std::vector<State>& grid) {
  std::string out = table.header();
  for (const State& s : grid) {
    const Vector v = q.values(s);
    out += table.row({s, v});
  }
  return out;
}
}  // namespace

std::string policy_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid) {
  return grid_csv(policy_grid_table(domain.state_names()), q, grid);
}

std::string q_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid) {
  return grid_csv(q_grid_table(domain.state_names(), domain.action_names()), q, grid);
}

std::string v_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid) {
  return grid_csv(v_grid_table(domain.state_names()), q, grid);
}

std::string evaluation_csv(const Domain& domain, const EvaluationResult& result) {
  const Table<InitialStateResult> table = evaluation_table(domain.state_names());
  std::string out = table.header();
  for (const InitialStateResult& r : result.per_state) out += table.row(r);
  return out;
}

TrialsTable::TrialsTable(const Domain& domain) : domain_(domain), table_(trials_table(domain.state_names())) {
  out_ << table_.header();
}

void TrialsTable::add(const OnlineTransition& t) {
  // sim_time_s: the time at which the action was taken.
  out_ << table_.row({t, static_cast<double>(t.step - 1) * domain_.control_step()});
}

TrajectoryResult greedy_trajectory(const Domain& domain, const QFunction& q, const State& s0, long max_steps, Rng& rng) {
  const Table<TrajectoryRow> table = trajectory_table(domain.state_names());
  TrajectoryResult res;
  std::string out = table.header();
  State s = s0;
  double discount = 1.0;
  for (long t = 0; t < max_steps; ++t) {
    const Action a = QFunction::argmax_lowest(q.values(domain.acting_state(s)));
    const StepResult r = domain.step(s, a, rng);
    out += table.row({t, static_cast<double>(t) * domain.control_step(), s, false, a, r.reward, r.terminal, r.goal});
    res.discounted_return += discount * r.reward;
    discount *= domain.discount();
    ++res.steps;
    s = r.next_state;
    if (r.terminal) {
      res.terminal = true;
      res.goal = r.goal;
      break;
    }
  }
  // The last state reached (no action).
  out += table.row({res.steps, static_cast<double>(res.steps) * domain.control_step(), s, true});
  res.csv = out;
  return res;
}

}  // namespace apibrm::experiments
