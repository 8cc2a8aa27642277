#include "theory_checks/bellman_residual.h"

#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>

#include "core/error.h"

namespace apibrm::theory {

ResidualNorms bellman_residual(const TabularMdp& mdp, const Matrix& q, const TabularPolicy& pi, const Matrix& nu) {
  const Matrix br = q - mdp.bellman(q, pi);
  Matrix w = nu.size() == 0 ? Matrix::Constant(q.rows(), q.cols(), 1.0 / static_cast<double>(q.size())) : nu;
  if (w.rows() != q.rows() || w.cols() != q.cols()) throw std::invalid_argument("bellman_residual: nu must be N x |A|");
  w /= w.sum();
  ResidualNorms out;
  out.sup = br.cwiseAbs().maxCoeff();
  out.l1 = (w.array() * br.array().abs()).sum();
  out.l2 = std::sqrt((w.array() * br.array().square()).sum());
  return out;
}

ResidualEstimate estimate_bellman_residual(const Domain& domain, const QFunction& q, const Policy& pi,
                                           const std::vector<std::pair<State, Action>>& points, int draws, Rng& rng,
                                           double level) {
  if (points.empty()) throw InputError("estimate_bellman_residual: no points");
  require(draws >= 2, "draws", draws, ">= 2 (two independent next states per point)");
  require(level > 0 && level < 1, "level", level, "in (0, 1)");
  const double gamma = domain.discount();
  const double m = static_cast<double>(draws);
  const auto n = static_cast<double>(points.size());
  double s_l1 = 0, s_u = 0, s_u_sq = 0, s_naive = 0;
  ResidualEstimate out;
  for (const auto& [s, a] : points) {
    const double qsa = q.values(s)(a);
    double sum = 0, sum_sq = 0;
    for (int k = 0; k < draws; ++k) {
      const StepResult r = domain.step(s, a, rng);
      double target = r.reward;
      if (!r.terminal) target += gamma * pi.distribution(r.next_state).dot(q.values(r.next_state));
      const double d = qsa - target;
      sum += d;
      sum_sq += d * d;
    }
    const double mean_abs = std::abs(sum / m);
    const double u = (sum * sum - sum_sq) / (m * (m - 1));
    s_l1 += mean_abs;
    s_u += u;
    s_u_sq += u * u;
    s_naive += sum_sq / m;
    out.sup = std::max(out.sup, mean_abs);
  }
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * level);
  auto half = [&](double sum1, double sum2) {
    if (points.size() < 2) return std::nan("");
    const double var = std::max(0.0, (sum2 - sum1 * sum1 / n) / (n - 1));
    return z * std::sqrt(var / n);
  };
  out.points = static_cast<long>(points.size());
  out.draws = draws;
  out.l1 = s_l1 / n;
  out.l2_squared = s_u / n;
  out.l2_squared_half = half(s_u, s_u_sq);
  out.l2 = std::sqrt(std::max(0.0, out.l2_squared));
  out.naive_l2_squared = s_naive / n;
  return out;
}

}  // namespace apibrm::theory
