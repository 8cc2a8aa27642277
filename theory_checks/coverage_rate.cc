// Coverage cases of `check rate`'s slope interval (slopes.h, bootstrap_slope): a synthetic regression
// whose error decays with a known exponent. At each size n_k = n/64 · 2^k (k = 0..6, the 7 doublings
// of `check rate`'s default 100..6400) and for each of 10 repetitions (its default), the squared error
// (ȳ − μ)² of the least-squares constant fit ȳ to n_k observations y_i = μ + e_i, e_i ~ N(0, 1), has
// E = 1/n_k exactly, so the log-log slope of the mean error against n is −1. ȳ − μ is drawn as
// N(0, 1/n_k), its exact law. The interval is the check's: 1000 bootstrap replicates.
// And the circle testbed (circle_rate.h): `check rate`'s own sweep with Theorem 4.2's λ_n rule on the
// circle with the exact expectation (kernel.b = 2, reward decay q = 2, ε = 10⁻⁵, api.iterations = 1),
// sizes n/32 .. n (6 doublings), 10 repetitions each, the exact ‖Q̂₁ − T^{π₀}Q̂₁‖_{2,ν}. No exponent is
// predicted for a finite range there (the local slopes run −0.58 … −2.65 … −1.26 to n = 12 800,
// docs/results/circle; DEVIATIONS T18), so the parameter is what the interval estimates: the
// least-squares slope of log E‖·‖ on log n over the sweep's sizes, its truth a reference sweep of the
// same sizes with 20 times the repetitions (200) on check rate's own seeds, which no replication uses
// (a replication's are hashed with a stream of its own, RateSweepOptions::seed_stream); its own
// standard error is about 1/√20 of a sweep's.
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "config/config.h"
#include "theory_checks/rate_sweep.h"

#include "theory_checks/coverage_cases.h"
#include "theory_checks/rate_tables.h"
#include "theory_checks/slopes.h"

namespace apibrm::theory {

namespace {

constexpr long kCircleReps = 10, kCircleReferenceReps = 200;

Config circle_rate_config() {
  Config c = Config::defaults();
  for (const char* kv : {"domain.name=\"circle\"", "kernel.type=\"periodic\"", "kernel.b=2.0", "svr.epsilon=1e-5",
                         "sampling.next_state=\"expectation\"", "api.iterations=1"})
    c.set(kv);
  return c;
}

RateSweepOptions circle_rate_options(long n, long reps, long bootstrap, std::uint64_t stream) {
  RateSweepOptions o;
  o.n_min = n / 32;
  o.n_max = n;
  o.reps = reps;
  o.bootstrap = bootstrap;
  o.c_rule = "lambda";
  o.seed_stream = stream;
  return o;
}

CoverageCase circle_rate_case(long reference_reps) {
  CoverageCase c;
  c.estimator = "rate";
  c.name = "circle exact expectation (range slope)";
  c.size_meaning = "the largest size of the sweep (n/32 .. n, 10 repetitions each; the truth: 200)";
  c.min_n = 800;
  c.max_n = 6400;
  c.parameters = {rate_fit_columns().slope.name};
  c.truth = {std::numeric_limits<double>::quiet_NaN()};  // per n: truth_at
  c.truth_at = [reference_reps](long n) {
    return std::vector<double>{rate_sweep(circle_rate_config(), circle_rate_options(n, reference_reps, 0, 0)).residual_fit[0]};
  };
  c.replicate = [](long n, double, Rng& rng) {
    Config config = circle_rate_config();
    config.set("experiment.seed=" + std::to_string(rng() % 1000000000ULL));  // the sweep's bootstrap stream
    const std::uint64_t stream = rng() | 1ULL;  // never 0, check rate's own seeds
    const auto fit = rate_sweep(config, circle_rate_options(n, kCircleReps, 1000, stream)).residual_fit;
    return std::vector<IntervalDraw>{{fit[0], fit[1], fit[2]}};
  };
  return c;
}

}  // namespace

CoverageCase circle_rate_coverage_case(long reference_reps) { return circle_rate_case(reference_reps); }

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
  return {c, circle_rate_case(kCircleReferenceReps)};
}

}  // namespace apibrm::theory
