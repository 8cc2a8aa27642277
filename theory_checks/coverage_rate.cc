// Coverage cases of `check rate`'s slope interval (slopes.h, bootstrap_slope): a synthetic regression
// whose error decays with a known exponent. At each size n_k = n/64 · 2^k (k = 0..6, the 7 doublings
// of `check rate`'s default 100..6400) and for each of 10 repetitions (its default), the squared error
// (ȳ − μ)² of the least-squares constant fit ȳ to n_k observations y_i = μ + e_i, e_i ~ N(0, 1), has
// E = 1/n_k exactly, so the log-log slope of the mean error against n is −1. ȳ − μ is drawn as
// N(0, 1/n_k), its exact law. The interval is the check's: 1000 bootstrap replicates.
#include <cmath>
#include <random>

#include "theory_checks/coverage_cases.h"
#include "theory_checks/rate_tables.h"
#include "theory_checks/slopes.h"

namespace apibrm::theory {

std::vector<CoverageCase> rate_coverage_cases(bool percentile) {
  constexpr int kSizes = 7, kReps = 10, kBootstrap = 1000;
  CoverageCase c;
  c.estimator = "rate";
  c.name = "mean of n normals";
  c.size_meaning = "the largest size of the sweep (n/64 .. n, 10 repetitions each)";
  c.min_n = 640;
  c.parameters = {rate_fit_columns().slope.name};
  c.truth = {-1.0};
  c.replicate = [percentile](long n, double, Rng& rng) {
    std::vector<double> ns;
    std::vector<std::vector<double>> errors;
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < kSizes; ++k) {
      ns.push_back(static_cast<double>(n / 64 * (1L << k)));
      std::vector<double> e;
      for (int r = 0; r < kReps; ++r) {
        const double mean_error = g(rng) / std::sqrt(ns.back());
        e.push_back(mean_error * mean_error);
      }
      errors.push_back(e);
    }
    const auto fit = bootstrap_slope(ns, errors, 0.0, kBootstrap, rng, percentile ? SlopeInterval::percentile : SlopeInterval::studentised);
    return std::vector<IntervalDraw>{{fit[0], fit[1], fit[2]}};
  };
  return {c};
}

}  // namespace apibrm::theory
