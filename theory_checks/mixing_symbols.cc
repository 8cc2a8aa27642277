#include "theory_checks/mixing_symbols.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "core/names.h"
#include "theory_checks/mixing.h"

namespace apibrm::theory {

namespace {

constexpr NameTable<RealEstimator, 2> kRealEstimators{{{RealEstimator::extrapolated, "extrapolated"}, {RealEstimator::histogram, "histogram"}}};

// The column's values as indices 0..m−1 in increasing order.
std::vector<long> value_indices(const Eigen::Ref<const Matrix>& path, Index c, long& m) {
  const long n = static_cast<long>(path.rows());
  std::map<double, long> index;
  for (long t = 0; t < n; ++t) index.emplace(path(t, c), 0);
  long next = 0;
  for (auto& [value, i] : index) i = next++;
  m = next;
  std::vector<long> s(static_cast<size_t>(n));
  for (long t = 0; t < n; ++t) s[static_cast<size_t>(t)] = index.at(path(t, c));
  return s;
}

// The equal-frequency bin (0..k−1) of each row: inner edges at the empirical quantiles j/k.
std::vector<long> bin_indices(const Eigen::Ref<const Matrix>& path, Index c, int k) {
  const long n = static_cast<long>(path.rows());
  std::vector<double> sorted(static_cast<size_t>(n));
  for (long t = 0; t < n; ++t) sorted[static_cast<size_t>(t)] = path(t, c);
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> edges;
  for (int j = 1; j < k; ++j) edges.push_back(sorted[static_cast<size_t>(static_cast<double>(j) * static_cast<double>(n) / k)]);
  std::vector<long> s(static_cast<size_t>(n));
  for (long t = 0; t < n; ++t) s[static_cast<size_t>(t)] = std::upper_bound(edges.begin(), edges.end(), path(t, c)) - edges.begin();
  return s;
}

}  // namespace

RealEstimator parse_real_estimator(const std::string& s) { return parse_name(kRealEstimators, s, "--real-estimator"); }

std::string to_string(RealEstimator e) { return name_of(kRealEstimators, e); }

PathSymbols symbolise_path(const Eigen::Ref<const Matrix>& path, int memory, int bins, RealEstimator estimator, double order,
                           int finite_max_values) {
  const long n = static_cast<long>(path.rows());
  const Index D = path.cols();
  std::vector<bool> discrete(static_cast<size_t>(D));
  PathSymbols s;
  for (Index c = 0; c < D; ++c) {
    const std::set<double> values(path.col(c).data(), path.col(c).data() + n);
    discrete[static_cast<size_t>(c)] = static_cast<int>(values.size()) <= finite_max_values;
    if (!discrete[static_cast<size_t>(c)]) ++s.real_columns;
  }
  const bool extrapolate = estimator == RealEstimator::extrapolated && s.real_columns > 0;
  if (s.real_columns > 0)
    s.bins = bins > 0 ? bins : std::max(2, static_cast<int>(std::floor(std::pow(static_cast<double>(n), 1.0 / (2.0 * memory * s.real_columns + 2.0)))));
  s.step = extrapolate ? 1.0 / (std::pow(2.0, order) - 1.0) : 0.0;
  s.fine.assign(static_cast<size_t>(n), 0);
  s.coarse.assign(static_cast<size_t>(n), 0);
  long fine_radix = 1, coarse_radix = 1;
  for (Index c = 0; c < D; ++c) {
    long m = 0;
    std::vector<long> fine, coarse;
    if (discrete[static_cast<size_t>(c)]) {
      fine = coarse = value_indices(path, c, m);
      for (long t = 0; t < n; ++t) s.fine[static_cast<size_t>(t)] += fine[static_cast<size_t>(t)] * fine_radix;
      for (long t = 0; t < n; ++t) s.coarse[static_cast<size_t>(t)] += coarse[static_cast<size_t>(t)] * coarse_radix;
      fine_radix *= m;
      coarse_radix *= m;
      continue;
    }
    const int k_fine = extrapolate ? 2 * s.bins : s.bins;
    fine = bin_indices(path, c, k_fine);
    for (long t = 0; t < n; ++t) {
      s.fine[static_cast<size_t>(t)] += fine[static_cast<size_t>(t)] * fine_radix;
      s.coarse[static_cast<size_t>(t)] += (extrapolate ? fine[static_cast<size_t>(t)] / 2 : fine[static_cast<size_t>(t)]) * coarse_radix;
    }
    fine_radix *= k_fine;
    coarse_radix *= s.bins;
  }
  return s;
}

Vector extrapolate_beta(const Vector& fine, const Vector& coarse, double step) {
  if (step == 0.0) return fine;
  return (fine + step * (fine - coarse)).cwiseMax(0.0).cwiseMin(1.0);
}

Vector exact_beta_merged(const Matrix& P, const std::vector<long>& merge, long merged, int max_lag) {
  const Index m = P.rows();
  if (static_cast<Index>(merge.size()) != m) throw InputError("exact_beta_merged: one merged state per state of P");
  const Eigen::RowVectorXd pi = stationary_distribution(P).transpose();
  Matrix M = Matrix::Zero(m, merged);  // the merging as a 0/1 matrix
  for (Index u = 0; u < m; ++u) M(u, merge[static_cast<size_t>(u)]) = 1.0;
  const Eigen::RowVectorXd pi_m = pi * M;
  Vector beta(max_lag);
  Matrix Pa = P;
  for (int a = 1; a <= max_lag; ++a) {
    const Matrix joint = M.transpose() * pi.asDiagonal() * Pa * M;  // merged × merged
    beta(a - 1) = 0.5 * (joint - pi_m.transpose() * pi_m).cwiseAbs().sum();
    Pa = Pa * P;
  }
  return beta;
}

}  // namespace apibrm::theory
