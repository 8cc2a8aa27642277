#include "theory_checks/concentrability_histogram.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/rl/sampling.h"
#include "theory_checks/statistics.h"

namespace apibrm::theory {

CellHistogram::CellHistogram(const StateActionSample& nu, int bins) : bins_(bins) {
  require(bins >= 1, "bins", bins, ">= 1");
  if (nu.features.rows() == 0) throw InputError("histogram_concentrability: the nu sample is empty");
  if (static_cast<size_t>(nu.features.rows()) != nu.actions.size()) throw InputError("histogram_concentrability: one action per point is needed");
  if (!nu.features.allFinite()) throw InputError("histogram_concentrability: a feature is NaN or infinite");
  lo_ = nu.features.colwise().minCoeff().transpose();
  hi_ = nu.features.colwise().maxCoeff().transpose();
  for (Index t = 0; t < nu.features.rows(); ++t) counts_[key(nu.features.row(t).transpose(), nu.actions[static_cast<size_t>(t)])] += 1;
  total_ = static_cast<double>(nu.features.rows()) / nu.mass;
}

// One interval index per feature coordinate and the action, as a string key.
std::string CellHistogram::key(const Eigen::Ref<const Vector>& phi, Action a) const {
  std::string key;
  key.reserve(static_cast<size_t>(phi.size() + 1) * sizeof(int));
  auto put = [&key](int v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (Index i = 0; i < phi.size(); ++i) {
    if (phi(i) < lo_(i) || phi(i) > hi_(i)) return {};
    const double width = hi_(i) - lo_(i);
    const int j = width > 0 ? std::min(bins_ - 1, static_cast<int>(std::floor((phi(i) - lo_(i)) / width * bins_))) : 0;
    put(j);
  }
  put(a);
  return key;
}

HistogramConcentrability histogram_concentrability(const StateActionSample& mu, const CellHistogram& nu) {
  if (mu.features.cols() != nu.dim()) throw InputError("histogram_concentrability: mu and nu have different feature dimensions");
  if (static_cast<size_t>(mu.features.rows()) != mu.actions.size()) throw InputError("histogram_concentrability: one action per point is needed");
  if (!mu.features.allFinite()) throw InputError("histogram_concentrability: a feature is NaN or infinite");
  std::unordered_map<std::string, double> mu_count;
  double outside = 0;
  for (Index t = 0; t < mu.features.rows(); ++t) {
    const std::string key = nu.key(mu.features.row(t).transpose(), mu.actions[static_cast<size_t>(t)]);
    if (key.empty()) outside += 1;
    else mu_count[key] += 1;
  }
  HistogramConcentrability out;
  out.bins = nu.bins();
  out.cells = static_cast<long>(nu.counts().size());
  const double N = static_cast<double>(mu.features.rows());
  if (N < 2) {
    out.c = std::nan("");
    out.uncovered_mass = mu.mass;
    return out;
  }
  double c2 = 0, uncovered = outside;
  for (const auto& [key, n_mu] : mu_count) {
    const auto it = nu.counts().find(key);
    if (it == nu.counts().end()) {
      uncovered += n_mu;
      continue;
    }
    const double mu2 = mu.mass * mu.mass * n_mu * (n_mu - 1) / (N * (N - 1));
    c2 += mu2 / (it->second / nu.total());
  }
  out.c = std::sqrt(c2);
  out.uncovered_mass = mu.mass * uncovered / N;
  return out;
}

HistogramConcentrability histogram_concentrability(const StateActionSample& mu, const StateActionSample& nu, int bins) {
  return histogram_concentrability(mu, CellHistogram(nu, bins));
}

namespace {

// The cell index of every point of a sample on the cells of `cells` (−1: outside or without a ν point).
std::vector<long> cell_index(const StateActionSample& x, const CellHistogram& cells, std::unordered_map<std::string, long>& ids) {
  std::vector<long> out(static_cast<size_t>(x.features.rows()), -1);
  for (Index t = 0; t < x.features.rows(); ++t) {
    const std::string key = cells.key(x.features.row(t).transpose(), x.actions[static_cast<size_t>(t)]);
    if (key.empty() || cells.counts().count(key) == 0) continue;
    out[static_cast<size_t>(t)] = ids.emplace(key, static_cast<long>(ids.size())).first->second;
  }
  return out;
}

// ĉ from per-cell counts of μ and ν (the estimator of histogram_concentrability, μ(A)² estimated
// without bias), or with `plug_in` the c of the empirical law itself (μ(A)² = (mass N_j/N)²).
double c_of_counts(const std::vector<double>& mu, const std::vector<double>& nu, double N, double mass, double nu_total, bool plug_in = false) {
  double c2 = 0;
  for (size_t j = 0; j < mu.size(); ++j) {
    if (!(nu[j] > 0)) continue;
    if (plug_in) c2 += std::pow(mass * mu[j] / N, 2) / (nu[j] / nu_total);
    else if (mu[j] > 1) c2 += mass * mass * mu[j] * (mu[j] - 1) / (N * (N - 1)) / (nu[j] / nu_total);
  }
  return std::sqrt(c2);
}

}  // namespace

std::array<double, 2> histogram_concentrability_interval(const StateActionSample& mu, const StateActionSample& nu, const CellHistogram& cells,
                                                         long nu_block, int replicates, std::uint64_t seed, double level,
                                                         ConcentrabilityInterval kind) {
  require(nu_block >= 1, "nu_block", static_cast<double>(nu_block), ">= 1");
  require(level > 0 && level < 1, "level", level, "in (0, 1)");
  const long N = static_cast<long>(mu.features.rows()), M = static_cast<long>(nu.features.rows());
  if (replicates <= 0 || N < 2) return {std::nan(""), std::nan("")};
  std::unordered_map<std::string, long> ids;
  const std::vector<long> nu_cell = cell_index(nu, cells, ids), mu_cell = cell_index(mu, cells, ids);
  const long blocks = (M + nu_block - 1) / nu_block;
  Rng rng(seed);
  std::vector<double> cs;
  for (int b = 0; b < replicates; ++b) {
    std::vector<double> mu_n(ids.size(), 0.0), nu_n(ids.size(), 0.0);
    std::uniform_int_distribution<long> pick_mu(0, N - 1), pick_block(0, blocks - 1);
    for (long i = 0; i < N; ++i)
      if (const long j = mu_cell[static_cast<size_t>(pick_mu(rng))]; j >= 0) mu_n[static_cast<size_t>(j)] += 1;
    long drawn = 0;
    while (drawn < M) {
      const long start = pick_block(rng) * nu_block;
      for (long t = start; t < std::min(M, start + nu_block) && drawn < M; ++t, ++drawn)
        if (const long j = nu_cell[static_cast<size_t>(t)]; j >= 0) nu_n[static_cast<size_t>(j)] += 1;
    }
    cs.push_back(c_of_counts(mu_n, nu_n, static_cast<double>(N), mu.mass, static_cast<double>(M) / nu.mass));
  }
  const double q_lo = quantile(cs, 0.5 * (1 - level)), q_hi = quantile(cs, 0.5 + 0.5 * level);
  if (kind == ConcentrabilityInterval::percentile) return {q_lo, q_hi};
  // The basic interval: ĉ − c has the law of ĉ* − c_world, c_world the c of the resampled law
  // (μ̂(A_j) = mass · N_j/N, ν̂(A_j) its frequency).
  std::vector<double> mu_all(ids.size(), 0.0), nu_all(ids.size(), 0.0);
  for (long j : mu_cell)
    if (j >= 0) mu_all[static_cast<size_t>(j)] += 1;
  for (long j : nu_cell)
    if (j >= 0) nu_all[static_cast<size_t>(j)] += 1;
  const double share = static_cast<double>(M) / nu.mass;
  const double c = c_of_counts(mu_all, nu_all, static_cast<double>(N), mu.mass, share),
               world = c_of_counts(mu_all, nu_all, static_cast<double>(N), mu.mass, share, true);
  return {std::max(0.0, c - (q_hi - world)), std::max(0.0, c - (q_lo - world))};
}

StateActionSample uniform_transition_sample(const Domain& domain, long n, int steps, Rng& rng) {
  StateActionSample nu;
  const Dataset d = collect_transitions(domain, UniformPolicy(domain.num_actions()), n, steps, rng);
  nu.features.resize(static_cast<Index>(d.size()), domain.feature_dim());
  for (size_t t = 0; t < d.size(); ++t) {
    nu.features.row(static_cast<Index>(t)) = domain.features(d[t].state).transpose();
    nu.actions.push_back(d[t].action);
  }
  return nu;
}

std::vector<StateActionSample> propagate_distribution(const Domain& domain, const Policy& pi, int m_max, long trajectories, Rng& rng) {
  require(m_max >= 0, "m_max", m_max, ">= 0");
  require(trajectories >= 2, "trajectories", static_cast<double>(trajectories), ">= 2");
  std::vector<std::vector<Vector>> feats(static_cast<size_t>(m_max + 1));
  std::vector<StateActionSample> out(static_cast<size_t>(m_max + 1));
  for (long k = 0; k < trajectories; ++k) {
    State s = domain.initial_state(rng);
    for (int m = 0; m <= m_max; ++m) {
      const Action a = pi.sample(domain.acting_state(s), rng);
      feats[static_cast<size_t>(m)].push_back(domain.features(s));
      out[static_cast<size_t>(m)].actions.push_back(a);
      if (m == m_max) break;
      StepResult r = domain.step(s, a, rng);
      if (r.terminal) break;
      s = std::move(r.next_state);
    }
  }
  for (int m = 0; m <= m_max; ++m) {
    StateActionSample& smp = out[static_cast<size_t>(m)];
    const auto& f = feats[static_cast<size_t>(m)];
    smp.features.resize(static_cast<Index>(f.size()), domain.feature_dim());
    for (size_t t = 0; t < f.size(); ++t) smp.features.row(static_cast<Index>(t)) = f[t].transpose();
    smp.mass = static_cast<double>(f.size()) / static_cast<double>(trajectories);
  }
  return out;
}

}  // namespace apibrm::theory
