#include "theory_checks/concentrability.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace apibrm::theory {

namespace {
void check_distribution(const Vector& d, Index size, const char* name) {
  if (d.size() != size) throw InputError(std::string(name) + ": needs one entry per state-action pair (" + std::to_string(size) + ")");
  if (!d.allFinite() || d.minCoeff() < 0 || std::abs(d.sum() - 1.0) > 1e-9)
    throw InputError(std::string(name) + ": must be a probability distribution (non-negative, summing to 1)");
}

double ratio_norm(const Vector& mu, const Vector& nu) {
  double s = 0.0;
  for (Index i = 0; i < mu.size(); ++i) {
    if (mu(i) <= 1e-300) continue;
    if (nu(i) <= 0) return std::numeric_limits<double>::infinity();
    s += mu(i) * mu(i) / nu(i);
  }
  return std::sqrt(s);
}

// All deterministic policies, as action vectors (mixed radix over the states).
std::vector<DeterministicPolicy> all_policies(Index n, int na) {
  const double count = std::pow(static_cast<double>(na), static_cast<double>(n));
  if (count > 1e5) throw ConfigError("concentrability: " + std::to_string(na) + "^" + std::to_string(n) + " deterministic policies are too many to enumerate (at most 1e5)");
  std::vector<DeterministicPolicy> out;
  DeterministicPolicy pi(static_cast<size_t>(n), 0);
  for (long k = 0; k < static_cast<long>(count); ++k) {
    long c = k;
    for (Index s = 0; s < n; ++s) {
      pi[static_cast<size_t>(s)] = static_cast<Action>(c % na);
      c /= na;
    }
    out.push_back(pi);
  }
  return out;
}
}  // namespace

Matrix state_action_kernel(const TabularMdp& mdp, const TabularPolicy& pi) {
  const Index n = mdp.num_states();
  const int na = mdp.num_actions();
  if (pi.rows() != n || pi.cols() != na) throw InputError("state_action_kernel: pi must be N x |A|");
  Matrix M = Matrix::Zero(n * na, n * na);
  for (Index s = 0; s < n; ++s)
    for (int a = 0; a < na; ++a)
      for (Index t = 0; t < n; ++t) {
        const double p = mdp.transition(a)(s, t);
        if (p == 0) continue;
        for (int b = 0; b < na; ++b) M(s * na + a, t * na + b) = p * pi(t, b);
      }
  return M;
}

double concentrability_c1(const TabularMdp& mdp, const Vector& rho, const Vector& nu, const TabularPolicy& pi_star,
                          const TabularPolicy& pi, int m1, int m2, ConcentrabilityForm form) {
  const Index size = mdp.num_states() * mdp.num_actions();
  check_distribution(rho, size, "rho");
  check_distribution(nu, size, "nu");
  require(m1 >= 0 && m2 >= 0, "m1, m2", std::min(m1, m2), ">= 0");
  const Matrix Ms = state_action_kernel(mdp, pi_star);
  const Matrix Mp = form == ConcentrabilityForm::thesis ? Ms : state_action_kernel(mdp, pi);
  Eigen::RowVectorXd mu = rho.transpose();
  for (int i = 0; i < m1; ++i) mu = mu * Ms;
  for (int i = 0; i < m2; ++i) mu = mu * Mp;
  return ratio_norm(mu.transpose(), nu);
}

double error_propagation_weight(double gamma, int K, int k) {
  return (1 - gamma) * std::pow(gamma, K - k - 1) / (1 - std::pow(gamma, K + 1));
}

CpiResult concentrability_cpi(const TabularMdp& mdp, const Vector& rho, const Vector& nu, const TabularPolicy& pi_star,
                              int K, double r, ConcentrabilityForm form, double tail) {
  return concentrability_cpi(mdp, rho, nu, pi_star, K, std::vector<double>{r}, form, tail).front();
}

