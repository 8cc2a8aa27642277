#include "experiments/online_experiment.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/online_api_brm.h"
#include "experiments/common.h"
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

RunOutput run_online_experiment(const Config& config) {
  const auto wall0 = std::chrono::steady_clock::now();
  Setup setup = make_setup(config);
  const Domain& domain = *setup.domain;
  const std::optional<TabularMdp> mdp = domain.tabular();
  const OnlineOptions options = online_options(config, mdp.has_value());
  Vector v_star;
  if (mdp) v_star = mdp->policy_iteration().q.rowwise().maxCoeff();
  // Continuous domains: the score by simulation over a grid (§5.4), every evaluation.every steps.
  EvaluationOptions eval;
  const long eval_every = config.integer("evaluation.every");
  require(eval_every >= 0, "evaluation.every", static_cast<double>(eval_every), ">= 0 (0: only at the end)");
  if (!mdp) {
    const auto& lo = config.list("evaluation.grid_low");
    if (lo.empty()) throw ConfigError("evaluation.grid_low: continuous domains need an evaluation grid (grid_low, grid_high, grid_counts)");
    eval.initial_states = state_grid(lo, config.list("evaluation.grid_high"), config.list("evaluation.grid_counts"));
    if (static_cast<int>(lo.size()) != domain.state_dim())
      throw ConfigError("evaluation.grid_low: needs one entry per state variable (" + std::to_string(domain.state_dim()) + ")");
    eval.runs_per_state = config.integer("evaluation.runs");
    eval.max_steps = config.integer("evaluation.max_steps");
    eval.validate();
  }
  Rng eval_rng(static_cast<std::uint64_t>(setup.seed) ^ 0x5bd1e995ULL);
  EvaluationResult last_eval;

  std::ostringstream curve;
  curve << "sim_time_s,samples,score,balancing_steps,n_support,support_fraction,wall_s,step,n_margin,n_error,"
           "kkt_violation,exploration,loss\n";
  auto on_report = [&](const OnlineReport& r) {
    double score = std::nan(""), loss = std::nan(""), steps = std::nan("");
    if (mdp) {
      const GreedyQuality g = greedy_quality(*r.q, domain, *mdp, v_star);
      score = g.score;
      loss = g.loss;
    } else if ((eval_every > 0 && r.step % eval_every == 0) || r.step >= options.steps + options.initial_episodes * options.episode_length) {
      last_eval = evaluate_policy(domain, GreedyPolicy(r.q, domain.num_actions()), eval, eval_rng);
      score = last_eval.score;
      steps = last_eval.mean_steps;
    }
    const double frac = r.samples > 0 ? static_cast<double>(r.svr.n_support()) / static_cast<double>(r.samples) : 0.0;
    // Chain walk has no physical time: sim_time_s counts steps. balancing_steps is for balancing tasks.
    const double sim_time = mdp ? static_cast<double>(r.step) : static_cast<double>(r.step) * domain.control_step();
    curve << fmt(sim_time) << "," << r.samples << "," << (std::isnan(score) ? "" : fmt(score)) << ","
          << (std::isnan(steps) ? "" : fmt(steps)) << "," << r.svr.n_support() << "," << fmt(frac)
          << "," << fmt(r.wall_s) << "," << r.step << "," << r.svr.n_margin << "," << r.svr.n_error << ","
          << fmt(r.svr.kkt_violation) << "," << fmt(r.exploration) << "," << (mdp ? fmt(loss) : "") << "\n";
  };
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const OnlineResult result = online_api_brm(domain, *setup.map, *setup.kernel, options, rng, on_report);
  const OnlineReport& last = result.reports.back();

  RunOutput out;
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
  nlohmann::json results;
  results["transitions"] = last.step;
  results["samples_last"] = last.samples;
  results["n_support_last"] = last.svr.n_support();
  results["kkt_violation_last"] = last.svr.kkt_violation;
  results["solver_status"] = svr::to_string(last.svr.status);
  results["formulation"] = to_string(options.formulation);
  if (!mdp) {
    results["score"] = last_eval.score;
    results["balancing_steps"] = last_eval.mean_steps;
    results["survived_fraction"] = last_eval.survived_fraction;
    results["goal_fraction"] = last_eval.goal_fraction;
    summary << "  evaluation over " << eval.initial_states.size() << " initial states x " << eval.runs_per_state
            << " runs (cap " << eval.max_steps << " steps): score " << fmt(last_eval.score) << ", mean steps "
            << fmt(last_eval.mean_steps) << ", survived " << fmt(last_eval.survived_fraction) << ", goal reached "
            << fmt(last_eval.goal_fraction) << "\n";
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
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "  wall time " << fmt(std::round(wall * 1e4) / 1e4) << " s\n";
  add_manifest(out, config, setup.seed, results, {{"wall_s", wall}});
  out.summary = summary.str();
  return out;
}

}  // namespace apibrm::experiments
