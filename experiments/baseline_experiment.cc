#include "experiments/baseline_experiment.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "config/baseline_options.h"
#include "config/evaluation_settings.h"
#include "config/setup.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "core/text.h"
#include "experiments/final_outputs.h"
#include "experiments/offline_data.h"
#include "experiments/transitions_csv.h"

namespace apibrm::experiments {

namespace {

// linear_model.json: the architecture and the weights, enough to rebuild Q = φᵀw.
std::string linear_model_json(const Config& config, Algorithm algorithm, const LinearQFunction& q, long seed) {
  nlohmann::json m;
  m["format"] = "apibrm-linear-model";
  m["algorithm"] = to_string(algorithm);
  m["domain"] = config.string("domain.name");
  m["config"] = config.to_json();
  m["config_hash"] = config.hash();
  m["seed"] = seed;
  const StateBasis& b = q.basis().state_basis();
  m["basis"] = b.describe();
  if (const auto* p = dynamic_cast<const PolynomialBasis*>(&b)) {
    m["polynomial"] = {{"variables", p->variables()}, {"degree", p->degree()}};
  } else if (const auto* g = dynamic_cast<const RbfGridBasis*>(&b)) {
    nlohmann::json centres = nlohmann::json::array();
    for (Index c = 0; c < g->centres().rows(); ++c) {
      std::vector<double> row;
      for (Index i = 0; i < g->centres().cols(); ++i) row.push_back(g->centres()(c, i));
      centres.push_back(row);
    }
    m["rbf_grid"] = {{"variables", g->variables()},
                     {"widths", std::vector<double>(g->widths().data(), g->widths().data() + g->widths().size())},
                     {"centres", centres}};
  }
  m["num_actions"] = q.basis().num_actions();
  m["weights"] = std::vector<double>(q.weights().data(), q.weights().data() + q.weights().size());
  return m.dump(1) + "\n";
}

std::string iterations_csv(const LspiResult& r) {
  std::ostringstream out;
  out << "iteration,weight_change,policy_changes\n";
  for (const LspiIteration& it : r.iterations) out << it.iteration << "," << fmt(it.weight_change) << "," << it.policy_changes << "\n";
  return out.str();
}

}  // namespace

RunOutput run_baseline_experiment(const Config& config) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Algorithm algorithm = algorithm_of(config);
  Setup setup = make_setup(config);
  const long seed = setup.seed;
  const Domain& domain = *setup.domain;
  const std::optional<TabularMdp> mdp = domain.tabular();
  const LspiSettings settings = lspi_settings(config, algorithm);
  const LinearBasis basis = linear_basis(config, domain);
  ContinuousSettings cs;
  if (!mdp) cs = continuous_settings(config, domain);
  const OfflineData d = collect_offline_data(config, domain, seed);
  const auto t_data = std::chrono::steady_clock::now();
  const LspiResult result = lspi(d.data, basis, domain.discount(), settings);
  const auto t_learn = std::chrono::steady_clock::now();

  RunOutput out;
  std::ostringstream summary;
  nlohmann::json results;
  const std::string name = algorithm == Algorithm::lspi ? "LSPI (LSTD-Q)" : "LSBRM (least-squares Bellman residual)";
  summary << "apibrm run: " << config.string("experiment.name") << " — " << domain.name() << ", offline " << name << ", seed " << seed << "\n";
  summary << "  data: " << describe(d) << "\n";
  summary << "  basis: " << basis.state_basis().describe() << ", " << basis.num_actions() << " actions (" << basis.size()
          << " weights); lambda = " << settings.lambda << ", gamma = " << domain.discount() << "\n";
  summary << "  " << result.iterations.size() << " policy iterations, stopped on: " << result.stop << " (last weight change "
          << fmt(result.iterations.back().weight_change) << ")\n";
  std::string headline;
  if (mdp) {
    finite_final_outputs(domain, *mdp, *result.q, mdp->policy_iteration().q, out, results, summary);
  } else {
    const EvaluationResult ev =
        evaluate_policy(domain, GreedyPolicy(result.q, domain.num_actions()), cs.eval, {static_cast<std::uint64_t>(seed), 0});
    const double data_time = static_cast<double>(d.data.size()) * domain.control_step();
    headline = continuous_final_outputs(domain, *result.q, cs, ev, {data_time, seed, std::nan("")}, out, results, summary);
  }
  results["algorithm"] = to_string(algorithm);
  results["transitions"] = d.data.size();
  results["policy_iterations"] = result.iterations.size();
  results["stop"] = result.stop;
  results["model_size"] = basis.size();
  out.files["iterations.csv"] = iterations_csv(result);
  out.files["transitions.csv"] = transitions_csv(domain, d.data);
  out.files["linear_model.json"] = linear_model_json(config, algorithm, *result.q, seed);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  summary << "  wall time " << fmt(std::round(wall * 1e4) / 1e4) << " s\n  result: ";
  if (mdp) summary << "policy " << results["learned_policy"].get<std::string>() << ", loss " << fmt(results["loss"].get<double>()) << "\n";
  else summary << headline << "\n";
  add_manifest(out, config, seed, results,
               {{"wall_s", wall},
                {"sampling_s", std::chrono::duration<double>(t_data - wall0).count()},
                {"learning_s", std::chrono::duration<double>(t_learn - t_data).count()}});
  out.summary = summary.str();
  return out;
}

}  // namespace apibrm::experiments
