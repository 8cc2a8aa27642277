#include "experiments/continuous_outputs.h"

#include <cmath>

#include "core/text.h"

namespace apibrm::experiments {

namespace {
Action argmax(const Vector& q) { return QFunction::argmax_lowest(q); }  // ties: the lowest index, as GreedyPolicy

void state_header(std::ostringstream& out, const Domain& domain) {
  for (const std::string& n : domain.state_names()) out << n << ",";
}

void state_row(std::ostringstream& out, const State& s) {
  for (Index i = 0; i < s.size(); ++i) out << fmt(s(i)) << ",";
}
}  // namespace

std::string policy_grid_name(double t) {
  const double r = std::round(t);
  return "policy_grid_" + (std::abs(t - r) < 1e-9 ? std::to_string(static_cast<long>(r)) : fmt(t)) + ".csv";
}

namespace {
// One row per grid state: the state variables, then V̂ and the greedy action in the given order.
std::string value_table(const Domain& domain, const QFunction& q, const std::vector<State>& grid, bool greedy_first) {
  std::ostringstream out;
  state_header(out, domain);
  out << (greedy_first ? "greedy,v\n" : "v,greedy\n");
  for (const State& s : grid) {
    const Vector v = q.values(s);
    state_row(out, s);
    if (greedy_first) out << argmax(v) << "," << fmt(v.maxCoeff()) << "\n";
    else out << fmt(v.maxCoeff()) << "," << argmax(v) << "\n";
  }
  return out.str();
}
}  // namespace

std::string policy_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid) {
  return value_table(domain, q, grid, true);
}

std::string q_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid) {
  std::ostringstream out;
  state_header(out, domain);
  const auto names = domain.action_names();
  for (size_t a = 0; a < names.size(); ++a) out << "q_" << names[a] << (a + 1 < names.size() ? "," : "\n");
  for (const State& s : grid) {
    const Vector v = q.values(s);
    state_row(out, s);
    for (Index a = 0; a < v.size(); ++a) out << fmt(v(a)) << (a + 1 < v.size() ? "," : "\n");
  }
  return out.str();
}

std::string v_grid_csv(const Domain& domain, const QFunction& q, const std::vector<State>& grid) {
  return value_table(domain, q, grid, false);
}

std::string evaluation_csv(const Domain& domain, const EvaluationResult& result) {
  std::ostringstream out;
  state_header(out, domain);
  out << "mean_return,mean_steps,survived_fraction,goal_fraction\n";
  for (const InitialStateResult& r : result.per_state) {
    state_row(out, r.state);
    out << fmt(r.mean_return) << "," << fmt(r.mean_steps) << "," << fmt(r.survived_fraction) << "," << fmt(r.goal_fraction) << "\n";
  }
  return out.str();
}

TrialsTable::TrialsTable(const Domain& domain) : domain_(domain) {
  out_ << "step,sim_time_s,episode,";
  state_header(out_, domain_);
  out_ << "action,reward,terminal,exploration\n";
}

void TrialsTable::add(const OnlineTransition& t) {
  // sim_time_s: the time at which the action was taken.
  out_ << t.step << "," << fmt(static_cast<double>(t.step - 1) * domain_.control_step()) << "," << t.episode << ",";
  state_row(out_, *t.state);
  out_ << t.action << "," << fmt(t.reward) << "," << (t.terminal ? 1 : 0) << "," << fmt(t.exploration) << "\n";
}

TrajectoryResult greedy_trajectory(const Domain& domain, const QFunction& q, const State& s0, long max_steps, Rng& rng) {
  TrajectoryResult res;
  std::ostringstream out;
  out << "step,sim_time_s,";
  state_header(out, domain);
  out << "action,reward,terminal,goal\n";
  State s = s0;
  double discount = 1.0;
  for (long t = 0; t < max_steps; ++t) {
    const Action a = argmax(q.values(domain.acting_state(s)));
    const StepResult r = domain.step(s, a, rng);
    out << t << "," << fmt(static_cast<double>(t) * domain.control_step()) << ",";
    state_row(out, s);
    out << a << "," << fmt(r.reward) << "," << (r.terminal ? 1 : 0) << "," << (r.goal ? 1 : 0) << "\n";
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
  out << res.steps << "," << fmt(static_cast<double>(res.steps) * domain.control_step()) << ",";
  state_row(out, s);
  out << ",,,\n";
  res.csv = out.str();
  return res;
}

}  // namespace apibrm::experiments
