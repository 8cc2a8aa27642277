#include "theory_checks/circle_bound.h"

#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace apibrm::theory {

namespace {

constexpr double kTail = 1e-10;

// A state-action measure (N × |A| weights) one step on: Σ_a push_a μ(·, a), split by π(a′|x′).
Matrix step(const CircleGrid& grid, const Matrix& mu, const Matrix& pi) {
  Vector w = Vector::Zero(mu.rows());
  for (Index a = 0; a < mu.cols(); ++a) w += grid.push(static_cast<Action>(a), mu.col(a));
  return pi.array().colwise() * w.array();
}

double ratio_norm(const Matrix& mu, const Matrix& nu) {
  double s = 0.0;
  for (Index i = 0; i < mu.size(); ++i)
    if (std::abs(mu(i)) > 1e-300) s += mu(i) * mu(i) / nu(i);
  return std::sqrt(s);
}

// ρ and ν as N × |A| weights (uniform actions).
Matrix pairs(const Vector& states, int na) { return (states / static_cast<double>(na)).replicate(1, na); }

// The number M of series terms kept: c ≤ (max 1/ν)^{1/2} bounds every term, so the remainder beyond M
// is below kTail once 2 γ^M c_max / (1 − γ) < kTail.
int series_length(const Matrix& nu, double gamma) {
  const double c_max = std::sqrt(1.0 / nu.minCoeff());
  int M = 1;
  while (2 * std::pow(gamma, M) * c_max / (1 - gamma) > kTail && M < 100000) ++M;
  return M;
}

// Σ_{m<M} γ^m c(μ_m), μ_0 = mu (first = 0) or μ_0 = mu one step on under π (first = 1), μ_{m+1} = μ_m P^π.
double discounted_series(const CircleGrid& grid, Matrix mu, const Matrix& pi, const Matrix& nu, double gamma, int M, int first) {
  for (int i = 0; i < first; ++i) mu = step(grid, mu, pi);
  double s = 0.0, g = 1.0;
  for (int m = 0; m < M; ++m, g *= gamma) {
    s += g * ratio_norm(mu, nu);
    mu = step(grid, mu, pi);
  }
  return s;
}

// C_PI(K, r) at each r of rs for one form; pis = π_0..π_K (the run's), base[j] = ρ (P^{π*})^j.
std::vector<double> cpi_along_run(const CircleGrid& grid, const std::vector<Matrix>& pis, const Matrix& pi_star, const Matrix& rho,
                                  const Matrix& nu, double gamma, ConcentrabilityForm form, const std::vector<double>& rs) {
  const int K = static_cast<int>(pis.size()) - 1, M = series_length(nu, gamma);
  std::vector<Matrix> base{rho};
  for (int j = 1; j <= K; ++j) base.push_back(step(grid, base.back(), pi_star));
  std::vector<double> S(static_cast<size_t>(K));  // S_k = Σ_m γ^m [c(K−k−1, m+1; π_{k+1}) + c(K−k, m; π_k)]
  parallel_for(K, [&](long k) {
    const bool thesis = form == ConcentrabilityForm::thesis;
    const Matrix& next = thesis ? pi_star : pis[static_cast<size_t>(k) + 1];
    const Matrix& here = thesis ? pi_star : pis[static_cast<size_t>(k)];
    S[static_cast<size_t>(k)] = discounted_series(grid, base[static_cast<size_t>(K - k - 1)], next, nu, gamma, M, 1) +
                                discounted_series(grid, base[static_cast<size_t>(K - k)], here, nu, gamma, M, 0);
  });
  std::vector<double> out;
  for (double r : rs) {
    double c = 0.0;
    for (int k = 0; k < K; ++k) c += std::pow(error_propagation_weight(gamma, K, k), 2 * (1 - r)) * S[static_cast<size_t>(k)] * S[static_cast<size_t>(k)];
    out.push_back(std::pow((1 - gamma) / 2, 2) * c);
  }
  return out;
}

void check_laws(const CircleGrid& grid, const CircleLaws& laws) {
  for (const Vector* w : {&laws.rho, &laws.nu})
    if (w->size() != grid.points() || !w->allFinite() || w->minCoeff() < 0 || std::abs(w->sum() - 1.0) > 1e-9)
      throw InputError("circle bound: rho and nu must be weights on the grid's points (non-negative, summing to 1)");
  if (laws.nu.minCoeff() <= 0) throw InputError("circle bound: nu has no mass at a grid point (C_PI is infinite)");
}

}  // namespace

