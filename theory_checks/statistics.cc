#include "theory_checks/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/normal.hpp>

namespace apibrm::theory {

namespace {
std::string digits(double v, int n) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", n, v);
  return buf;
}
}  // namespace

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double t975(int df) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return df >= 1 && df <= 30 ? t[df - 1] : 1.960;
}

std::pair<double, double> clopper_pearson(int k, int n) {
  using boost::math::beta_distribution;
  const double lo = k == 0 ? 0.0 : boost::math::quantile(beta_distribution<>(k, n - k + 1), 0.025);
  const double hi = k == n ? 1.0 : boost::math::quantile(beta_distribution<>(k + 1, n - k), 0.975);
  return {lo, hi};
}

std::array<double, 2> wilson_interval(long k, long n, double level) {
  if (n <= 0) return {std::nan(""), std::nan("")};
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * level), z2 = z * z;
  const double N = static_cast<double>(n), K = static_cast<double>(k);
  const double centre = (K + z2 / 2) / (N + z2);
  const double half = z * std::sqrt(K * (N - K) / N + z2 / 4) / (N + z2);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string Estimate::text() const {
  if (seeds == 0) return "not run";
  if (binary)
    return std::to_string(static_cast<int>(std::lround(mean * seeds))) + "/" + std::to_string(seeds) + " [" + digits(low, 2) + ", " +
           digits(high, 2) + "]";
  return digits(mean, 3) + " ± " + digits(high - mean, 2) + " (n = " + std::to_string(seeds) + ")";
}

Estimate estimate_of(const std::vector<double>& v, bool binary) {
  Estimate e;
  e.seeds = static_cast<int>(v.size());
  if (v.empty()) return e;
  int ones = 0;
  e.binary = binary;
  for (double x : v) {
    e.mean += x / static_cast<double>(v.size());
    ones += x == 1.0;
  }
  if (e.binary) {
    std::tie(e.low, e.high) = clopper_pearson(ones, e.seeds);
    return e;
  }
  double half = 0.0;
  if (v.size() >= 2) {
    double ss = 0;
    for (double x : v) ss += (x - e.mean) * (x - e.mean);
    half = t975(e.seeds - 1) * std::sqrt(ss / (e.seeds - 1) / e.seeds);
    if (half < 1e-12 * std::max(1.0, std::abs(e.mean))) half = 0.0;  // equal seeds: rounding only
  }
  e.low = e.mean - half;
  e.high = e.mean + half;
  return e;
}

}  // namespace apibrm::theory
