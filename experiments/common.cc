#include "experiments/common.h"

#include <cstdio>

#include "core/domains/registry.h"
#include "core/error.h"
#include "experiments/run_folder.h"

#ifndef APIBRM_VERSION
#define APIBRM_VERSION "unknown"
#endif

namespace apibrm::experiments {

Setup make_setup(const Config& config) {
  Setup s;
  s.seed = config.integer("experiment.seed");
  require(s.seed >= 0, "experiment.seed", static_cast<double>(s.seed), ">= 0");
  s.domain = make_domain(config.string("domain.name"), config.domain_params());
  s.map = std::make_unique<StateActionMap>(*s.domain, parse_action_encoding(config.string("kernel.action_encoding")));
  const std::vector<double>& weights = config.list("kernel.weights");
  s.kernel = std::make_unique<StateActionRbf>(
      weights.empty() ? StateActionRbf::isotropic(s.map->dim(), config.number("kernel.sigma"))
                      : StateActionRbf(Eigen::Map<const Vector>(weights.data(), static_cast<Index>(weights.size()))));
  if (s.kernel->dim() != s.map->dim())
    throw ConfigError("kernel.weights: has " + std::to_string(s.kernel->dim()) + " entries but z = (phi(s), psi(a)) has " +
                      std::to_string(s.map->dim()) + " components");
  return s;
}

Formulation formulation_of(const Config& config, bool finite) {
  const std::string form = config.string("api.formulation");
  if (form == "auto") return finite ? Formulation::merged_sa : Formulation::per_transition;
  return parse_formulation(form);
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string policy_string(const DeterministicPolicy& pi, const std::vector<std::string>& names) {
  std::string s;
  for (Action a : pi) s += names[static_cast<size_t>(a)];
  return s;
}

Matrix tabulate(const QFunction& q, const Domain& domain, Index num_states) {
  Matrix out(num_states, domain.num_actions());
  for (Index i = 0; i < num_states; ++i) out.row(i) = q.values(domain.state_of_index(i)).transpose();
  return out;
}

GreedyQuality greedy_quality(const QFunction& q, const Domain& domain, const TabularMdp& mdp, const Vector& v_star) {
  GreedyQuality g;
  g.policy = TabularMdp::greedy(tabulate(q, domain, mdp.num_states()));
  const Vector v = TabularMdp::state_values(mdp.evaluate(g.policy), TabularMdp::to_stochastic(g.policy, mdp.num_actions()));
  g.loss = (v_star - v).maxCoeff();
  g.score = v.mean();
  return g;
}

void add_manifest(RunOutput& out, const Config& config, long seed, const nlohmann::json& results,
                  const nlohmann::json& timings) {
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "run";
  manifest["config"] = config.to_json();
  manifest["seed"] = seed;
  manifest["compiler"] = std::string(__VERSION__);
  manifest["results"] = results;
  manifest["timings"] = timings;
  manifest["peak_memory_kb"] = peak_memory_kb();
  manifest["files"] = nlohmann::json::array();
  for (const auto& [name, content] : out.files) manifest["files"].push_back(name);
  out.files["manifest.json"] = manifest.dump(2) + "\n";
  out.results = results;
}

std::string q_values_csv(const Domain& domain, const Matrix& q_hat, const Matrix& q_pi_hat, const Matrix& q_star,
                         const DeterministicPolicy& pi_hat, const DeterministicPolicy& pi_star) {
  std::string out = "state,action,q_learned,q_exact_learned_policy,q_exact_optimal,greedy_learned,greedy_optimal\n";
  for (Index s = 0; s < q_hat.rows(); ++s)
    for (Index a = 0; a < q_hat.cols(); ++a)
      out += fmt(domain.state_of_index(s)(0)) + "," + std::to_string(a) + "," + fmt(q_hat(s, a)) + "," + fmt(q_pi_hat(s, a)) +
             "," + fmt(q_star(s, a)) + "," + std::to_string(pi_hat[static_cast<size_t>(s)]) + "," +
             std::to_string(pi_star[static_cast<size_t>(s)]) + "\n";
  return out;
}

}  // namespace apibrm::experiments
