#include "experiments/final_outputs.h"

#include <cmath>

#include "core/rl/result_columns.h"
#include "core/rl/tabulate.h"
#include "core/text.h"
#include "experiments/continuous_outputs.h"
#include "experiments/run_results.h"

namespace apibrm::experiments {

std::string continuous_final_outputs(const Domain& domain, const QFunction& q, const ContinuousSettings& cs,
                                     const EvaluationResult& ev, const FinalOutputContext& context, RunOutput& out,
                                     nlohmann::json& results, std::ostringstream& summary) {
  const double support_fraction = context.support_fraction;
  out.files[policy_grid_name(context.final_time)] = policy_grid_csv(domain, q, cs.slice);
  out.files["q_grid.csv"] = q_grid_csv(domain, q, cs.slice);
  out.files["v_grid.csv"] = v_grid_csv(domain, q, cs.slice);
  out.files["evaluation.csv"] = evaluation_csv(domain, ev);
  Rng traj_rng(static_cast<std::uint64_t>(context.seed) ^ 0x27d4eb2fULL);
  const TrajectoryResult traj = greedy_trajectory(domain, q, cs.trajectory_start, cs.trajectory_steps, traj_rng);
  out.files["trajectory.csv"] = traj.csv;
  put_evaluation(results, ev);
  put(results, result_fields().evaluation_states, cs.eval.initial_states.size());
  put(results, result_fields().evaluation_runs, cs.eval.runs_per_state);
  put(results, result_fields().evaluation_max_steps, cs.eval.max_steps);
  put(results, result_fields().trajectory_steps, traj.steps);
  put(results, result_fields().trajectory_terminal, traj.terminal);
  put(results, result_fields().trajectory_goal, traj.goal);
  put(results, result_fields().trajectory_return, traj.discounted_return);
  summary << "  evaluation over " << cs.eval.initial_states.size() << " initial states x " << cs.eval.runs_per_state
          << " runs (cap " << cs.eval.max_steps << " steps): score " << fmt(ev.score) << ", mean steps " << fmt(ev.mean_steps)
          << ", survived " << fmt(ev.survived_fraction) << ", goal reached " << fmt(ev.goal_fraction) << "\n";
  summary << "  trajectory from (";
  for (Index i = 0; i < cs.trajectory_start.size(); ++i) summary << (i ? ", " : "") << fmt(cs.trajectory_start(i));
  summary << "): " << traj.steps << " steps, "
          << (traj.goal ? "reached the goal" : traj.terminal ? "ended in a failure state" : "no terminal state within the cap") << "\n";
  const std::string head = "score " + fmt(std::round(ev.score * 1e4) / 1e4) + ", balancing steps " + fmt(std::round(ev.mean_steps * 10) / 10) +
                           "/" + std::to_string(cs.eval.max_steps) + ", goal " + fmt(std::round(ev.goal_fraction * 1e3) / 1e3);
  if (std::isnan(support_fraction)) return head;
  return head + ", support vectors " + fmt(std::round(support_fraction * 1e4) / 100) + " % of samples";
}

// Final: π̂ = greedy(Q̂_K), its exact Q^π̂, the optimal Q*; q_values.csv and the results.
void finite_final_outputs(const Domain& domain, const TabularMdp& mdp, const QFunction& q, const Matrix& q_star, RunOutput& out,
                          nlohmann::json& results, std::ostringstream& summary) {
  const Index ns = mdp.num_states();
  const auto names = domain.action_names();
  const DeterministicPolicy pi_star = TabularMdp::greedy(q_star, 1e-9);
  const Vector v_star = q_star.rowwise().maxCoeff();
  const Matrix q_hat = tabulate(q, domain, ns);
  const DeterministicPolicy pi_hat = TabularMdp::greedy(q_hat);
  const Matrix q_pi_hat = mdp.evaluate(pi_hat);
  const Vector v_pi_hat = TabularMdp::state_values(q_pi_hat, TabularMdp::to_stochastic(pi_hat, mdp.num_actions()));
  const double loss = (v_star - v_pi_hat).maxCoeff();
  Index arg_s = 0, arg_a = 0;
  const double max_err = (q_hat - q_pi_hat).cwiseAbs().maxCoeff(&arg_s, &arg_a);
  out.files["q_values.csv"] = q_values_csv(domain, q_hat, q_pi_hat, q_star, pi_hat, pi_star);
  const std::string learned = policy_string(pi_hat, names), optimal = policy_string(pi_star, names);
  put(results, result_fields().learned_policy, learned);
  put(results, result_fields().optimal_policy, optimal);
  put(results, result_fields().loss, loss);
  put(results, result_fields().max_abs_q_error, max_err);
  put(results, result_fields().max_abs_q_error_at,
      nlohmann::json{{result_docs().state.name, domain.state_of_index(arg_s)(0)}, {result_docs().action.name, arg_a}});
  summary << "  learned policy  " << learned << "\n  optimal policy  " << optimal
          << (learned == optimal ? "   (identical)" : "   (differs)") << "\n";
  summary << "  loss  max_s V*(s) - V^pi(s) = " << fmt(loss) << "\n";
  summary << "  max |Q^ - Q^pi^| = " << fmt(max_err) << " (state " << fmt(domain.state_of_index(arg_s)(0)) << ", action "
          << names[static_cast<size_t>(arg_a)] << "); Q^pi^ ranges over [" << fmt(q_pi_hat.minCoeff()) << ", "
          << fmt(q_pi_hat.maxCoeff()) << "]\n";
}

}  // namespace apibrm::experiments
