#include "experiments/online_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "config/evaluation_settings.h"
#include "config/learner_options.h"
#include "config/setup.h"
#include "core/checkpoint.h"
#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/online_api_brm.h"
#include "core/rl/tabulate.h"
#include "core/text.h"
#include "experiments/continuous_outputs.h"
#include "experiments/final_outputs.h"
#include "experiments/model_file.h"
#include "experiments/progress.h"
#include "experiments/run_checkpoint.h"
#include "experiments/run_results.h"
#include "experiments/run_tables.h"


namespace apibrm::experiments {

namespace {

// The run-level settings of an online run, read from the config once at the driver's entry (the
// learner's own are OnlineOptions): evaluation.every, output.trials, the continuous domains'
// evaluation and output settings, checkpoint.*. ConfigError names the key.
struct OnlineRunSettings {
  long eval_every = 0;                           // evaluation.every (0: only at the end)
  bool write_trials = false;                     // output.trials, on a continuous domain
  std::optional<ContinuousSettings> continuous;  // none on a finite domain
  CheckpointSettings checkpoints;
};

OnlineRunSettings online_run_settings(const Config& config, const Domain& domain, bool finite) {
  OnlineRunSettings s;
  s.eval_every = config.integer("evaluation.every");
  require(s.eval_every >= 0, "evaluation.every", static_cast<double>(s.eval_every), ">= 0 (0: only at the end)");
  if (!finite) s.continuous = continuous_settings(config, domain);
  s.write_trials = config.boolean("output.trials") && !finite;
  s.checkpoints = checkpoint_settings(config);
  return s;
}

// Everything an online run records while it learns: learning_curve.csv, the policy snapshots, the
// last score, trials.csv and the progress bar.
class OnlineRecorder {
 public:
  OnlineRecorder(const OnlineRunSettings& run, const Domain& domain, const std::optional<TabularMdp>& mdp, const OnlineOptions& options,
                 long seed)
      : domain_(domain), mdp_(mdp), options_(options), seed_(static_cast<std::uint64_t>(seed)),
        progress_(options.steps), trials_(domain) {
    if (mdp_) v_star_ = mdp_->policy_iteration().q.rowwise().maxCoeff();
    // Continuous domains: the score by simulation over a grid (§5.4) every evaluation.every steps,
    // policy snapshots, trials and the final trajectory.
    eval_every_ = run.eval_every;
    if (run.continuous) cs_ = *run.continuous;
    write_trials_ = run.write_trials;
    total_steps_ = options.steps + options.initial_episodes * options.episode_length;
    curve_ << learning_curve_table().header();
  }
  void report(const OnlineReport& r);
  void transition(const OnlineTransition& t) {
    online_steps_ += 1;
    if (write_trials_) trials_.add(t);
    if (options_.check_exact) visited_.push_back(*t.state);
  }
  void finish() { progress_.finish(); }
  // check_exact, at the last report: the fraction of the evaluation states (S₀ and the policy
  // slice; a finite domain's states) and of the states the learner visited where the solver's
  // greedy action is the exact solver's (NaN without).
  double exact_agreement = std::nan(""), exact_agreement_visited = std::nan("");
  // Checkpoints: what has been recorded so far (the rows, the snapshots, the positions), and the
  // wall time spent before a resumed run started.
  std::string save() const;
  void restore(const std::string& bytes);
  double wall_before_s = 0.0;


 private:
  void progress_text(const OnlineReport& r, double sim_time);
  double agreement(const KernelQFunction& q, const std::shared_ptr<const KernelQFunction>& q_exact,
                   const std::vector<State>& states) const;
  std::vector<State> visited_;  // check_exact: every state the learner acted in
  const Domain& domain_;
  const std::optional<TabularMdp>& mdp_;
  const OnlineOptions& options_;
  std::uint64_t seed_;
  ProgressBar progress_;
  long eval_every_ = 0, total_steps_ = 0, online_steps_ = 0;
  size_t next_snapshot_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();

