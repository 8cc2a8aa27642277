#include "theory_checks/bounds.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/concentrability.h"

namespace apibrm::theory {

BoundCheck check_api_bound(const TabularMdp& mdp, const std::vector<Matrix>& q, const std::vector<TabularPolicy>& pis,
                           const Vector& rho, const Vector& nu, double r_max, int r_grid) {
  const int K = static_cast<int>(q.size());
  if (K < 1 || pis.size() != q.size()) throw InputError("check_api_bound: needs K >= 1 iterates and one policy per iterate");
  require(r_grid >= 2, "r_grid", r_grid, ">= 2");
  require(r_max > 0, "r_max", r_max, "> 0");
  const Index n = mdp.num_states();
  const int na = mdp.num_actions();
  const double gamma = mdp.gamma();
  // ν as an N × |A| matrix for the residual norms.
  Matrix nu_mat(n, na);
  for (Index s = 0; s < n; ++s)
    for (int a = 0; a < na; ++a) nu_mat(s, a) = nu(s * na + a);
  BoundCheck out;
  out.K = K;
  for (int k = 0; k < K; ++k) out.residual_l2.push_back(bellman_residual(mdp, q[static_cast<size_t>(k)], pis[static_cast<size_t>(k)], nu_mat).l2);
  const auto pi_opt = mdp.policy_iteration();
  const Matrix q_star = pi_opt.q;
  const Matrix q_K = mdp.evaluate(TabularMdp::greedy(q.back()));
  for (Index s = 0; s < n; ++s)
    for (int a = 0; a < na; ++a) out.loss += rho(s * na + a) * std::abs(q_star(s, a) - q_K(s, a));
  const TabularPolicy pi_star = TabularMdp::to_stochastic(pi_opt.policy, na);
  std::vector<double> rs;
  for (int i = 0; i < r_grid; ++i) rs.push_back(static_cast<double>(i) / (r_grid - 1));
  for (ConcentrabilityForm form : {ConcentrabilityForm::fms2010, ConcentrabilityForm::thesis}) {
    std::vector<double> cpi;
    for (const CpiResult& c : concentrability_cpi(mdp, rho, nu, pi_star, K, rs, form)) cpi.push_back(c.value);
    (form == ConcentrabilityForm::fms2010 ? out.fms : out.thesis) = best_bound_side(form, gamma, out.residual_l2, rs, cpi, r_max);
  }
  return out;
}

BoundSide best_bound_side(ConcentrabilityForm form, double gamma, const std::vector<double>& residual_l2, const std::vector<double>& rs,
                          const std::vector<double>& cpi, double r_max) {
  const int K = static_cast<int>(residual_l2.size());
  const double lead = 2 * gamma / ((1 - gamma) * (1 - gamma)), horizon = std::pow(gamma, K - 1) * r_max;
  BoundSide best;
  best.rhs = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < rs.size(); ++i) {
    double e = 0.0;
    for (int k = 0; k < K; ++k) {
      const double w = std::pow(error_propagation_weight(gamma, K, k), 2 * rs[i]), eps = residual_l2[static_cast<size_t>(k)];
      e += form == ConcentrabilityForm::fms2010 ? w * eps * eps : w * eps;
    }
    const double e_term = form == ConcentrabilityForm::fms2010 ? std::sqrt(e) : e;
    const double rhs = lead * (std::sqrt(cpi[i]) * e_term + horizon);
    if (rhs < best.rhs) best = {rhs, rs[i], cpi[i], e_term, horizon};
  }
  return best;
}

}  // namespace apibrm::theory
