#include "theory_checks/concentrability_histogram.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.h"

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