 public:  // what the final tables read
  TrialsTable trials_;
  RunOutput out;
  ContinuousSettings cs_;
  EvaluationResult last_eval;
  long last_eval_point_ = 0;  // the step of the last evaluation (its episode streams' point)
  Vector v_star_;
  std::ostringstream curve_;
  bool write_trials_ = false;
};

std::string OnlineRecorder::save() const {
  ArchiveWriter a;
  a.put(curve_.str());
  a.put(static_cast<std::uint64_t>(out.files.size()));
  for (const auto& [name, content] : out.files) {
    a.put(name);
    a.put(content);
  }
  a.put(trials_.str());
  for (const long v : {static_cast<long>(next_snapshot_), online_steps_, last_eval_point_}) a.put(v);
  a.put(last_eval.score);
  a.put(wall_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  a.put(static_cast<std::uint64_t>(visited_.size()));
  for (const State& s : visited_) a.put(s);
  return a.bytes();
}

void OnlineRecorder::restore(const std::string& bytes) {
  ArchiveReader a(bytes, "checkpoint (recorded outputs)");
  curve_.str(a.get_string());
  curve_.seekp(0, std::ios_base::end);
  const auto n = a.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    std::string name = a.get_string();
    out.files[name] = a.get_string();
  }
  trials_.restore(a.get_string());
  next_snapshot_ = static_cast<size_t>(a.get<long>());
  online_steps_ = a.get<long>();
  last_eval_point_ = a.get<long>();
  last_eval.score = a.get<double>();
  wall_before_s = a.get<double>();
  const auto visited = a.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < visited; ++i) visited_.push_back(a.get_vector_xd());
  a.finish();
}

void OnlineRecorder::report(const OnlineReport& r) {
  double score = std::nan(""), loss = std::nan(""), steps = std::nan("");
  // Chain walk has no physical time: sim_time_s counts steps. balancing_steps is for balancing tasks.
  const double sim_time = mdp_ ? static_cast<double>(r.step) : static_cast<double>(r.step) * domain_.control_step();
  const bool final_report = online_steps_ >= options_.steps;
  if (mdp_) {
    const GreedyQuality g = greedy_quality(*r.q, domain_, *mdp_, v_star_);
    score = g.score;
    loss = g.loss;
  } else {
    if ((eval_every_ > 0 && r.step % eval_every_ == 0) || final_report) {
      last_eval = evaluate_policy(domain_, GreedyPolicy(r.q, domain_.num_actions()), cs_.eval, {seed_, r.step});
      last_eval_point_ = r.step;
      score = last_eval.score;
      steps = last_eval.mean_steps;
    }
    while (next_snapshot_ < cs_.snapshots.size() && sim_time >= cs_.snapshots[next_snapshot_] - 1e-9 && !final_report) {
      out.files[policy_grid_name(cs_.snapshots[next_snapshot_])] = policy_grid_csv(domain_, *r.q, cs_.slice);
      ++next_snapshot_;
    }
  }
  CurveRow row{r, sim_time, unscored(), loss};
  row.score.score = score;
  row.score.mean_steps = steps;
  curve_ << learning_curve_table().row(row);
  if (r.q_exact && final_report) {
    std::vector<State> states;
    if (mdp_) {
      for (Index s = 0; s < mdp_->num_states(); ++s) states.push_back(domain_.state_of_index(s));
    } else {
      states = cs_.eval.initial_states;
      states.insert(states.end(), cs_.slice.begin(), cs_.slice.end());
    }
    exact_agreement = agreement(*r.q, r.q_exact, states);
    exact_agreement_visited = agreement(*r.q, r.q_exact, visited_);
  }
  progress_text(r, sim_time);
}

double OnlineRecorder::agreement(const KernelQFunction& q, const std::shared_ptr<const KernelQFunction>& q_exact,
                                 const std::vector<State>& states) const {
  const int na = domain_.num_actions();
  const GreedyPolicy mine(std::make_shared<KernelQFunction>(q), na), exact(q_exact, na);
  long same = 0;
  for (const State& s : states) same += mine.action(domain_.acting_state(s)) == exact.action(domain_.acting_state(s)) ? 1 : 0;
  return states.empty() ? std::nan("") : static_cast<double>(same) / static_cast<double>(states.size());
}

void OnlineRecorder::progress_text(const OnlineReport& r, double sim_time) {
  const bool finite = mdp_.has_value();
  std::ostringstream text;
  text << "t " << fmt(std::round(sim_time * 10) / 10) << "/"
       << fmt(std::round(static_cast<double>(total_steps_) * (finite ? 1.0 : domain_.control_step()) * 10) / 10)
       << (finite ? " steps" : " s") << "  samples " << r.samples << "  |S| " << r.svr.n_margin << "  |E| " << r.svr.n_error;
  if (!std::isnan(last_eval.score) && !finite && r.step >= eval_every_ && eval_every_ > 0)
    text << "  score " << fmt(std::round(last_eval.score * 1e4) / 1e4);
  progress_.update(online_steps_, text.str());
}

// The final tables of a continuous domain (final_outputs.h) and trials.csv.
std::string continuous_final(const Domain& domain, const OnlineResult& result, OnlineRecorder& rec, long seed,
                             double support_fraction, nlohmann::json& results, std::ostringstream& summary) {
  if (rec.write_trials_) rec.out.files["trials.csv"] = rec.trials_.str();
  const double final_time = static_cast<double>(result.reports.back().step) * domain.control_step();
  return continuous_final_outputs(domain, *result.q, rec.cs_, rec.last_eval, {final_time, seed, support_fraction}, rec.out,
                                  results, summary);
}

// q_values.csv of a finite domain, its results and summary lines.
std::string finite_final(const Domain& domain, const TabularMdp& mdp, const OnlineResult& result, OnlineRecorder& rec,
                         nlohmann::json& results, std::ostringstream& summary) {
  const Index ns = mdp.num_states();
  const Matrix q_star = mdp.policy_iteration().q;
  const Matrix q_hat = tabulate(*result.q, domain, ns);
  const GreedyQuality g = greedy_quality(*result.q, domain, mdp, rec.v_star_);
  const DeterministicPolicy pi_star = TabularMdp::greedy(q_star, 1e-9);
  const Matrix q_pi_hat = mdp.evaluate(g.policy);
  const double max_err = (q_hat - q_pi_hat).cwiseAbs().maxCoeff();
  rec.out.files["q_values.csv"] = q_values_csv(domain, q_hat, q_pi_hat, q_star, g.policy, pi_star);
  const auto names = domain.action_names();
  put(results, result_fields().learned_policy, policy_string(g.policy, names));
  put(results, result_fields().optimal_policy, policy_string(pi_star, names));
  put(results, result_fields().loss, g.loss);
  put(results, result_fields().max_abs_q_error, max_err);
  summary << "  learned policy  " << policy_string(g.policy, names) << "\n  optimal policy  " << policy_string(pi_star, names)
          << "\n  loss  max_s V*(s) - V^pi(s) = " << fmt(g.loss) << "\n  max |Q^ - Q^pi^| = " << fmt(max_err) << "\n";
  return "policy " + policy_string(g.policy, names) + ", loss " + fmt(g.loss);
}

std::string solver_text(const OnlineOptions& o, const OnlineReport& last) {
  if (o.solver == OnlineSolver::exact) return "solver";
  if (o.solver == OnlineSolver::tolerance) return "tolerance solver (gap < " + fmt(o.decomposition.tolerance) + ")";
  return "low-rank solver (" + std::to_string(last.rank) + " landmarks of at most " + std::to_string(o.low_rank.rank) +
         ", Delta - eps = " + fmt(o.low_rank.primal.delta_for(o.evaluation.problem.epsilon) - o.evaluation.problem.epsilon) + ")";
}

nlohmann::json online_results(const OnlineResult& result, const OnlineOptions& options, const OnlineRecorder& rec) {
  const OnlineReport& last = result.reports.back();
  const double n = static_cast<double>(last.samples);
  nlohmann::json results;
  put(results, result_fields().transitions, last.step);
  put(results, result_fields().episodes, result.episodes);
  put(results, result_fields().samples_last, last.samples);
  put(results, result_fields().n_support_last, last.svr.n_support());
  put(results, result_fields().n_margin_last, last.svr.n_margin);
  put(results, result_fields().n_error_last, last.svr.n_error);
  put(results, result_fields().support_fraction_last, last.samples > 0 ? static_cast<double>(last.svr.n_support()) / n : 0.0);
  put(results, result_fields().margin_fraction_last, last.samples > 0 ? static_cast<double>(last.svr.n_margin) / n : 0.0);
  put(results, result_fields().kkt_violation_last, last.svr.kkt_violation);
  put(results, result_fields().solver_status, svr::to_string(last.svr.status));
  put(results, result_fields().online_solver, to_string(options.solver));
  if (options.solver == OnlineSolver::low_rank) put(results, result_fields().rank_last, last.rank);
  if (options.check_exact) {
    put(results, result_fields().exact_q_gap_last, last.exact_q_gap);
    put(results, result_fields().exact_agreement_last, rec.exact_agreement);
    put(results, result_fields().exact_agreement_visited_last, rec.exact_agreement_visited);
  }
  put(results, result_fields().formulation, to_string(options.evaluation.formulation));
  return results;
}

}  // namespace

