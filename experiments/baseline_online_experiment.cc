#include "experiments/baseline_online_experiment.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "config/baseline_options.h"
#include "config/evaluation_settings.h"
#include "config/learner_options.h"
#include "config/setup.h"
#include "core/error.h"
#include "core/rl/baselines/online_lspi.h"
#include "core/rl/evaluation.h"
#include "core/rl/tabulate.h"
#include "core/text.h"
#include "experiments/baseline_tables.h"
#include "experiments/continuous_outputs.h"
#include "experiments/final_outputs.h"
#include "experiments/model_file.h"
#include "experiments/progress.h"
#include "experiments/run_results.h"

namespace apibrm::experiments {

namespace {

std::unique_ptr<OnlineLearner> make_learner(const Config& c, Algorithm a, const Domain& domain, std::string& description) {
  const LinearBasis basis = linear_basis(c, domain);
  std::ostringstream d;
  d << "  basis: " << basis.state_basis().describe() << ", " << basis.num_actions() << " actions (" << basis.size() << " weights)";
  if (a == Algorithm::lspi) {
    const double lambda = lspi_settings(c, a).lambda;
    d << "; A0 = lambda I, lambda = " << lambda << ", A^-1 by Sherman-Morrison\n";
    description = d.str();
    return std::make_unique<OnlineLspi>(basis, domain.discount(), lambda);
  }
  const QLearningSettings s = q_learning_settings(c);
  d << "; step size " << s.step_size << ", "
    << (s.replay_size > 0 ? "experience replay of " + std::to_string(s.replay_updates) + " per step from the last " + std::to_string(s.replay_size)
                          : std::string("no experience replay"))
    << "\n";
  description = d.str();
  return std::make_unique<QLearning>(basis, domain.discount(), s);
}

// learning_curve.csv, the snapshots and the last score while the loop runs.
struct Recorder {
  Recorder(const Config& c, const Domain& d, const std::optional<TabularMdp>& m, long total, long run_seed)
      : domain(d), mdp(m), eval_every(c.integer("evaluation.every")), steps(total), seed(static_cast<std::uint64_t>(run_seed)) {
    require(eval_every >= 0, "evaluation.every", static_cast<double>(eval_every), ">= 0 (0: only at the end)");
    if (mdp) v_star = mdp->policy_iteration().q.rowwise().maxCoeff();
    else cs = continuous_settings(c, domain);
    curve << baseline_curve_table().header();
  }
  const Domain& domain;
  const std::optional<TabularMdp>& mdp;
  ContinuousSettings cs;
  long eval_every = 0, steps = 0;
  std::uint64_t seed = 0;
  Vector v_star;
  std::ostringstream curve;
  RunOutput out;
  EvaluationResult last;
  size_t next_snapshot = 0;

  void report(const OnlineLoopReport& r) {
    const double sim = mdp ? static_cast<double>(r.step) : static_cast<double>(r.step) * domain.control_step();
    double score = std::nan(""), loss = std::nan(""), balancing = std::nan("");
    if (mdp) {
      const GreedyQuality g = greedy_quality(*r.q, domain, *mdp, v_star);
      score = g.score;
      loss = g.loss;
    } else {
      if ((eval_every > 0 && r.step % eval_every == 0) || r.step == steps) {
        last = evaluate_policy(domain, GreedyPolicy(r.q, domain.num_actions()), cs.eval, {seed, r.step});
        score = last.score;
        balancing = last.mean_steps;
      }
      while (next_snapshot < cs.snapshots.size() && sim >= cs.snapshots[next_snapshot] - 1e-9 && r.step < steps)
        out.files[policy_grid_name(cs.snapshots[next_snapshot++])] = policy_grid_csv(domain, *r.q, cs.slice);
    }
    curve << baseline_curve_table().row({r, sim, score, balancing, loss});
  }
};

}  // namespace

RunOutput run_baseline_online_experiment(const Config& config) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Algorithm algorithm = algorithm_of(config);
  Setup setup = make_setup(config);
  const Domain& domain = *setup.domain;
  const std::optional<TabularMdp> mdp = domain.tabular();
  const OnlineOptions options = online_options(config, mdp.has_value());
  std::string description;
  std::unique_ptr<OnlineLearner> learner = make_learner(config, algorithm, domain, description);
  Recorder rec(config, domain, mdp, options.steps, setup.seed);
  TrialsTable trials(domain);
  const bool write_trials = config.boolean("output.trials") && !mdp;
  ProgressBar progress(options.steps);
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const long episodes = run_online_loop(domain, *learner, options, rng, [&](const OnlineLoopReport& r) {
    rec.report(r);
    progress.update(r.step, "step " + std::to_string(r.step) + "/" + std::to_string(options.steps));
  }, [&](const OnlineTransition& t) { if (write_trials) trials.add(t); });
  progress.finish();
  RunOutput& out = rec.out;
  std::ostringstream summary;
  nlohmann::json results;
  summary << "apibrm run: " << config.string("experiment.name") << " — " << domain.name() << ", online "
          << (algorithm == Algorithm::lspi ? "LSPI (Busoniu et al. 2010)" : "Q-learning") << ", seed " << setup.seed << "\n"
          << "  " << options.steps << " transitions in " << episodes << " episodes, policy improved every " << options.policy_period
          << " steps\n" << description;
  const auto q = learner->q();
  std::string headline;
  if (mdp) {
    finite_final_outputs(domain, *mdp, *q, mdp->policy_iteration().q, out, results, summary);
    headline = "policy " + results[result_fields().learned_policy.name].get<std::string>() + ", loss " + fmt(results[result_fields().loss.name].get<double>());
  } else {
    if (write_trials) out.files["trials.csv"] = trials.str();
    headline = continuous_final_outputs(domain, *q, rec.cs, rec.last, {static_cast<double>(options.steps) * domain.control_step(), setup.seed, std::nan("")},
                                        out, results, summary);
  }
  const auto& lq = dynamic_cast<const LinearQFunction&>(*q);
  out.files["learning_curve.csv"] = rec.curve.str();
  out.files["linear_model.json"] = linear_model_json(config, to_string(algorithm), lq, setup.seed, options.steps);
  put(results, result_fields().algorithm, to_string(algorithm));
  put(results, result_fields().transitions, options.steps);
  put(results, result_fields().episodes, episodes);
  put(results, result_fields().model_size, lq.weights().size());
  if (const auto* ql = dynamic_cast<const QLearning*>(learner.get()); ql && ql->diverged_at() > 0) {
    put(results, result_fields().diverged_at_step, ql->diverged_at());
    summary << "  Q-learning diverged at transition " << ql->diverged_at() << ": its weights stopped there (lower q_learning.step_size)\n";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "  wall time " << fmt(std::round(wall * 1e4) / 1e4) << " s\n  result: " << headline << "\n";
  add_manifest(out, config, setup.seed, results, {{timing_fields().wall_s.name, wall}});
  out.summary = summary.str();
  return std::move(out);
}

}  // namespace apibrm::experiments
