// Sequential confirmation with a correction for looking more than once (sequential_confirmation.h).
#include "theory_checks/sequential_confirmation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "core/error.h"
#include "core/names.h"

namespace apibrm::theory {

namespace {

constexpr NameTable<LookCorrection, 3> kCorrections{
    {{LookCorrection::bonferroni, "bonferroni"}, {LookCorrection::betting, "betting"}, {LookCorrection::none, "none"}}};
constexpr NameTable<Side, 3> kSides{{{Side::above, "above"}, {Side::below, "below"}, {Side::undecided, "undecided"}}};


double mean_of(const std::vector<double>& v, int n) { return std::accumulate(v.begin(), v.begin() + n, 0.0) / n; }

double sd_of(const std::vector<double>& v, int n, double mean) {
  double ss = 0;
  for (int i = 0; i < n; ++i) ss += (v[static_cast<size_t>(i)] - mean) * (v[static_cast<size_t>(i)] - mean);
  return std::sqrt(ss / (n - 1));
}

// Student t at two-sided level 1 − a (the per-look level), zero width for equal values.
std::pair<double, double> t_interval(const std::vector<double>& v, int n, double a) {
  const double m = mean_of(v, n), s = sd_of(v, n, m);
  const double t = boost::math::quantile(boost::math::students_t(n - 1), 1 - a / 2);
  return {m - t * s / std::sqrt(n), m + t * s / std::sqrt(n)};
}

}  // namespace

void require_plan(const SequentialPlan& p) {
  if (p.looks.empty() || p.looks[0] < 2) throw ConfigError("sequential plan: the first look needs at least 2 seeds");
  for (size_t k = 1; k < p.looks.size(); ++k)
    if (p.looks[k] <= p.looks[k - 1]) throw ConfigError("sequential plan: the looks must be strictly increasing seed counts");
  require_option(p.alpha > 0 && p.alpha < 1, "alpha", p.alpha, "in (0, 1)");
  if (p.correction == LookCorrection::betting && !(p.lower < p.upper)) throw ConfigError("sequential plan: betting needs lower < upper");
}

LookCorrection parse_look_correction(const std::string& s) { return parse_name(kCorrections, s, "--correction"); }
std::string to_string(LookCorrection c) { return std::string(name_of(kCorrections, c)); }
std::string to_string(Side s) { return std::string(name_of(kSides, s)); }

std::vector<std::pair<double, double>> betting_sequence(const std::vector<double>& x, double alpha, int grid) {
  std::vector<double> m(static_cast<size_t>(grid)), log_plus(m.size(), 0.0), log_minus(m.size(), 0.0);
  for (int j = 0; j < grid; ++j) m[static_cast<size_t>(j)] = (j + 0.5) / grid;
  const double c = 0.5, barrier = std::log(1 / alpha);
  double sum = 0, squares = 0.25, mu_hat = 0.5, var_prev = 0.25;  // μ̂₀ = 1/2, σ̂²₀ = 1/4
  double low = 0, high = 1;
  std::vector<std::pair<double, double>> out;
  for (size_t t = 1; t <= x.size(); ++t) {
    const double xt = x[t - 1];
    if (!(xt >= 0 && xt <= 1)) throw InputError("betting: a value outside the metric's stated range");
    const double td = static_cast<double>(t), lambda = std::sqrt(2 * std::log(2 / alpha) / (var_prev * td * std::log(1 + td)));
    double lo = 2, hi = -1;
    for (size_t j = 0; j < m.size(); ++j) {
      log_plus[j] += std::log1p(std::min(lambda, c / m[j]) * (xt - m[j]));
      log_minus[j] += std::log1p(-std::min(lambda, c / (1 - m[j])) * (xt - m[j]));
      const double hedged = std::max(std::log(0.5) + log_plus[j], std::log(0.5) + log_minus[j]);
      if (hedged < barrier) lo = std::min(lo, m[j]), hi = std::max(hi, m[j]);
    }
    sum += xt;
    mu_hat = (0.5 + sum) / (td + 1);
    squares += (xt - mu_hat) * (xt - mu_hat);
    var_prev = squares / (td + 1);
    const double step = 0.5 / grid;  // a grid point's half-cell: the set's hull widened to the cells' edges
    if (hi >= lo) low = std::max(low, lo - step), high = std::min(high, hi + step);
    if (low > high) low = high = (low + high) / 2;  // an empty running intersection (not seen in the tests)
    out.emplace_back(low, high);
  }
  return out;
}

Look look_at(const SequentialPlan& plan, const std::vector<double>& values, int k, double threshold) {
  require_plan(plan);
  if (k < 1 || k > static_cast<int>(plan.looks.size())) throw std::logic_error("look_at: no such look");
  const int n = plan.looks[static_cast<size_t>(k - 1)];
  if (static_cast<int>(values.size()) < n) throw InputError("sequential confirmation: look " + std::to_string(k) + " needs " + std::to_string(n) + " seeds");
  Look l{k, n, mean_of(values, n), 0, 0, Side::undecided};
  const double K = static_cast<double>(plan.looks.size());
  if (plan.correction == LookCorrection::betting) {
    std::vector<double> x(values.begin(), values.begin() + n);
    for (double& v : x) v = (v - plan.lower) / (plan.upper - plan.lower);
    const auto cs = betting_sequence(x, plan.alpha).back();
    l.low = plan.lower + cs.first * (plan.upper - plan.lower);
    l.high = plan.lower + cs.second * (plan.upper - plan.lower);
  } else {
    std::tie(l.low, l.high) = t_interval(values, n, plan.correction == LookCorrection::bonferroni ? plan.alpha / K : plan.alpha);
  }
  l.low = std::min(l.low, l.mean), l.high = std::max(l.high, l.mean);
  l.decision = l.low > threshold ? Side::above : l.high < threshold ? Side::below : Side::undecided;
  return l;
}

SequentialVerdict confirm_sequentially(const SequentialPlan& plan, const std::vector<double>& values, double threshold) {
  SequentialVerdict v;
  require_plan(plan);
  for (int k = 1; k <= static_cast<int>(plan.looks.size()); ++k) {
    if (static_cast<int>(values.size()) < plan.looks[static_cast<size_t>(k - 1)]) {
      v.pending = true;
      return v;
    }
    v.looks.push_back(look_at(plan, values, k, threshold));
    if (v.looks.back().decision != Side::undecided) {
      v.decision = v.looks.back().decision;
      v.decided_at = k;
      return v;
    }
  }
  const Look& cap = v.looks.back();
  v.cap_half_width = (cap.high - cap.low) / 2;
  const double d = std::abs(cap.mean - threshold), s = sd_of(values, cap.seeds, cap.mean);
  const double z = boost::math::quantile(boost::math::normal(), 1 - plan.alpha / (2.0 * static_cast<double>(plan.looks.size())));
  v.seeds_needed = d > 0 ? std::ceil(std::pow(z * s / d, 2)) : std::numeric_limits<double>::infinity();
  return v;
}

}  // namespace apibrm::theory
