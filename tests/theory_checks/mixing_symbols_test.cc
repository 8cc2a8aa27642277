// The symbols of the β-mixing plug-in and the bin sweep's extrapolation (theory_checks/mixing_symbols.h):
// the merged chain's exact β against the unmerged one and against a lumped chain; discrete columns
// keep their values and do not count in the bins rule; the coarse bins are the equal-frequency bins at k; the Richardson step removes a
// C k^{−r} deficit exactly; the extrapolated interval's centre on AR(1) at n = 2·10⁴ is closer to the
// path's own β at lag 1 than the histogram's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "core/error.h"
#include "theory_checks/mixing.h"
#include "theory_checks/mixing_symbols.h"

namespace apibrm::theory {
namespace {

TEST(MixingSymbols, MergedBetaWithTheIdentityIsTheChainsBeta) {
  Matrix P(3, 3);
  P << 0.5, 0.3, 0.2, 0.1, 0.6, 0.3, 0.3, 0.3, 0.4;
  const Vector b = exact_beta_merged(P, {0, 1, 2}, 3, 5);
  EXPECT_LT((b - exact_beta_finite_chain(P, 5)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MixingSymbols, MergedBetaOfALumpableChainIsTheLumpedChainsBeta) {
  // States {0, 1} and {2, 3} lump: P(u, {2, 3}) depends on u's block only.
  Matrix P(4, 4);
  P << 0.4, 0.3, 0.2, 0.1, 0.1, 0.6, 0.05, 0.25, 0.2, 0.2, 0.5, 0.1, 0.3, 0.1, 0.3, 0.3;
  Matrix Q(2, 2);
  Q << 0.7, 0.3, 0.4, 0.6;
  const Vector b = exact_beta_merged(P, {0, 0, 1, 1}, 2, 6);
  EXPECT_LT((b - exact_beta_finite_chain(Q, 6)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(exact_beta_merged(P, {0, 1}, 2, 3), InputError);
}

TEST(MixingSymbols, DiscreteColumnsKeepTheirValuesAndCoarseBinsAreEqualFrequency) {
  Rng rng(5);
  std::normal_distribution<double> g;
  const long n = 4000;
  Matrix path(n, 2);
  for (long t = 0; t < n; ++t) {
    path(t, 0) = g(rng);
    path(t, 1) = static_cast<double>(t % 3) * 10.0;  // three values: kept
  }
  const PathSymbols s = symbolise_path(path, 1, 5, RealEstimator::extrapolated, 2.0, 64);
  EXPECT_EQ(s.real_columns, 1);
  EXPECT_EQ(s.bins, 5);
  EXPECT_NEAR(s.step, 1.0 / 3.0, 1e-15);
  std::vector<long> coarse_count(5, 0), fine_count(10, 0);
  for (long t = 0; t < n; ++t) {
    EXPECT_EQ(s.fine[static_cast<size_t>(t)] / 10, t % 3);  // radix: the real column first
    EXPECT_EQ(s.coarse[static_cast<size_t>(t)] / 5, t % 3);
    ++fine_count[static_cast<size_t>(s.fine[static_cast<size_t>(t)] % 10)];
    ++coarse_count[static_cast<size_t>(s.coarse[static_cast<size_t>(t)] % 5)];
    EXPECT_EQ(s.coarse[static_cast<size_t>(t)] % 5, (s.fine[static_cast<size_t>(t)] % 10) / 2);
  }
  for (long c : fine_count) EXPECT_EQ(c, n / 10);
  for (long c : coarse_count) EXPECT_EQ(c, n / 5);
  const PathSymbols h = symbolise_path(path, 1, 5, RealEstimator::histogram, 2.0, 64);
  EXPECT_EQ(h.step, 0.0);
  EXPECT_EQ(h.fine, h.coarse);
  const PathSymbols finite = symbolise_path(path.rightCols(1), 1, 0, RealEstimator::extrapolated, 2.0, 64);
  EXPECT_EQ(finite.real_columns, 0);
  EXPECT_EQ(finite.bins, 0);
  EXPECT_EQ(finite.step, 0.0);
}

// The bins rule counts the real columns only: a kept action beside the state does not coarsen it.
TEST(MixingSymbols, TheBinsRuleCountsRealColumnsOnly) {
  Rng rng(6);
  std::normal_distribution<double> g;
  const long n = 10000;
  Matrix path(n, 3);
  for (long t = 0; t < n; ++t) path.row(t) << g(rng), static_cast<double>(t % 3), g(rng);
  EXPECT_EQ(symbolise_path(path.leftCols(1), 1, 0, RealEstimator::histogram, 2.0, 64).bins, 10);  // ⌊10⁴^{1/4}⌋
  EXPECT_EQ(symbolise_path(path.leftCols(2), 1, 0, RealEstimator::histogram, 2.0, 64).bins, 10);
  EXPECT_EQ(symbolise_path(path, 1, 0, RealEstimator::histogram, 2.0, 64).bins, 4);  // two real columns: ⌊10⁴^{1/6}⌋
  EXPECT_EQ(symbolise_path(path.leftCols(2), 2, 0, RealEstimator::histogram, 2.0, 64).bins, 4);  // memory 2: ⌊10⁴^{1/6}⌋
}

TEST(MixingSymbols, TheRichardsonStepRemovesAPowerLawDeficit) {
  const double beta = 0.4, C = 0.3, r = 1.5;
  const int k = 12;
  const Vector fine = Vector::Constant(1, beta - C * std::pow(2.0 * k, -r));
  const Vector coarse = Vector::Constant(1, beta - C * std::pow(static_cast<double>(k), -r));
  EXPECT_NEAR(extrapolate_beta(fine, coarse, 1.0 / (std::pow(2.0, r) - 1.0))(0), beta, 1e-14);
  EXPECT_EQ(extrapolate_beta(fine, coarse, 0.0)(0), fine(0));
  EXPECT_EQ(extrapolate_beta(Vector::Constant(1, 0.99), Vector::Constant(1, 0.5), 1.0)(0), 1.0);  // clipped
}

TEST(MixingSymbols, ExtrapolationIsCloserToTheAr1sOwnBetaThanTheHistogram) {
  // φ = 0.8, β(1) = 0.3856: the histogram at the bins rule (k = 11 at n = 2·10⁴) misses it by the
  // binning's deficit (≈ 0.013 at population quantiles); the sweep from 22 and 11 bins removes most of
  // it. Compared: the centres of the (chain bootstrap's, bias-corrected) intervals, averaged over six
  // paths (their sd ≈ 0.005 / √6 each).
  const double phi = 0.8, truth = exact_beta_gaussian_ar1(phi, 1);
  double error_extrapolated = 0.0, error_histogram = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Rng rng(seed);
    std::normal_distribution<double> g;
    const long n = 20000;
    Matrix path(n, 1);
    double x = g(rng);
    for (long t = 0; t < n; ++t) {
      path(t, 0) = x;
      x = phi * x + std::sqrt(1 - phi * phi) * g(rng);
    }
    MixingOptions o;
    o.bootstrap = 100;
    o.max_lag = 1;
    o.seed = seed;
    const MixingEstimate ex = estimate_mixing(path, o);
    o.real = RealEstimator::histogram;
    const MixingEstimate hist = estimate_mixing(path, o);
    EXPECT_TRUE(ex.extrapolated);
    EXPECT_FALSE(hist.extrapolated);
    error_extrapolated += (0.5 * (ex.ci_low(0) + ex.ci_high(0)) - truth) / 6;
    error_histogram += (0.5 * (hist.ci_low(0) + hist.ci_high(0)) - truth) / 6;
  }
  EXPECT_LT(error_histogram, -0.005) << error_extrapolated;
  EXPECT_LT(std::abs(error_extrapolated), 0.5 * std::abs(error_histogram)) << error_extrapolated;
}

TEST(MixingSymbols, OrderMustBePositive) {
  MixingOptions o;
  o.order = 0.0;
  EXPECT_THROW(estimate_mixing(Matrix::Random(100, 1), o), ConfigError);
}

}  // namespace
}  // namespace apibrm::theory
