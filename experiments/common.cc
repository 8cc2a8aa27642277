#include "experiments/common.h"

#include <cstdio>

#include "core/domains/registry.h"
#include "core/error.h"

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

}  // namespace apibrm::experiments
