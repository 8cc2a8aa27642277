#include "theory_checks/slopes.h"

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

std::array<double, 3> bootstrap_slope(const std::vector<double>& ns, const std::vector<std::vector<double>>& per_n, double n0,
                                      long bootstrap, Rng& rng) {
  std::vector<double> mean;
  for (const auto& v : per_n) mean.push_back(std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()));
  const double slope = loglog_slope(ns, mean, n0);
  std::vector<double> boot;
  for (long b = 0; b < bootstrap; ++b) {
    std::vector<double> m(per_n.size());
    for (size_t i = 0; i < per_n.size(); ++i) {
      std::uniform_int_distribution<size_t> pick(0, per_n[i].size() - 1);
      double sum = 0;
      for (size_t r = 0; r < per_n[i].size(); ++r) sum += per_n[i][pick(rng)];
      m[i] = sum / static_cast<double>(per_n[i].size());
    }
    const double sl = loglog_slope(ns, m, n0);
    if (std::isfinite(sl)) boot.push_back(sl);
  }
  std::sort(boot.begin(), boot.end());
  auto q = [&](double p) { return boot.empty() ? std::nan("") : boot[static_cast<size_t>(p * static_cast<double>(boot.size() - 1))]; };
  return {slope, q(0.025), q(0.975)};
}

}  // namespace apibrm::theory
