#include "experiments/baseline_experiment.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "config/baseline_options.h"
#include "config/evaluation_settings.h"
#include "config/setup.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/baseline_tables.h"
#include "experiments/final_outputs.h"
#include "experiments/model_file.h"
#include "experiments/offline_data.h"
#include "experiments/run_results.h"
#include "experiments/transitions_csv.h"

namespace apibrm::experiments {

namespace {

// What a baseline learner hands back: its Q, its files, and the summary lines of its fit.
struct BaselineFit {
  std::shared_ptr<const QFunction> q;
  std::map<std::string, std::string> files;  // iterations.csv and the model file
  std::string lines;                         // the summary's description of the learner and its stop
  long iterations = 0, model_size = 0;       // model size: weights, or tree nodes
  std::string stop;
};

BaselineFit fit_linear(const Config& config, Algorithm algorithm, const Domain& domain, const Dataset& data, long seed) {
  const LspiSettings settings = lspi_settings(config, algorithm);
  const LinearBasis basis = linear_basis(config, domain);
  const LspiResult r = lspi(data, basis, domain.discount(), settings);
  BaselineFit fit{r.q, {}, "", static_cast<long>(r.iterations.size()), basis.size(), r.stop};
  std::ostringstream csv, lines;
  csv << lspi_iterations_table().header();
  for (const LspiIteration& it : r.iterations) csv << lspi_iterations_table().row(it);
  fit.files["iterations.csv"] = csv.str();
  fit.files["linear_model.json"] = linear_model_json(config, to_string(algorithm), *r.q, seed, 0);
  lines << "  basis: " << basis.state_basis().describe() << ", " << basis.num_actions() << " actions (" << basis.size()
        << " weights); lambda = " << settings.lambda << ", gamma = " << domain.discount() << "\n";
  lines << "  " << r.iterations.size() << " policy iterations, stopped on: " << r.stop << " (last weight change "
        << fmt(r.iterations.back().weight_change) << ")\n";
  fit.lines = lines.str();
  return fit;
}

BaselineFit fit_trees(const Config& config, const Domain& domain, const Dataset& data, long seed) {
  const FqiSettings settings = fqi_settings(config, domain.state_dim() + 1);
  const FqiResult r = fitted_q_iteration(data, domain.num_actions(), domain.discount(), settings, static_cast<std::uint64_t>(seed));
  const ExtraTrees& trees = r.q->trees();
  BaselineFit fit{r.q, {}, "", static_cast<long>(r.iterations.size()), trees.num_nodes(), "iteration count"};
  std::ostringstream csv, lines;
  csv << fqi_iterations_table().header();
  for (const FqiIteration& it : r.iterations) csv << fqi_iterations_table().row(it);
  fit.files["iterations.csv"] = csv.str();
  const nlohmann::json m = {{"format", "apibrm-fqi-model"}, {"format_version", kModelFormatVersion}, {result_fields().algorithm.name, "fqi_extra_trees"}, {"domain", domain.name()},
                            {"config", config.to_json()}, {result_docs().config_hash.name, config.hash()}, {result_docs().seed.name, seed}, {"evaluation_point", 0},
                            {"trees_from", "transitions.csv"}, {"inputs", trees.inputs()}, {"trees", trees.num_trees()}, {fqi_nodes_doc().name, trees.num_nodes()},
                            {"k", settings.trees.k}, {"n_min", settings.trees.n_min}, {result_fields().iterations.name, settings.iterations}};
  fit.files["fqi_model.json"] = m.dump(1) + "\n";
  lines << "  extra trees: M = " << settings.trees.trees << ", K = " << (settings.trees.k == 0 ? domain.state_dim() + 1 : settings.trees.k)
        << ", n_min = " << settings.trees.n_min << " on (state, action); gamma = " << domain.discount() << "\n";
  lines << "  " << settings.iterations << " iterations; last max |Q_N - Q_(N-1)| on the data " << fmt(r.iterations.back().max_change)
        << "; " << trees.num_nodes() << " nodes\n";
  fit.lines = lines.str();
  return fit;
}

std::string learner_name(Algorithm a) {
  switch (a) {
    case Algorithm::lspi: return "LSPI (LSTD-Q)";
    case Algorithm::lsbrm: return "LSBRM (least-squares Bellman residual)";
    case Algorithm::fqi_extra_trees: return "fitted Q iteration, extremely randomised trees";
    case Algorithm::q_learning: return "Q-learning";
    case Algorithm::api_brm: break;
  }
  return "API-BRMe";
}

}  // namespace

RunOutput run_baseline_experiment(const Config& config) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Algorithm algorithm = algorithm_of(config);
  Setup setup = make_setup(config);
  const long seed = setup.seed;
  const Domain& domain = *setup.domain;
  const std::optional<TabularMdp> mdp = domain.tabular();
  ContinuousSettings cs;
  if (!mdp) cs = continuous_settings(config, domain);
  const OfflineData d = collect_offline_data(config, domain, seed);
  const auto t_data = std::chrono::steady_clock::now();
  const BaselineFit fit = algorithm == Algorithm::fqi_extra_trees ? fit_trees(config, domain, d.data, seed)
                                                                  : fit_linear(config, algorithm, domain, d.data, seed);
  const auto t_learn = std::chrono::steady_clock::now();

  RunOutput out{fit.files, "", {}};
  std::ostringstream summary;
  nlohmann::json results;
  summary << "apibrm run: " << config.string("experiment.name") << " — " << domain.name() << ", offline " << learner_name(algorithm)
          << ", seed " << seed << "\n";
  summary << "  data: " << describe(d) << "\n" << fit.lines;
  std::string headline;
  if (mdp) {
    finite_final_outputs(domain, *mdp, *fit.q, mdp->policy_iteration().q, out, results, summary);
  } else {
    const EvaluationResult ev =
        evaluate_policy(domain, GreedyPolicy(fit.q, domain.num_actions()), cs.eval, {static_cast<std::uint64_t>(seed), 0});
    const double data_time = static_cast<double>(d.data.size()) * domain.control_step();
    headline = continuous_final_outputs(domain, *fit.q, cs, ev, {data_time, seed, std::nan("")}, out, results, summary);
  }
  put(results, result_fields().algorithm, to_string(algorithm));
  put(results, result_fields().transitions, d.data.size());
  put(results, result_fields().iterations, fit.iterations);
  put(results, result_fields().stop, fit.stop);
  put(results, result_fields().model_size, fit.model_size);
  out.files["transitions.csv"] = transitions_csv(domain, d.data);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "  wall time " << fmt(std::round(wall * 1e4) / 1e4) << " s\n  result: ";
  if (mdp) summary << "policy " << results[result_fields().learned_policy.name].get<std::string>() << ", loss " << fmt(results[result_fields().loss.name].get<double>()) << "\n";
  else summary << headline << "\n";
  add_manifest(out, config, seed, results,
               {{timing_fields().wall_s.name, wall},
                {timing_fields().sampling_s.name, std::chrono::duration<double>(t_data - wall0).count()},
                {timing_fields().learning_s.name, std::chrono::duration<double>(t_learn - t_data).count()}});
  out.summary = summary.str();
  return out;
}

}  // namespace apibrm::experiments