CircleIterates circle_iterates(const CircleGrid& grid, const ApiBrmResult& result, int num_actions) {
  CircleIterates out;
  Matrix previous = Matrix::Zero(grid.points(), num_actions);
  for (const PolicyIterationRecord& rec : result.iterations) {
    out.pi.push_back(greedy_on_grid(previous));
    Matrix q(grid.points(), num_actions);
    parallel_for(grid.points(), [&](long i) { q.row(i) = rec.q->values(State::Constant(1, grid.x(static_cast<int>(i)))).transpose(); });
    out.q.push_back(q);
    previous = std::move(q);
  }
  return out;
}

double circle_c1(const CircleGrid& grid, const CircleLaws& laws, const Matrix& pi_star, const Matrix& pi, int m1, int m2) {
  check_laws(grid, laws);
  const int na = static_cast<int>(pi.cols());
  Matrix mu = pairs(laws.rho, na);
  for (int i = 0; i < m1; ++i) mu = step(grid, mu, pi_star);
  for (int i = 0; i < m2; ++i) mu = step(grid, mu, pi);
  return ratio_norm(mu, pairs(laws.nu, na));
}

BoundCheck check_circle_bound(const CircleGrid& grid, const std::vector<Matrix>& q, const std::vector<Matrix>& pis,
                              const CircleLaws& laws, const Matrix& q_star, double r_max, int r_grid) {
  const int K = static_cast<int>(q.size());
  if (K < 1 || pis.size() != q.size()) throw InputError("check_circle_bound: needs K >= 1 iterates and one policy per iterate");
  require(r_grid >= 2, "r_grid", r_grid, ">= 2");
  require(r_max > 0, "r_max", r_max, "> 0");
  check_laws(grid, laws);
  const int na = static_cast<int>(q_star.cols());
  const double gamma = grid.discount();
  const Matrix rho = pairs(laws.rho, na), nu = pairs(laws.nu, na);
  BoundCheck out;
  out.K = K;
  for (int k = 0; k < K; ++k) {
    const Matrix& qk = q[static_cast<size_t>(k)];
    const Vector v = pis[static_cast<size_t>(k)].cwiseProduct(qk).rowwise().sum();
    Matrix eps(qk.rows(), na);
    for (int a = 0; a < na; ++a) eps.col(a) = qk.col(a) - grid.reward().col(a) - gamma * grid.apply(a, v);
    out.residual_l2.push_back(std::sqrt(nu.cwiseProduct(eps.cwiseAbs2()).sum()));
  }
  std::vector<Matrix> run = pis;
  run.push_back(greedy_on_grid(q.back()));  // π_K
  out.loss = grid.loss(q_star, laws.rho, run.back());
  const Matrix pi_star = greedy_on_grid(q_star);
  std::vector<double> rs;
  for (int i = 0; i < r_grid; ++i) rs.push_back(static_cast<double>(i) / (r_grid - 1));
  for (ConcentrabilityForm form : {ConcentrabilityForm::fms2010, ConcentrabilityForm::thesis}) {
    const std::vector<double> cpi = cpi_along_run(grid, run, pi_star, rho, nu, gamma, form, rs);
    (form == ConcentrabilityForm::fms2010 ? out.fms : out.thesis) = best_bound_side(form, gamma, out.residual_l2, rs, cpi, r_max);
  }
  return out;
}

}  // namespace apibrm::theory
