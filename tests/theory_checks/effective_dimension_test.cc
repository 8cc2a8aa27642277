// The effective-dimension capacity estimate (effective_dimension.h) and its pivoted Cholesky factor
// (pivoted_cholesky.h): the factor reproduces a low-rank kernel matrix exactly and brackets a full
// one's N(λ); α̂ recovers the population slope of a Fourier kernel with a known spectrum within its
// interval; a factor cut short widens it (conservative); the verdict says "power law" there and
// "super-polynomial" for a Gaussian kernel; every number is the same on 1 and 2 threads; bad input
// is refused.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/parallel.h"
#include "theory_checks/effective_dimension.h"
#include "theory_checks/fourier_kernel.h"

namespace apibrm::theory {
namespace {

// 100 terms (rank 201) keep the tests fast; the λ range at n = 4096 ends above the 100th eigenvalue.
constexpr int kTerms = 100;

Vector uniform(Index n, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vector x(n);
  for (Index i = 0; i < n; ++i) x(i) = u(rng);
  return x;
}

Matrix gaussian_gram(const Vector& x, double width) {
  const Index n = x.size();
  Matrix K(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) K(i, j) = std::exp(-(x(i) - x(j)) * (x(i) - x(j)) / (2 * width * width));
  return K;
}

Vector dense_spectrum(const Matrix& K) {
  Eigen::SelfAdjointEigenSolver<Matrix> es(K / static_cast<double>(K.rows()), Eigen::EigenvaluesOnly);
  return es.eigenvalues().reverse().cwiseMax(0.0);
}

TEST(PivotedCholesky, ReproducesALowRankMatrixExactly) {
  const Matrix phi = fourier_features(uniform(300, 1), 2.0, 20);  // rank 41
  const FeatureGram K(phi);
  const PivotedCholesky f = pivoted_cholesky(K, 200, 0.0);
  EXPECT_EQ(f.rank, 41);
  const Matrix G = f.coordinates();
  EXPECT_LT((G.transpose() * G - phi * phi.transpose()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(f.residual_trace(), 1e-9);
  std::vector<Index> all(300);
  for (Index i = 0; i < 300; ++i) all[static_cast<size_t>(i)] = i;
  EXPECT_LT((coordinate_gram(f, all) - G * G.transpose()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PivotedCholesky, BracketsTheFullEffectiveDimension) {
  const Matrix K = gaussian_gram(uniform(400, 2), 0.05);
  const Vector exact = dense_spectrum(K);
  for (double tol : {1.0, 1e-2, 1e-6}) {
    const PivotedCholesky f = pivoted_cholesky(DenseKernelMatrix(K), 400, tol);
    EXPECT_LE(f.residual_trace(), tol + 1e-12);
    std::vector<Index> all(400);
    for (Index i = 0; i < 400; ++i) all[static_cast<size_t>(i)] = i;
    Eigen::SelfAdjointEigenSolver<Matrix> es(coordinate_gram(f, all) / 400.0, Eigen::EigenvaluesOnly);
    const std::vector<double> lambdas = effective_dimension_lambdas(400);
    const std::vector<double> low = effective_dimension(es.eigenvalues().cwiseMax(0.0), lambdas), full = effective_dimension(exact, lambdas);
    for (size_t j = 0; j < lambdas.size(); ++j) {
      EXPECT_LE(low[j], full[j] + 1e-9);
      EXPECT_GE(low[j] + f.residual_trace() / (400.0 * lambdas[j]), full[j] - 1e-9);
    }
  }
}

double population_slope(double b, Index n, int terms) {
  const std::vector<double> lambdas = effective_dimension_lambdas(n);
  return effective_dimension_slope(lambdas, effective_dimension(fourier_eigenvalues(b, terms), lambdas));
}

TEST(EffectiveDimension, RecoversAFourierKernelsSlope) {
  for (double b : {2.0, 3.0}) {
    const Index n = 4096;
    const PivotedCholesky f = pivoted_cholesky(FeatureGram(fourier_features(uniform(n, 3), b, kTerms)), 700, effective_dimension_tolerance(n));
    const DimensionEstimate e = estimate_effective_dimension(f, 5);
    const double truth = population_slope(b, n, kTerms);
    EXPECT_NEAR(population_slope(b, n, kFourierTerms), 1 / b, 0.02);  // the range's slope is near α with 300 terms
    EXPECT_NEAR(e.fit.alpha, truth, 3 * e.fit.standard_error) << b;  // a 99.7 % interval: this test fails 1 run in 370
    EXPECT_LT(e.fit.alpha_high - e.fit.alpha_low, 0.01);
    EXPECT_LT(e.fit.alpha_truncation, 1e-3);
    EXPECT_EQ(e.verdict, "power law");
    ASSERT_EQ(e.nested.size(), 2u);
    EXPECT_EQ(e.nested[0].points, n / 16);
  }
}

// A factor stopped at too few pivots (40 of the 601 of a 300-term Fourier kernel, b = 2) leaves a
// large trace out: the bound alpha_truncation exceeds a tenth of the half-width, so the interval is
// widened by it on both sides, marked conservative, still holds the population slope, and the
// truncated factor makes no verdict of "power law".
TEST(EffectiveDimension, WidensTheIntervalOfATruncatedFactor) {
  const Index n = 4096;
  const double b = 2.0;
  const FeatureGram gram(fourier_features(uniform(n, 8), b, kFourierTerms));
  const DimensionEstimate full = estimate_effective_dimension(pivoted_cholesky(gram, 700, effective_dimension_tolerance(n)), 5);
  const DimensionEstimate cut = estimate_effective_dimension(pivoted_cholesky(gram, 40, effective_dimension_tolerance(n)), 5);
  EXPECT_FALSE(full.fit.conservative);
  EXPECT_EQ(cut.rank, 40);
  EXPECT_GT(cut.residual_trace, full.residual_trace);
  EXPECT_TRUE(cut.fit.conservative);
  EXPECT_GT(cut.fit.alpha_truncation, 0.1 * 0.5 * (full.fit.alpha_high - full.fit.alpha_low));
  EXPECT_GE(cut.fit.alpha_high - cut.fit.alpha_low, 2 * cut.fit.alpha_truncation);
  const double truth = population_slope(b, n, kFourierTerms);
  EXPECT_LE(cut.fit.alpha_low, truth);
  EXPECT_GE(cut.fit.alpha_high, truth);
  EXPECT_NE(cut.verdict, "power law");
}

TEST(EffectiveDimension, CallsAGaussianKernelSuperPolynomial) {
  const Index n = 4096;
  const Matrix K = gaussian_gram(uniform(n, 4), 0.2);
  const PivotedCholesky f = pivoted_cholesky(DenseKernelMatrix(K), 400, effective_dimension_tolerance(n));
  const DimensionEstimate e = estimate_effective_dimension(f, 6);
  EXPECT_EQ(e.verdict, "super-polynomial") << e.nested[0].alpha << " " << e.nested[1].alpha << " " << e.fit.alpha;
}

TEST(EffectiveDimension, DoesNotDependOnTheThreadCount) {
  const Index n = 2500;
  const FeatureGram K(fourier_features(uniform(n, 7), 2.0, kTerms));
  std::vector<DimensionEstimate> runs;
  for (int threads : {1, 2}) {
    set_threads(threads);
    runs.push_back(estimate_effective_dimension(pivoted_cholesky(K, 700, effective_dimension_tolerance(n)), 8));
  }
  set_threads(0);
  EXPECT_EQ(runs[0].fit.alpha, runs[1].fit.alpha);
  EXPECT_EQ(runs[0].fit.standard_error, runs[1].fit.standard_error);
  EXPECT_EQ(runs[0].nested[1].alpha, runs[1].nested[1].alpha);
}

// The fit alone (check coverage's replications) is the estimate's fit, to the last bit.
TEST(EffectiveDimension, FitAloneIsTheEstimatesFit) {
  const Index n = 2500;
  const PivotedCholesky f = pivoted_cholesky(FeatureGram(fourier_features(uniform(n, 9), 3.0, kTerms)), 700, effective_dimension_tolerance(n));
  const DimensionFit alone = fit_effective_dimension(f, 0.9);
  const DimensionEstimate e = estimate_effective_dimension(f, 3, 0.9);
  EXPECT_EQ(alone.alpha, e.fit.alpha);
  EXPECT_EQ(alone.alpha_low, e.fit.alpha_low);
  EXPECT_EQ(alone.alpha_high, e.fit.alpha_high);
  EXPECT_EQ(alone.dims, e.fit.dims);
  EXPECT_THROW(fit_effective_dimension(f, 1.0), ConfigError);
}

TEST(EffectiveDimension, RefusesBadInput) {
  const FeatureGram small(fourier_features(uniform(40, 9), 2.0));
  EXPECT_THROW(estimate_effective_dimension(pivoted_cholesky(small, 100, 0.0), 1), InputError);
  const FeatureGram rank3(fourier_features(uniform(200, 9), 2.0, 1));
  EXPECT_THROW(estimate_effective_dimension(pivoted_cholesky(rank3, 100, 0.0), 1), InputError);
  EXPECT_THROW(pivoted_cholesky(rank3, 0, 0.0), ConfigError);
  EXPECT_THROW(pivoted_cholesky(rank3, 10, -1.0), ConfigError);
}

}  // namespace
}  // namespace apibrm::theory
