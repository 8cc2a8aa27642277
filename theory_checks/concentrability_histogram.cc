#include "theory_checks/concentrability_histogram.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.h"

namespace apibrm::theory {

namespace {

// The cell of a point: one interval index per feature coordinate and the action, as a string key.
// Points outside the box get an empty key.
std::string cell_key(const Eigen::Ref<const Vector>& phi, Action a, const Vector& lo, const Vector& hi, int bins) {
  std::string key;
  key.reserve(static_cast<size_t>(phi.size() + 1) * sizeof(int));
  auto put = [&key](int v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (Index i = 0; i < phi.size(); ++i) {
    if (phi(i) < lo(i) || phi(i) > hi(i)) return {};
    const double width = hi(i) - lo(i);
    const int j = width > 0 ? std::min(bins - 1, static_cast<int>(std::floor((phi(i) - lo(i)) / width * bins))) : 0;
    put(j);
  }
  put(a);
  return key;
}

}  // namespace

HistogramConcentrability histogram_concentrability(const StateActionSample& mu, const StateActionSample& nu, int bins) {
  require(bins >= 1, "bins", bins, ">= 1");
  const Index d = nu.features.cols();
  if (nu.features.rows() == 0) throw InputError("histogram_concentrability: the nu sample is empty");
  if (mu.features.cols() != d) throw InputError("histogram_concentrability: mu and nu have different feature dimensions");
  if (static_cast<size_t>(mu.features.rows()) != mu.actions.size() || static_cast<size_t>(nu.features.rows()) != nu.actions.size())
    throw InputError("histogram_concentrability: one action per point is needed");
  if (!nu.features.allFinite() || !mu.features.allFinite()) throw InputError("histogram_concentrability: a feature is NaN or infinite");
  const Vector lo = nu.features.colwise().minCoeff().transpose(), hi = nu.features.colwise().maxCoeff().transpose();
  std::unordered_map<std::string, double> nu_count, mu_count;
  for (Index t = 0; t < nu.features.rows(); ++t) nu_count[cell_key(nu.features.row(t).transpose(), nu.actions[static_cast<size_t>(t)], lo, hi, bins)] += 1;
  double outside = 0;
  for (Index t = 0; t < mu.features.rows(); ++t) {
    const std::string key = cell_key(mu.features.row(t).transpose(), mu.actions[static_cast<size_t>(t)], lo, hi, bins);
    if (key.empty()) outside += 1;
    else mu_count[key] += 1;
  }
  HistogramConcentrability out;
  out.bins = bins;
  out.cells = static_cast<long>(nu_count.size());
  const double N = static_cast<double>(mu.features.rows()), M = static_cast<double>(nu.features.rows());
  if (N < 2) {
    out.c = std::nan("");
    out.uncovered_mass = mu.mass;
    return out;
  }
  double c2 = 0, uncovered = outside;
  for (const auto& [key, n_mu] : mu_count) {
    const auto it = nu_count.find(key);
    if (it == nu_count.end()) {
      uncovered += n_mu;
      continue;
    }
    const double mu2 = mu.mass * mu.mass * n_mu * (n_mu - 1) / (N * (N - 1));
    c2 += mu2 / (it->second / M);
  }
  out.c = std::sqrt(c2 / nu.mass);
  out.uncovered_mass = mu.mass * uncovered / N;
  return out;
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
