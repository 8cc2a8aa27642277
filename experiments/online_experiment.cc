#include "experiments/online_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/online_api_brm.h"
#include "experiments/common.h"
#include "experiments/continuous_outputs.h"
#include "experiments/domain_defaults.h"
#include "experiments/progress.h"
#include "experiments/run_folder.h"


namespace apibrm::experiments {

namespace {
OnlineOptions online_options(const Config& c, bool finite) {
  OnlineOptions o;
  const std::string method = c.string("experiment.method");
  o.method = method == "growth" ? OnlineMethod::growth : OnlineMethod::online;
  o.steps = c.integer("online.steps");
  o.episode_length = c.integer("online.episode_length");
  o.policy_period = c.integer("online.policy_period");
  o.explore_start = c.number("online.explore_start");
  o.explore_end = c.number("online.explore_end");
  o.explore_end_step = c.integer("online.explore_end_step");
  o.growth_period = c.integer("online.growth_period");
  o.initial_episodes = c.integer("online.initial_episodes");
  o.repair_every = c.integer("online.repair_every");
  o.refactor_every = c.integer("svr.refactor_every");
  o.C = c.number("svr.C");
  o.epsilon = c.number("svr.epsilon");
  o.use_bias = c.boolean("svr.bias");
  o.formulation = formulation_of(c, finite);
  if (c.string("api.next_state_policy") != "greedy")
    throw ConfigError("api.next_state_policy = \"" + c.string("api.next_state_policy") +
                      "\": online runs freeze the greedy next-state policy (\"greedy\")");
  o.validate();
  return o;
}
}  // namespace

namespace {
// A grid from three config lists, or the domain default when the first list is empty.
std::vector<State> grid_of(const Config& c, const std::string& prefix, const std::string& low, const std::string& high,
                           const std::string& counts, const GridSpec& fallback, int dim) {
  const bool given = !c.list(prefix + low).empty();
  const auto& lo = given ? c.list(prefix + low) : fallback.low;
  const auto& hi = given ? c.list(prefix + high) : fallback.high;
  const auto& n = given ? c.list(prefix + counts) : fallback.counts;
  if (static_cast<int>(lo.size()) != dim || hi.size() != lo.size() || n.size() != lo.size())
    throw ConfigError(prefix + low + ", " + high + ", " + counts + ": need one entry each per state variable (" +
                      std::to_string(dim) + ")");
  return state_grid(lo, hi, n);
}

struct ContinuousSettings {
  EvaluationOptions eval;
  std::vector<State> slice;
  std::vector<double> snapshots;  // simulated times, ascending
  State trajectory_start;
  long trajectory_steps = 0;
};

ContinuousSettings continuous_settings(const Config& c, const Domain& domain) {
  const DomainDefaults d = domain_defaults(c.string("domain.name"));
  ContinuousSettings s;
  s.eval.initial_states = grid_of(c, "evaluation.", "grid_low", "grid_high", "grid_counts", d.evaluation, domain.state_dim());
  const long runs = c.integer("evaluation.runs"), cap = c.integer("evaluation.max_steps");
  require(runs >= 0, "evaluation.runs", static_cast<double>(runs), ">= 0 (0: the domain default)");
  require(cap >= 0, "evaluation.max_steps", static_cast<double>(cap), ">= 0 (0: the domain default)");
  s.eval.runs_per_state = runs > 0 ? runs : d.runs;
  s.eval.max_steps = cap > 0 ? cap : d.max_steps;
  s.eval.validate();
  s.slice = grid_of(c, "output.", "slice_low", "slice_high", "slice_counts", d.slice, domain.state_dim());
  s.snapshots = c.list("output.snapshot_times");
  for (double t : s.snapshots) require(t > 0 && std::isfinite(t), "output.snapshot_times", t, "> 0 seconds");
  std::sort(s.snapshots.begin(), s.snapshots.end());
  const auto& start = c.list("output.trajectory_start").empty() ? d.trajectory_start : c.list("output.trajectory_start");
  if (static_cast<int>(start.size()) != domain.state_dim())
    throw ConfigError("output.trajectory_start: needs one entry per state variable (" + std::to_string(domain.state_dim()) + ")");
  s.trajectory_start = Eigen::Map<const Vector>(start.data(), static_cast<Index>(start.size()));
  if (!s.trajectory_start.allFinite()) throw ConfigError("output.trajectory_start: entries must be finite");
  const long steps = c.integer("output.trajectory_steps");
  require(steps >= 0, "output.trajectory_steps", static_cast<double>(steps), ">= 0 (0: the domain default)");
  s.trajectory_steps = steps > 0 ? steps : d.trajectory_steps;
  return s;
}
}  // namespace

RunOutput run_online_experiment(const Config& config) {
  const auto wall0 = std::chrono::steady_clock::now();
  Setup setup = make_setup(config);
  const Domain& domain = *setup.domain;
  const std::optional<TabularMdp> mdp = domain.tabular();
  const OnlineOptions options = online_options(config, mdp.has_value());
  Vector v_star;
  if (mdp) v_star = mdp->policy_iteration().q.rowwise().maxCoeff();
  // Continuous domains: the score by simulation over a grid (§5.4) every evaluation.every steps,
  // policy snapshots, trials and the final trajectory.
  const long eval_every = config.integer("evaluation.every");
  require(eval_every >= 0, "evaluation.every", static_cast<double>(eval_every), ">= 0 (0: only at the end)");
  ContinuousSettings cs;
  if (!mdp) cs = continuous_settings(config, domain);
  const bool write_trials = config.boolean("output.trials") && !mdp;
  Rng eval_rng(static_cast<std::uint64_t>(setup.seed) ^ 0x5bd1e995ULL);
  EvaluationResult last_eval;
  const long total_steps = options.steps + options.initial_episodes * options.episode_length;
  RunOutput out;
  size_t next_snapshot = 0;
  ProgressBar progress(options.steps);
  TrialsTable trials(domain);

  std::ostringstream curve;
  curve << "sim_time_s,samples,score,balancing_steps,n_support,support_fraction,wall_s,step,n_margin,n_error,"
           "kkt_violation,exploration,loss\n";
  long online_steps = 0;
  auto on_report = [&](const OnlineReport& r) {
    double score = std::nan(""), loss = std::nan(""), steps = std::nan("");
    // Chain walk has no physical time: sim_time_s counts steps. balancing_steps is for balancing tasks.
    const double sim_time = mdp ? static_cast<double>(r.step) : static_cast<double>(r.step) * domain.control_step();
    const bool final_report = online_steps >= options.steps;
    if (mdp) {
      const GreedyQuality g = greedy_quality(*r.q, domain, *mdp, v_star);
      score = g.score;
      loss = g.loss;
    } else {
      if ((eval_every > 0 && r.step % eval_every == 0) || final_report) {
        last_eval = evaluate_policy(domain, GreedyPolicy(r.q, domain.num_actions()), cs.eval, eval_rng);
        score = last_eval.score;
        steps = last_eval.mean_steps;
      }
      while (next_snapshot < cs.snapshots.size() && sim_time >= cs.snapshots[next_snapshot] - 1e-9 && !final_report) {
        out.files[policy_grid_name(cs.snapshots[next_snapshot])] = policy_grid_csv(domain, *r.q, cs.slice);
        ++next_snapshot;
      }
    }
    const double frac = r.samples > 0 ? static_cast<double>(r.svr.n_support()) / static_cast<double>(r.samples) : 0.0;
    curve << fmt(sim_time) << "," << r.samples << "," << (std::isnan(score) ? "" : fmt(score)) << ","
          << (std::isnan(steps) ? "" : fmt(steps)) << "," << r.svr.n_support() << "," << fmt(frac)
          << "," << fmt(r.wall_s) << "," << r.step << "," << r.svr.n_margin << "," << r.svr.n_error << ","
          << fmt(r.svr.kkt_violation) << "," << fmt(r.exploration) << "," << (mdp ? fmt(loss) : "") << "\n";
    std::ostringstream text;
    text << "t " << fmt(std::round(sim_time * 10) / 10) << "/" << fmt(std::round(static_cast<double>(total_steps) * (mdp ? 1.0 : domain.control_step()) * 10) / 10)
         << (mdp ? " steps" : " s") << "  samples " << r.samples << "  |S| " << r.svr.n_margin << "  |E| " << r.svr.n_error;
    if (!std::isnan(last_eval.score) && !mdp && r.step >= eval_every && eval_every > 0) text << "  score " << fmt(std::round(last_eval.score * 1e4) / 1e4);
    progress.update(online_steps, text.str());
  };
  auto on_transition = [&](const OnlineTransition& t) {
    online_steps += 1;
    if (write_trials) trials.add(t);
  };
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const OnlineResult result = online_api_brm(domain, *setup.map, *setup.kernel, options, rng, on_report, on_transition);
  progress.finish();
  const OnlineReport& last = result.reports.back();

  out.files["learning_curve.csv"] = curve.str();
  std::ostringstream summary;
  const std::string method = config.string("experiment.method");
  summary << "apibrm run: " << config.string("experiment.name") << " — " << domain.name() << ", "
          << (method == "growth" ? "online-growth API-BRMε (Method-3)" : "online API-BRMε (Method-2)") << ", seed "
          << setup.seed << "\n";
  summary << "  " << last.step << " transitions in " << result.episodes << " episodes, policy refreshed every "
          << options.policy_period << " steps; " << last.samples << " SVR samples (" << to_string(options.formulation) << ")\n";
  summary << "  final: |S| = " << last.svr.n_margin << ", |E| = " << last.svr.n_error << ", |R| = " << last.svr.n_remaining
          << ", KKT violation " << fmt(last.svr.kkt_violation) << ", solver " << svr::to_string(last.svr.status) << "\n";
  const double support_fraction = last.samples > 0 ? static_cast<double>(last.svr.n_support()) / static_cast<double>(last.samples) : 0.0;
  nlohmann::json results;
  results["transitions"] = last.step;
  results["episodes"] = result.episodes;
  results["samples_last"] = last.samples;
  results["n_support_last"] = last.svr.n_support();
  results["n_margin_last"] = last.svr.n_margin;
  results["n_error_last"] = last.svr.n_error;
  results["support_fraction_last"] = support_fraction;
  results["margin_fraction_last"] = last.samples > 0 ? static_cast<double>(last.svr.n_margin) / static_cast<double>(last.samples) : 0.0;
  results["kkt_violation_last"] = last.svr.kkt_violation;
  results["solver_status"] = svr::to_string(last.svr.status);
  results["formulation"] = to_string(options.formulation);
  std::string headline;
  if (!mdp) {
    const double final_time = static_cast<double>(last.step) * domain.control_step();
    out.files[policy_grid_name(final_time)] = policy_grid_csv(domain, *result.q, cs.slice);
    out.files["q_grid.csv"] = q_grid_csv(domain, *result.q, cs.slice);
    out.files["v_grid.csv"] = v_grid_csv(domain, *result.q, cs.slice);
    out.files["evaluation.csv"] = evaluation_csv(domain, last_eval);
    if (write_trials) out.files["trials.csv"] = trials.str();
    Rng traj_rng(static_cast<std::uint64_t>(setup.seed) ^ 0x27d4eb2fULL);
    const TrajectoryResult traj = greedy_trajectory(domain, *result.q, cs.trajectory_start, cs.trajectory_steps, traj_rng);
    out.files["trajectory.csv"] = traj.csv;
    results["score"] = last_eval.score;
    results["balancing_steps"] = last_eval.mean_steps;
    results["survived_fraction"] = last_eval.survived_fraction;
    results["goal_fraction"] = last_eval.goal_fraction;
    results["evaluation_states"] = cs.eval.initial_states.size();
    results["evaluation_runs"] = cs.eval.runs_per_state;
    results["evaluation_max_steps"] = cs.eval.max_steps;
    results["trajectory_steps"] = traj.steps;
    results["trajectory_terminal"] = traj.terminal;
    results["trajectory_goal"] = traj.goal;
    results["trajectory_return"] = traj.discounted_return;
    summary << "  evaluation over " << cs.eval.initial_states.size() << " initial states x " << cs.eval.runs_per_state
            << " runs (cap " << cs.eval.max_steps << " steps): score " << fmt(last_eval.score) << ", mean steps "
            << fmt(last_eval.mean_steps) << ", survived " << fmt(last_eval.survived_fraction) << ", goal reached "
            << fmt(last_eval.goal_fraction) << "\n";
    summary << "  trajectory from (" ;
    for (Index i = 0; i < cs.trajectory_start.size(); ++i) summary << (i ? ", " : "") << fmt(cs.trajectory_start(i));
    summary << "): " << traj.steps << " steps, " << (traj.goal ? "reached the goal" : traj.terminal ? "ended in a failure state" : "no terminal state within the cap") << "\n";
    headline = "score " + fmt(std::round(last_eval.score * 1e4) / 1e4) + ", balancing steps " +
               fmt(std::round(last_eval.mean_steps * 10) / 10) + "/" + std::to_string(cs.eval.max_steps) + ", goal " +
               fmt(std::round(last_eval.goal_fraction * 1e3) / 1e3) + ", support vectors " +
               fmt(std::round(support_fraction * 1e4) / 100) + " % of samples";
  }
  if (mdp) {
    const Index ns = mdp->num_states();
    const Matrix q_star = mdp->policy_iteration().q;
    const Matrix q_hat = tabulate(*result.q, domain, ns);
    const GreedyQuality g = greedy_quality(*result.q, domain, *mdp, v_star);
    const DeterministicPolicy pi_star = TabularMdp::greedy(q_star, 1e-9);
    const Matrix q_pi_hat = mdp->evaluate(g.policy);
    const double max_err = (q_hat - q_pi_hat).cwiseAbs().maxCoeff();
    out.files["q_values.csv"] = q_values_csv(domain, q_hat, q_pi_hat, q_star, g.policy, pi_star);
    const auto names = domain.action_names();
    results["learned_policy"] = policy_string(g.policy, names);
    results["optimal_policy"] = policy_string(pi_star, names);
    results["loss"] = g.loss;
    results["max_abs_q_error"] = max_err;
    summary << "  learned policy  " << policy_string(g.policy, names) << "\n  optimal policy  " << policy_string(pi_star, names)
            << "\n  loss  max_s V*(s) - V^pi(s) = " << fmt(g.loss) << "\n  max |Q^ - Q^pi^| = " << fmt(max_err) << "\n";
    headline = "policy " + policy_string(g.policy, names) + ", loss " + fmt(g.loss);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "  wall time " << fmt(std::round(wall * 1e4) / 1e4) << " s\n";
  summary << "  result: " << headline << "\n";
  add_manifest(out, config, setup.seed, results, {{"wall_s", wall}});
  out.summary = summary.str();
  return out;
}

}  // namespace apibrm::experiments
