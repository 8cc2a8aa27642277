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

std::vector<CpiResult> concentrability_cpi(const TabularMdp& mdp, const Vector& rho, const Vector& nu,
                                           const TabularPolicy& pi_star, int K, const std::vector<double>& rs,
                                           ConcentrabilityForm form, double tail) {
  const Index n = mdp.num_states(), size = n * mdp.num_actions();
  const int na = mdp.num_actions();
  check_distribution(rho, size, "rho");
  check_distribution(nu, size, "nu");
  require(K >= 1, "K", K, ">= 1");
  for (double r : rs) require(r >= 0 && r <= 1, "r", r, "in [0, 1]");
  const double gamma = mdp.gamma();
  CpiResult proto;
  // Terms of the series are ≤ c_max = (max 1/ν)^{1/2} when finite; keep m < M with γ^M c_max/(1−γ) < tail.
  const double c_max = std::sqrt(1.0 / nu.minCoeff());
  int M = 1;
  if (std::isfinite(c_max))
    while (2 * std::pow(gamma, M) * c_max / (1 - gamma) > tail && M < 100000) ++M;
  else
    M = static_cast<int>(std::ceil(std::log(tail * (1 - gamma)) / std::log(gamma))) + 1;
  proto.series_terms = M;
  const std::vector<DeterministicPolicy> policies =
      form == ConcentrabilityForm::thesis ? std::vector<DeterministicPolicy>{DeterministicPolicy(static_cast<size_t>(n), 0)}
                                          : all_policies(n, na);
  const Matrix Ms = state_action_kernel(mdp, pi_star);
  // base[j] = ρ (P^{π*})^j, j = 0..K.
  std::vector<Eigen::RowVectorXd> base{rho.transpose()};
  for (int j = 1; j <= K; ++j) base.push_back(base.back() * Ms);
  // A[p][k] = Σ_m γ^m c(K−k−1, m+1; π_p), B[p][k] = Σ_m γ^m c(K−k, m; π_p).
  const size_t P = policies.size();
  std::vector<std::vector<double>> A(P, std::vector<double>(static_cast<size_t>(K), 0.0)), B = A;
  for (size_t p = 0; p < P; ++p) {
    const Matrix Mp = form == ConcentrabilityForm::thesis ? Ms : state_action_kernel(mdp, TabularMdp::to_stochastic(policies[p], na));
    for (int j = 0; j <= K; ++j) {
      // S_j(m) = c(j, m; π_p) for m = 0..M.
      Eigen::RowVectorXd mu = base[static_cast<size_t>(j)];
      std::vector<double> c(static_cast<size_t>(M) + 1);
      for (int m = 0; m <= M; ++m) {
        c[static_cast<size_t>(m)] = ratio_norm(mu.transpose(), nu);
        mu = mu * Mp;
      }
      for (int k = 0; k < K; ++k) {
        double sum = 0.0, g = 1.0;
        if (j == K - k - 1)
          for (int m = 0; m < M; ++m, g *= gamma) sum += g * c[static_cast<size_t>(m) + 1];
        if (j == K - k) {
          double s2 = 0.0, g2 = 1.0;
          for (int m = 0; m < M; ++m, g2 *= gamma) s2 += g2 * c[static_cast<size_t>(m)];
          B[p][static_cast<size_t>(k)] = s2;
        }
        if (j == K - k - 1) A[p][static_cast<size_t>(k)] = sum;
      }
    }
  }
  // DP: best[k](p) = max_q [ w_k (A[q][k] + B[p][k])² + best[k+1](q) ], best[K] = 0; π'_k = p, π'_{k+1} = q.
  std::vector<CpiResult> results;
  for (double r : rs) {
    CpiResult res = proto;
    std::vector<double> next(P, 0.0);
    std::vector<std::vector<size_t>> arg(static_cast<size_t>(K), std::vector<size_t>(P, 0));
    for (int k = K - 1; k >= 0; --k) {
      const double w = std::pow(error_propagation_weight(gamma, K, k), 2 * (1 - r));
      std::vector<double> cur(P, -1.0);
      for (size_t p = 0; p < P; ++p)
        for (size_t q = 0; q < P; ++q) {
          const double v = w * std::pow(A[q][static_cast<size_t>(k)] + B[p][static_cast<size_t>(k)], 2) + next[q];
          if (v > cur[p]) {
            cur[p] = v;
            arg[static_cast<size_t>(k)][p] = q;
          }
        }
      next = std::move(cur);
    }
    size_t best = 0;
    for (size_t p = 1; p < P; ++p)
      if (next[p] > next[best]) best = p;
    res.value = std::pow((1 - gamma) / 2, 2) * next[best];
    size_t p = best;
    res.maximiser.push_back(policies[p]);
    for (int k = 0; k < K; ++k) {
      p = arg[static_cast<size_t>(k)][p];
      res.maximiser.push_back(policies[p]);
    }
    results.push_back(std::move(res));
  }
  return results;
}

}  // namespace apibrm::theory