namespace {

// checkpoint.*: the learner's state and the recorder's, together in OUT.checkpoint.
OnlineCheckpoints checkpoints_of(const Config& config, const CheckpointSettings& cs, const RunControl& control, OnlineRecorder& rec) {
  OnlineCheckpoints ck;
  ck.every_steps = cs.every_steps;
  ck.every_s = cs.every_s;
  if (cs.on() && !control.out.empty())
    ck.save = [&config, &rec, out = control.out](const std::string& state, long step) {
      try {
        write_checkpoint(out, {config.to_json(), config.hash(), step, state, rec.save()});
        return true;
      } catch (const InputError& e) {  // a full disk, say: the run goes on, the previous checkpoint stands
        std::cerr << "apibrm: checkpoint at step " << step << " not written (" << e.what()
                  << "); the previous one stands, the next is tried when it is due\n";
        return false;
      }
    };
  if (control.resume) ck.resume = &control.resume->learner;
  return ck;
}

}  // namespace

RunOutput run_online_experiment(const Config& config, const RunControl& control) {
  const auto wall0 = std::chrono::steady_clock::now();
  Setup setup = make_setup(config);
  const Domain& domain = *setup.domain;
  const std::optional<TabularMdp> mdp = domain.tabular();
  const OnlineOptions options = online_options(config, mdp.has_value());
  const OnlineRunSettings run = online_run_settings(config, domain, mdp.has_value());
  OnlineRecorder rec(run, domain, mdp, options, setup.seed);
  if (control.resume) rec.restore(control.resume->recorder);
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const OnlineResult result = online_api_brm(
      domain, *setup.map, *setup.kernel, options, rng, [&](const OnlineReport& r) { rec.report(r); },
      [&](const OnlineTransition& t) { rec.transition(t); }, checkpoints_of(config, run.checkpoints, control, rec));
  rec.finish();
  const OnlineReport& last = result.reports.back();
  RunOutput& out = rec.out;
  out.files["learning_curve.csv"] = rec.curve_.str();
  out.files["model.json"] = model_json(config, *result.q, setup.seed, rec.last_eval_point_);
  std::ostringstream summary;
  summary << "apibrm run: " << config.string("experiment.name") << " — " << domain.name() << ", "
          << (options.method == OnlineMethod::growth ? "online-growth API-BRMε (Method-3)" : "online API-BRMε (Method-2)") << ", seed " << setup.seed
          << "\n";
  summary << "  " << last.step << " transitions in " << result.episodes << " episodes, policy refreshed every "
          << options.policy_period << " steps; " << last.samples << " SVR samples (" << to_string(options.evaluation.formulation) << ")\n";
  summary << "  final: |S| = " << last.svr.n_margin << ", |E| = " << last.svr.n_error << ", |R| = " << last.svr.n_remaining
          << ", KKT violation " << fmt(last.svr.kkt_violation) << ", " << solver_text(options, last) << " "
          << svr::to_string(last.svr.status) << "\n";
  nlohmann::json results = online_results(result, options, rec);
  const std::string headline =
      mdp ? finite_final(domain, *mdp, result, rec, results, summary)
          : continuous_final(domain, result, rec, setup.seed, results[result_fields().support_fraction_last.name].get<double>(), results, summary);
  const double wall = rec.wall_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "  wall time " << fmt(std::round(wall * 1e4) / 1e4) << " s\n";
  summary << "  result: " << headline << "\n";
  add_manifest(out, config, setup.seed, results, {{timing_fields().wall_s.name, wall}});
  out.summary = summary.str();
  return std::move(out);
}

}  // namespace apibrm::experiments
