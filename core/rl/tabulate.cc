#include "core/rl/tabulate.h"

namespace apibrm {

Matrix tabulate(const QFunction& q, const Domain& domain, Index num_states) {
  Matrix out(num_states, domain.num_actions());
  for (Index i = 0; i < num_states; ++i) out.row(i) = q.values(domain.state_of_index(i)).transpose();
  return out;
}

std::string policy_string(const DeterministicPolicy& pi, const std::vector<std::string>& names) {
  std::string s;
  for (Action a : pi) s += names[static_cast<size_t>(a)];
  return s;
}

GreedyQuality greedy_quality(const QFunction& q, const Domain& domain, const TabularMdp& mdp, const Vector& v_star) {
  GreedyQuality g;
  g.policy = TabularMdp::greedy(tabulate(q, domain, mdp.num_states()));
  const Vector v = TabularMdp::state_values(mdp.evaluate(g.policy), TabularMdp::to_stochastic(g.policy, mdp.num_actions()));
  g.loss = (v_star - v).maxCoeff();
  g.score = v.mean();
  return g;
}

}  // namespace apibrm
