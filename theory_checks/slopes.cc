#include "theory_checks/slopes.h"

#include "theory_checks/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace apibrm::theory {

double loglog_slope(const std::vector<double>& n, const std::vector<double>& y, double n0) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    if (n[i] < n0 || !(y[i] > 0)) continue;
    const double x = std::log(n[i]), v = std::log(y[i]);
    sx += x;
    sy += v;
    sxx += x * x;
    sxy += x * v;
    m += 1;
  }
  if (m < 2) return std::nan("");
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

namespace {

// The slope of log mean_k on log n_k (the points with n ≥ n0 and mean > 0) and its delta-method
// standard error, se² = Σ_k w_k² v_k / mean_k², w_k = (x_k − x̄)/S_xx, v_k = s_k² / r_k.
std::array<double, 2> slope_and_se(const std::vector<double>& ns, const std::vector<std::vector<double>>& per_n, double n0) {
  std::vector<double> x, mean, var;
  for (size_t i = 0; i < per_n.size(); ++i) {
    const std::vector<double>& v = per_n[i];
    const double r = static_cast<double>(v.size()), m = std::accumulate(v.begin(), v.end(), 0.0) / r;
    if (ns[i] < n0 || !(m > 0)) continue;
    double ss = 0;
    for (double y : v) ss += (y - m) * (y - m);
    x.push_back(std::log(ns[i]));
    mean.push_back(m);
    var.push_back(v.size() > 1 ? ss / (r - 1) / r : std::nan(""));
  }
  if (x.size() < 2) return {std::nan(""), std::nan("")};
  const double xbar = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double sxx = 0, slope = 0, se2 = 0;
  for (double xi : x) sxx += (xi - xbar) * (xi - xbar);
  for (size_t k = 0; k < x.size(); ++k) {
    const double w = (x[k] - xbar) / sxx;
    slope += w * std::log(mean[k]);
    se2 += w * w * var[k] / (mean[k] * mean[k]);
  }
  return {slope, std::sqrt(se2)};
}

}  // namespace

std::array<double, 3> bootstrap_slope(const std::vector<double>& ns, const std::vector<std::vector<double>>& per_n, double n0,
                                      long bootstrap, Rng& rng, SlopeInterval kind) {
  const auto [slope, se] = slope_and_se(ns, per_n, n0);
  std::vector<double> t, plain;
  for (long b = 0; b < bootstrap; ++b) {
    std::vector<std::vector<double>> draw(per_n.size());
    for (size_t i = 0; i < per_n.size(); ++i) {
      std::uniform_int_distribution<size_t> pick(0, per_n[i].size() - 1);
      for (size_t r = 0; r < per_n[i].size(); ++r) draw[i].push_back(per_n[i][pick(rng)]);
    }
    const auto [sl, s] = slope_and_se(ns, draw, n0);
    if (!std::isfinite(sl)) continue;
    plain.push_back(sl);
    if (s > 0) t.push_back((sl - slope) / s);
  }
  if (plain.empty()) return {slope, std::nan(""), std::nan("")};
  // The studentised interval where every replicate has a standard error; else the percentile one.
  if (kind == SlopeInterval::studentised && se > 0 && t.size() == plain.size()) {
    return {slope, slope - quantile(t, 0.975) * se, slope - quantile(t, 0.025) * se};
  }
  return {slope, quantile(plain, 0.025), quantile(plain, 0.975)};
}

}  // namespace apibrm::theory