namespace {
// The number M of series terms m = 0..M−1 kept: the terms are ≤ c_max = (max 1/ν)^{1/2} when finite,
// so the tail beyond M is below `tail` once 2 γ^M c_max / (1 − γ) < tail.
int series_length(const Vector& nu, double gamma, double tail) {
  const double c_max = std::sqrt(1.0 / nu.minCoeff());
  if (!std::isfinite(c_max)) return static_cast<int>(std::ceil(std::log(tail * (1 - gamma)) / std::log(gamma))) + 1;
  int M = 1;
  while (2 * std::pow(gamma, M) * c_max / (1 - gamma) > tail && M < 100000) ++M;
  return M;
}

// The discounted series of Theorem 4.3's c_PI for each candidate policy π_p and iteration k:
// A[p][k] = Σ_{m<M} γ^m c(K−k−1, m+1; π_p), B[p][k] = Σ_{m<M} γ^m c(K−k, m; π_p), where
// c(j, m; π) = ‖ρ (P^{π*})^j (P^π)^m / ν‖ (ratio_norm).
struct CpiSeries {
  std::vector<std::vector<double>> A, B;
};

CpiSeries cpi_series(const TabularMdp& mdp, const Vector& rho, const Vector& nu, const Matrix& Ms,
                     const std::vector<DeterministicPolicy>& policies, int K, int M, ConcentrabilityForm form) {
  const double gamma = mdp.gamma();
  const auto k_size = static_cast<size_t>(K);
  CpiSeries out{std::vector<std::vector<double>>(policies.size(), std::vector<double>(k_size, 0.0)), {}};
  out.B = out.A;
  std::vector<Eigen::RowVectorXd> base{rho.transpose()};  // base[j] = ρ (P^{π*})^j, j = 0..K
  for (int j = 1; j <= K; ++j) base.push_back(base.back() * Ms);
  for (size_t p = 0; p < policies.size(); ++p) {
    const Matrix Mp = form == ConcentrabilityForm::thesis
                          ? Ms
                          : state_action_kernel(mdp, TabularMdp::to_stochastic(policies[p], mdp.num_actions()));
    for (int j = 0; j <= K; ++j) {
      Eigen::RowVectorXd mu = base[static_cast<size_t>(j)];
      std::vector<double> c(static_cast<size_t>(M) + 1);  // c[m] = c(j, m; π_p), m = 0..M
      for (auto& cm : c) {
        cm = ratio_norm(mu.transpose(), nu);
        mu = mu * Mp;
      }
      double a = 0.0, b = 0.0, g = 1.0;
      for (int m = 0; m < M; ++m, g *= gamma) {
        a += g * c[static_cast<size_t>(m) + 1];
        b += g * c[static_cast<size_t>(m)];
      }
      if (j <= K - 1) out.A[p][static_cast<size_t>(K - 1 - j)] = a;  // k = K − j − 1
      if (j >= 1) out.B[p][static_cast<size_t>(K - j)] = b;          // k = K − j
    }
  }
  return out;
}

// The maximising policy sequence by dynamic programming over k = K−1..0:
// best[k](p) = max_q [ w_k (A[q][k] + B[p][k])² + best[k+1](q) ], best[K] = 0, with
// w_k = a_k^{2(1−r)}; π'_k = p, π'_{k+1} = q. c_PI = ((1 − γ)/2)² max_p best[0](p).
void maximise_sequence(const CpiSeries& s, const std::vector<DeterministicPolicy>& policies, double gamma, int K, double r,
                       CpiResult& res) {
  const size_t P = policies.size();
  std::vector<double> next(P, 0.0);
  std::vector<std::vector<size_t>> arg(static_cast<size_t>(K), std::vector<size_t>(P, 0));
  for (int k = K - 1; k >= 0; --k) {
    const auto kk = static_cast<size_t>(k);
    const double w = std::pow(error_propagation_weight(gamma, K, k), 2 * (1 - r));
    std::vector<double> cur(P, -1.0);
    for (size_t p = 0; p < P; ++p)
      for (size_t q = 0; q < P; ++q) {
        const double v = w * std::pow(s.A[q][kk] + s.B[p][kk], 2) + next[q];
        if (v > cur[p]) {
          cur[p] = v;
          arg[kk][p] = q;
        }
      }
    next = std::move(cur);
  }
  size_t p = 0;
  for (size_t q = 1; q < P; ++q)
    if (next[q] > next[p]) p = q;
  res.value = std::pow((1 - gamma) / 2, 2) * next[p];
  res.maximiser.push_back(policies[p]);
  for (int k = 0; k < K; ++k) {
    p = arg[static_cast<size_t>(k)][p];
    res.maximiser.push_back(policies[p]);
  }
}
}  // namespace

std::vector<CpiResult> concentrability_cpi(const TabularMdp& mdp, const Vector& rho, const Vector& nu,
                                           const TabularPolicy& pi_star, int K, const std::vector<double>& rs,
                                           ConcentrabilityForm form, double tail) {
  const Index n = mdp.num_states(), size = n * mdp.num_actions();
  check_distribution(rho, size, "rho");
  check_distribution(nu, size, "nu");
  require(K >= 1, "K", K, ">= 1");
  for (double r : rs) require(r >= 0 && r <= 1, "r", r, "in [0, 1]");
  const int M = series_length(nu, mdp.gamma(), tail);
  const std::vector<DeterministicPolicy> policies =
      form == ConcentrabilityForm::thesis ? std::vector<DeterministicPolicy>{DeterministicPolicy(static_cast<size_t>(n), 0)}
                                          : all_policies(n, mdp.num_actions());
  const CpiSeries series = cpi_series(mdp, rho, nu, state_action_kernel(mdp, pi_star), policies, K, M, form);
  std::vector<CpiResult> results;
  for (double r : rs) {
    CpiResult res;
    res.series_terms = M;
    maximise_sequence(series, policies, mdp.gamma(), K, r, res);
    results.push_back(std::move(res));
  }
  return results;
}

}  // namespace apibrm::theory
