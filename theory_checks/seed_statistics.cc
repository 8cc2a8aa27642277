// Probability of improvement, interquartile mean and success fractions over seeds (seed_statistics.h).
#include "theory_checks/seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>

#include "core/error.h"
#include "theory_checks/statistics.h"

namespace apibrm::theory {

namespace {

void require_values(const std::vector<double>& v, const std::string& what) {
  if (v.empty()) throw InputError(what + ": no seeds");
  for (double x : v)
    if (!std::isfinite(x)) throw InputError(what + ": a seed's value is NaN or infinite");
}

std::vector<double> resample(const std::vector<double>& v, std::mt19937_64& rng) {
  std::uniform_int_distribution<size_t> pick(0, v.size() - 1);
  std::vector<double> out(v.size());
  for (double& x : out) x = v[pick(rng)];
  return out;
}

BootstrapEstimate percentile_ends(double value, std::vector<double> replicates, double level) {
  return {value, quantile(replicates, 0.5 - 0.5 * level), quantile(replicates, 0.5 + 0.5 * level)};
}

void require_bootstrap(int reps, double level) {
  require_option(reps >= 100, "reps", reps, ">= 100");
  require_option(level > 0 && level < 1, "level", level, "in (0, 1)");
}

}  // namespace

double probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y) {
  require_values(x, "probability of improvement, X");
  require_values(y, "probability of improvement, Y");
  double s = 0;
  for (double a : x)
    for (double b : y) s += a > b ? 1.0 : a == b ? 0.5 : 0.0;
  return s / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

BootstrapEstimate probability_of_improvement_interval(const std::vector<double>& x, const std::vector<double>& y, int reps, std::uint64_t seed,
                                                      double level) {
  require_bootstrap(reps, level);
  const double value = probability_of_improvement(x, y);
  std::mt19937_64 rng(seed);
  std::vector<double> r(static_cast<size_t>(reps));
  for (double& p : r) {
    const std::vector<double> xs = resample(x, rng), ys = resample(y, rng);  // each algorithm's seeds: its own stratum
    p = probability_of_improvement(xs, ys);
  }
  return percentile_ends(value, std::move(r), level);
}

double interquartile_mean(std::vector<double> v) {
  require_values(v, "interquartile mean");
  std::sort(v.begin(), v.end());
  const size_t cut = v.size() / 4;
  return std::accumulate(v.begin() + static_cast<long>(cut), v.end() - static_cast<long>(cut), 0.0) / static_cast<double>(v.size() - 2 * cut);
}

BootstrapEstimate interquartile_mean_interval(const std::vector<double>& v, int reps, std::uint64_t seed, double level) {
  require_bootstrap(reps, level);
  const double value = interquartile_mean(v);
  std::mt19937_64 rng(seed);
  std::vector<double> r(static_cast<size_t>(reps));
  for (double& m : r) m = interquartile_mean(resample(v, rng));
  return percentile_ends(value, std::move(r), level);
}

SuccessSummary success_summary(const std::vector<double>& v, double success_level) {
  require_values(v, "success fraction");
  SuccessSummary s;
  s.seeds = static_cast<int>(v.size());
  double sum = 0;
  for (double x : v)
    if (x >= success_level) ++s.successes, sum += x;
  std::tie(s.low, s.high) = clopper_pearson(s.successes, s.seeds);
  s.success_mean = s.successes > 0 ? sum / s.successes : std::nan("");
  return s;
}

}  // namespace apibrm::theory
