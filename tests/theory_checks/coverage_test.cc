// The coverage harness (theory_checks/coverage.h): the Wilson interval's known values, the truths of
// the cases against independent computations, replications that do not depend on the thread count,
// and the new intervals (the chain bootstrap of check mixing, the studentised slope, the
// concentrability bootstrap) on small known inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/parallel.h"
#include "theory_checks/capacity.h"
#include "theory_checks/concentrability_histogram.h"
#include "theory_checks/coverage.h"
#include "theory_checks/coverage_cases.h"
#include "theory_checks/coverage_table.h"
#include "theory_checks/mixing.h"
#include "theory_checks/mixing_calibration.h"
#include "theory_checks/slopes.h"

namespace apibrm::theory {
namespace {

TEST(Coverage, WilsonIntervalKnownValues) {
  // Wilson (1927) at z = 1.959964: 0 of 10 → [0, 0.2775]; 5 of 10 → [0.2366, 0.7634]; 190 of 200 → [0.9104, 0.9726].
  auto w = wilson_interval(0, 10);
  EXPECT_NEAR(w[0], 0.0, 1e-12);
  EXPECT_NEAR(w[1], 0.2775, 1e-4);
  w = wilson_interval(5, 10);
  EXPECT_NEAR(w[0], 0.2366, 1e-4);
  EXPECT_NEAR(w[1], 0.7634, 1e-4);
  w = wilson_interval(190, 200);
  EXPECT_NEAR(w[0], 0.9104, 1e-4);
  EXPECT_NEAR(w[1], 0.9726, 1e-4);
}

TEST(Coverage, EveryEstimatorHasCasesWithTruths) {
  for (const std::string& e : coverage_estimators()) {
    const std::vector<CoverageCase> cases = coverage_cases(e);
    ASSERT_FALSE(cases.empty()) << e;
    for (const CoverageCase& c : cases) {
      EXPECT_EQ(c.parameters.size(), c.truth.size()) << c.name;
      EXPECT_EQ(c.name.find_first_of(",\"\n"), std::string::npos) << c.name;  // a plain CSV cell
      if (!c.truth_at) {
        for (double t : c.truth) EXPECT_TRUE(std::isfinite(t)) << c.name;
      }
    }
  }
  EXPECT_THROW(coverage_cases("mixin"), ConfigError);
  EXPECT_NEAR(coverage_cases("capacity")[0].truth_at(10000)[0], 0.479, 0.001);  // the Fourier kernel, b = 2: α_n below 1/b (N ≈ πλ^{-1/2} − 1)
  EXPECT_LT(coverage_cases("capacity")[2].truth_at(10000)[0], coverage_cases("capacity")[2].truth_at(1000)[0] * 0.85);  // Gaussian: α_n falls
  EXPECT_NEAR(coverage_cases("capacity")[3].truth_at(10000)[0], 0.5, 0.03);  // the circle's pairs, b = 2
  EXPECT_EQ(coverage_cases("rate")[0].truth[0], -1.0);
  const Vector beta = exact_beta(calibration_processes()[0], 4);
  EXPECT_EQ(coverage_cases("mixing")[0].truth[3], beta(3));
}

TEST(Coverage, ConcentrabilityTruthAtStepZero) {
  // c(0)² = Σ ρ²/ν with ρ = δ_{state 1} ⊗ π: for the uniform π, (½)²/ν(1, a) for both actions, and ν(1, a)
  // is ½ the mean occupancy of state 1 over the 20 steps of an episode: c(0) ≥ 1 and c(0) > c(5).
  const CoverageCase c = coverage_cases("concentrability")[0];
  EXPECT_GT(c.truth[0], 1.0);
  EXPECT_GT(c.truth[0], c.truth[3]);
  EXPECT_GE(c.truth[3], 1.0);  // ‖dμ/dν‖_2 ≥ ‖dμ/dν‖_1 = 1
}

TEST(Coverage, ReplicationsDoNotDependOnThreads) {
  const CoverageCase c = coverage_cases("residual")[0];
  set_threads(1);
  const std::vector<CoverageRow> one = measure_coverage(c, 0, 400, 12, 5);
  set_threads(2);
  const std::vector<CoverageRow> two = measure_coverage(c, 0, 400, 12, 5);
  set_threads(0);
  ASSERT_EQ(one.size(), two.size());
  for (size_t p = 0; p < one.size(); ++p) {
    EXPECT_EQ(one[p].covered, two[p].covered);
    EXPECT_EQ(one[p].mean_width, two[p].mean_width);
    EXPECT_EQ(one[p].mean_bias, two[p].mean_bias);
  }
  EXPECT_THROW(measure_coverage(c, 0, 10, 12, 5), InputError);  // below the case's smallest n
}

// A cell run as chunks of replications (--first-replication), its replications.csv files written
// and read back, merges into the rows of one run over them all, to the last bit; a replication
// given twice is refused.
TEST(Coverage, ChunksMergeIntoTheRowsOfOneRun) {
  const CoverageCase c = coverage_cases("residual")[0];
  std::vector<CoverageReplication> all, first, second;
  const std::vector<CoverageRow> whole = measure_coverage(c, 0, 400, 9, 5, 0.95, {}, &all);
  measure_coverage(c, 0, 400, 4, 5, 0.95, {}, &first);
  measure_coverage(c, 0, 400, 5, 5, 0.95, {}, &second, 4);
  const std::string path = ::testing::TempDir() + "coverage_chunks_replications.csv";
  std::string csv = replications_table().header();
  for (const CoverageReplication& d : second) csv += replications_table().row(d);  // the later chunk first
  for (const CoverageReplication& d : first) csv += replications_table().row(d);
  std::ofstream(path) << csv;
  const std::vector<CoverageRow> merged = coverage_rows(read_replications(path));
  ASSERT_EQ(merged.size(), whole.size());
  for (size_t p = 0; p < whole.size(); ++p) {
    EXPECT_EQ(merged[p].parameter, whole[p].parameter);
    EXPECT_EQ(merged[p].reps, 9);
    EXPECT_EQ(merged[p].covered, whole[p].covered);
    EXPECT_EQ(merged[p].mean_width, whole[p].mean_width);  // bitwise: exact numbers, the same summation order
    EXPECT_EQ(merged[p].mean_bias, whole[p].mean_bias);
    EXPECT_EQ(merged[p].wilson_low, whole[p].wilson_low);
  }
  std::vector<CoverageReplication> twice = first;
  twice.insert(twice.end(), first.begin(), first.end());
  EXPECT_THROW(coverage_rows(twice), InputError);
  std::ofstream(path) << "estimator,case\n";
  EXPECT_THROW(read_replications(path), InputError);  // another header
  std::remove(path.c_str());
}

// replications.csv's draws are the rows' replications: reps × parameters of them, in replication
// order, whose covered flags sum to each row's covered, the rows unchanged by asking for them.
TEST(Coverage, EachReplicationIsTheRowsDraws) {
  const CoverageCase c = coverage_cases("residual")[0];
  std::vector<CoverageReplication> each;
  const std::vector<CoverageRow> with = measure_coverage(c, 0, 400, 12, 5, 0.95, {}, &each);
  const std::vector<CoverageRow> without = measure_coverage(c, 0, 400, 12, 5);
  ASSERT_EQ(each.size(), 12 * with.size());
  for (size_t p = 0; p < with.size(); ++p) {
    long covered = 0;
    double bias = 0;
    for (size_t r = 0; r < 12; ++r) {
      const CoverageReplication& d = each[r * with.size() + p];
      EXPECT_EQ(d.replication, static_cast<long>(r));
      EXPECT_EQ(d.row.parameter, with[p].parameter);
      covered += d.covered;
      bias += d.draw.estimate - with[p].truth;
    }
    EXPECT_EQ(covered, with[p].covered);
    EXPECT_NEAR(bias / 12, with[p].mean_bias, 1e-12);
    EXPECT_EQ(with[p].covered, without[p].covered);
    EXPECT_EQ(with[p].mean_width, without[p].mean_width);
  }
}

// A capacity replication names its interval's kind and standard error: the interval is
// estimate ± t₁₉·se, widened by widened_by exactly when conservative.
TEST(Coverage, CapacityDrawsGiveTheirStandardError) {
  const std::vector<CoverageCase> cases = coverage_cases("capacity");
  std::vector<CoverageReplication> each;
  measure_coverage(cases[1], 1, 2048, 3, 5, 0.95, {}, &each);  // Fourier b = 3
  ASSERT_EQ(each.size(), 3u);
  for (const CoverageReplication& d : each) {
    ASSERT_TRUE(d.draw.kind == "jackknife" || d.draw.kind == "conservative") << d.draw.kind;
    EXPECT_GT(d.draw.standard_error, 0.0);
    EXPECT_EQ(d.draw.widened_by > 0.0, d.draw.kind == "conservative");
    const double half = (d.draw.high - d.draw.low) / 2;
    EXPECT_NEAR(half - d.draw.widened_by, 2.093024054408 * d.draw.standard_error, 1e-9);  // t_19 at 0.975
    EXPECT_NEAR((d.draw.high + d.draw.low) / 2, d.draw.estimate, 1e-12);
  }
}

TEST(Coverage, TheNumbersDeviationsQuotes) {
  // T13: the least-squares window fit on the exact Fourier spectrum (1, then j^{-b} twice, J = 300)
  // over the rule's window at n = 1000 (i = 2..250) is already below 1/b.
  for (const auto& [b, alpha] : {std::pair{2.0, 0.4911}, std::pair{3.0, 0.3274}}) {
    Vector spec(601);
    spec(0) = 1.0;
    for (int j = 1; j <= 300; ++j) spec(2 * j - 1) = spec(2 * j) = std::pow(j, -b);
    EXPECT_NEAR(fit_eigen_decay(spec, 2, 250).alpha, alpha, 5e-4) << b;
  }
  // README / REFERENCE: the 3-state chain's cells near the kink of |P(x, y) − π(y)|.
  const Matrix P = calibration_processes()[1].P;
  const Vector pi = stationary_distribution(P);
  EXPECT_NEAR(P(1, 2) - pi(2), -0.0077, 1e-4);
  EXPECT_NEAR(P(0, 1) - pi(1), -0.0231, 1e-4);
  EXPECT_NEAR(P(2, 0) - pi(0), 0.0308, 1e-4);
}

TEST(Coverage, PercentileIntervalsForComparison) {
  // The same replication stream, the shipped (studentised) and the percentile slope interval: the
  // same estimate, another interval; the residual has no alternative and is unchanged.
  const CoverageCase shipped = coverage_cases("rate")[0], pct = coverage_cases("rate", CoverageIntervals::percentile)[0];
  Rng a(9), b(9);
  const IntervalDraw x = shipped.replicate(6400, 0.95, a)[0], y = pct.replicate(6400, 0.95, b)[0];
  EXPECT_EQ(x.estimate, y.estimate);
  EXPECT_NE(x.low, y.low);
  EXPECT_EQ(parse_coverage_intervals("percentile"), CoverageIntervals::percentile);
  EXPECT_THROW(parse_coverage_intervals("bca"), ConfigError);
}

TEST(Coverage, ChainBootstrapRemovesThePluginBias) {
  // A 2-state chain path: the chain interval is the plug-in minus the bootstrap's bias, so at a lag
  // where β is tiny it lies lower than the percentile interval of the same path.
  const CalibrationProcess p = calibration_processes()[1];  // 3-state chain, β(4) ≈ 0.004
  Rng rng(3);
  const Matrix path = simulate_path(p, 5000, rng);
  MixingOptions o;
  o.max_lag = 4;
  const MixingEstimate chain = estimate_mixing(path, o);
  o.interval = MixingInterval::percentile;
  const MixingEstimate pct = estimate_mixing(path, o);
  EXPECT_EQ(chain.interval, MixingInterval::chain);
  EXPECT_EQ(pct.interval, MixingInterval::percentile);
  EXPECT_EQ(chain.beta, pct.beta);
  EXPECT_LT(chain.ci_high(3), pct.ci_high(3));
  EXPECT_LE(chain.ci_low(3), chain.beta(3));
  EXPECT_EQ(parse_mixing_interval("basic"), MixingInterval::basic);
  EXPECT_THROW(parse_mixing_interval("bca"), ConfigError);
}

TEST(Coverage, StudentisedSlopeOnAnExactPowerLaw) {
  // Errors 2 n^{-1} (1 ± 0.1): the slope is −1 and the interval is narrow around it.
  std::vector<double> ns = {100, 200, 400, 800};
  std::vector<std::vector<double>> per_n;
  for (double n : ns) per_n.push_back({1.8 / n, 2.0 / n, 2.2 / n, 2.0 / n});
  Rng rng(1);
  const auto fit = bootstrap_slope(ns, per_n, 0, 500, rng);
  EXPECT_NEAR(fit[0], -1.0, 1e-12);
  EXPECT_LT(fit[1], -1.0);
  EXPECT_GT(fit[2], -1.0);
  EXPECT_LT(fit[2] - fit[1], 0.3);
}

TEST(Coverage, ConcentrabilityIntervalHoldsTheEstimate) {
  // μ = ν = uniform over 4 cells: ĉ ≈ 1 and the interval brackets it; no replicates: NaN.
  StateActionSample nu, mu;
  nu.features = Matrix(400, 1);
  mu.features = Matrix(400, 1);
  for (Index i = 0; i < 400; ++i) {
    nu.features(i, 0) = static_cast<double>(i % 4);
    mu.features(i, 0) = static_cast<double>((i * 7) % 4);
    nu.actions.push_back(0);
    mu.actions.push_back(0);
  }
  const CellHistogram cells(nu, 4);
  const double c = histogram_concentrability(mu, cells).c;
  const auto ci = histogram_concentrability_interval(mu, nu, cells, 20, 300, 7);
  EXPECT_LE(ci[0], c);
  EXPECT_GE(ci[1], c);
  EXPECT_TRUE(std::isnan(histogram_concentrability_interval(mu, nu, cells, 20, 0, 7)[0]));
  EXPECT_THROW(histogram_concentrability_interval(mu, nu, cells, 0, 10, 7), ConfigError);
}

// The circle's rate case (coverage_rate.cc): its truth is a reference sweep's range slope, computed
// per n (here with 2 repetitions per size instead of 200), and a replication is check rate's own
// sweep on other seeds, whose interval brackets its estimate; both slopes fall with n.
TEST(Coverage, CircleRateCaseTakesItsTruthFromAReferenceSweep) {
  const CoverageCase c = circle_rate_coverage_case(2);
  ASSERT_TRUE(static_cast<bool>(c.truth_at));
  const std::vector<double> truth = c.truth_at(800);
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_LT(truth[0], -0.3);
  Rng rng(4);
  const IntervalDraw d = c.replicate(800, 0.95, rng)[0];
  EXPECT_LT(d.estimate, -0.3);
  EXPECT_LE(d.low, d.estimate);
  EXPECT_GE(d.high, d.estimate);
  EXPECT_NE(d.estimate, truth[0]);  // other seeds
}

}  // namespace
}  // namespace apibrm::theory
