// β-mixing: exact values against closed forms and brute-force integration; the plug-in and
// histogram estimators against the exact β(a), a = 1..10, at n = 10⁵ (three finite chains within
// 0.02, two Gaussian AR(1) processes within 0.05); the rate fit;
// bootstrap intervals; bad paths; episodes (pairs within an episode, the segments' bootstrap, the
// stationarity test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/error.h"
#include "theory_checks/mixing.h"

namespace apibrm::theory {
namespace {

Matrix chain_path(const Matrix& P, long n, std::uint64_t seed) {
  Rng rng(seed);
  const Vector pi = stationary_distribution(P);
  std::discrete_distribution<int> start(pi.data(), pi.data() + pi.size());
  Matrix path(n, 1);
  int x = start(rng);
  std::vector<std::discrete_distribution<int>> rows;
  for (Index i = 0; i < P.rows(); ++i) {
    const Vector r = P.row(i).transpose();
    rows.emplace_back(r.data(), r.data() + r.size());
  }
  for (long t = 0; t < n; ++t) {
    path(t, 0) = x;
    x = rows[static_cast<size_t>(x)](rng);
  }
  return path;
}

Matrix ar1_path(double phi, long n, std::uint64_t seed) {
  Rng rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix path(n, 1);
  double x = g(rng);
  const double s = std::sqrt(1 - phi * phi);
  for (long t = 0; t < n; ++t) {
    path(t, 0) = x;
    x = phi * x + s * g(rng);
  }
  return path;
}

TEST(Mixing, TotalVariationOfNormals) {
  EXPECT_NEAR(tv_normals(0, 1, 0, 1), 0.0, 1e-15);
  EXPECT_NEAR(tv_normals(0, 1, 1, 1), std::erf(0.5 / std::numbers::sqrt2), 1e-12);  // 2Φ(1/2) − 1
  // Different variances: against ½∫|f1 − f2| by the trapezoid rule.
  for (auto [m1, s1, m2, s2] : {std::array<double, 4>{0.3, 0.6, 0.0, 1.0}, {-1.0, 2.0, 0.5, 0.7}}) {
    double s = 0;
    const double h = 1e-4;
    for (double x = -25; x <= 25; x += h) {
      const double f1 = std::exp(-0.5 * std::pow((x - m1) / s1, 2)) / (s1 * std::sqrt(2 * std::numbers::pi));
      const double f2 = std::exp(-0.5 * std::pow((x - m2) / s2, 2)) / (s2 * std::sqrt(2 * std::numbers::pi));
      s += 0.5 * std::abs(f1 - f2) * h;
    }
    EXPECT_NEAR(tv_normals(m1, s1, m2, s2), s, 1e-6);
  }
}

TEST(Mixing, ExactFiniteChainTwoStateClosedForm) {
  const double p = 0.2, q = 0.35;
  Matrix P(2, 2);
  P << 1 - p, p, q, 1 - q;
  const Vector b = exact_beta_finite_chain(P, 10);
  const double pi0 = q / (p + q), pi1 = p / (p + q), lambda = 1 - p - q;
  for (int a = 1; a <= 10; ++a) EXPECT_NEAR(b(a - 1), 2 * pi0 * pi1 * std::pow(std::abs(lambda), a), 1e-14);
}

TEST(Mixing, ExactGaussianAr1AgainstTwoDimensionalIntegration) {
  for (double phi : {0.5, 0.8}) {
    const double rho = phi;  // lag 1
    double s = 0;
    const double h = 0.01;
    for (double x = -8; x <= 8; x += h)
      for (double y = -8; y <= 8; y += h) {
        const double joint = std::exp(-(x * x - 2 * rho * x * y + y * y) / (2 * (1 - rho * rho))) /
                             (2 * std::numbers::pi * std::sqrt(1 - rho * rho));
        const double prod = std::exp(-(x * x + y * y) / 2) / (2 * std::numbers::pi);
        s += 0.5 * std::abs(joint - prod) * h * h;
      }
    EXPECT_NEAR(exact_beta_gaussian_ar1(phi, 1), s, 1e-4) << phi;
  }
  EXPECT_EQ(exact_beta_gaussian_ar1(0.0, 3), 0.0);
  EXPECT_GT(exact_beta_gaussian_ar1(0.8, 1), exact_beta_gaussian_ar1(0.8, 2));
  EXPECT_THROW(exact_beta_gaussian_ar1(1.0, 1), InputError);
}

TEST(Mixing, PluginEstimatorRecoversThreeFiniteChains) {
  std::vector<Matrix> chains;
  Matrix a(2, 2);
  a << 0.8, 0.2, 0.35, 0.65;
  Matrix b(3, 3);
  b << 0.5, 0.4, 0.1, 0.1, 0.6, 0.3, 0.3, 0.2, 0.5;
  Matrix c(5, 5);  // a lazy ring: slow mixing
  c.setZero();
  for (int i = 0; i < 5; ++i) {
    c(i, i) = 0.6;
    c(i, (i + 1) % 5) = 0.3;
    c(i, (i + 4) % 5) = 0.1;
  }
  chains = {a, b, c};
  for (size_t k = 0; k < chains.size(); ++k) {
    const Vector exact = exact_beta_finite_chain(chains[k], 10);
    MixingOptions o;
    o.bootstrap = 0;
    const MixingEstimate e = estimate_mixing(chain_path(chains[k], 100000, 7 + k), o);
    EXPECT_TRUE(e.finite);
    for (int l = 0; l < 10; ++l) EXPECT_NEAR(e.beta(l), exact(l), 0.02) << "chain " << k << " lag " << l + 1;
  }
}

TEST(Mixing, HistogramEstimatorRecoversTwoGaussianAr1) {
  for (double phi : {0.5, 0.8}) {
    MixingOptions o;
    o.bootstrap = 0;
    o.real = RealEstimator::histogram;
    const MixingEstimate e = estimate_mixing(ar1_path(phi, 100000, 3), o);
    EXPECT_FALSE(e.finite);
    EXPECT_EQ(e.bins, 17);  // ⌊(10⁵)^{1/4}⌋
    for (int l = 0; l < 10; ++l) EXPECT_NEAR(e.beta(l), exact_beta_gaussian_ar1(phi, l + 1), 0.05) << phi << " lag " << l + 1;
  }
}

TEST(Mixing, RateFitAndBootstrap) {
  Vector b(6);
  for (int a = 1; a <= 6; ++a) b(a - 1) = 0.5 * std::exp(-0.3 * a);
  const RateFit f = fit_exponential_rate(b, 0.0);
  EXPECT_NEAR(f.beta0, 0.5, 1e-12);
  EXPECT_NEAR(f.beta1, 0.3, 1e-12);
  EXPECT_EQ(f.lags_used, 6);
  EXPECT_EQ(fit_exponential_rate(b, 1.0).lags_used, 0);  // all under the floor
  // Two-state chain: the fitted rate is −log|λ|, and the bootstrap interval covers it.
  Matrix P(2, 2);
  P << 0.8, 0.2, 0.35, 0.65;
  MixingOptions o;
  o.bootstrap = 100;
  o.max_lag = 6;
  const MixingEstimate e = estimate_mixing(chain_path(P, 100000, 11), o);
  const double rate = -std::log(0.45);
  EXPECT_GT(e.fit.lags_used, 2);
  EXPECT_NEAR(e.fit.beta1, rate, 0.25);
  EXPECT_LE(e.beta1_low, e.fit.beta1 + 1e-12);
  EXPECT_GE(e.beta1_high, e.fit.beta1 - 1e-12);
  for (int l = 0; l < 6; ++l) {
    EXPECT_LE(e.ci_low(l), e.ci_high(l));
    EXPECT_LT(e.ci_high(l) - e.ci_low(l), 0.05);
  }
}

// With a bootstrap the descriptive fit is of the bias-corrected β̃ over the lags whose interval
// excludes 0: on AR(1) at n = 10⁴ the raw extrapolated β̂ lies under twice its noise floor at every
// lag (no fit), while β̃ is fitted over the lags that the intervals separate from 0.
TEST(Mixing, TheFitDescribesTheBiasCorrectedEstimates) {
  MixingOptions o;
  o.max_lag = 4;
  o.bootstrap = 100;
  const Matrix path = ar1_path(0.5, 10000, 12);
  const MixingEstimate e = estimate_mixing(path, o);
  std::vector<int> used;
  for (int a = 0; a < 4; ++a)
    if (e.ci_low(a) > 0) used.push_back(a);
  ASSERT_GE(used.size(), 2u);
  const RateFit f = fit_exponential_rate_over(e.beta_corrected, used);
  EXPECT_EQ(e.fit.lags_used, static_cast<int>(used.size()));
  EXPECT_DOUBLE_EQ(e.fit.beta1, f.beta1);
  EXPECT_DOUBLE_EQ(e.fit.beta0, f.beta0);
  EXPECT_LT(e.beta1_low, e.beta1_high);
  o.bootstrap = 0;
  EXPECT_EQ(estimate_mixing(path, o).fit.lags_used, 0);  // the raw β̂ under twice the floor
  Vector b(3);
  b << 0.5, 0.2, 0.1;
  EXPECT_DOUBLE_EQ(fit_exponential_rate_over(b, {0, 1, 2}).beta1, fit_exponential_rate(b, 0.0).beta1);
  EXPECT_DOUBLE_EQ(fit_exponential_rate_over(b, {1}).beta1, -std::log(0.2) / 2);  // one lag: through β̄₀ = 1
  EXPECT_EQ(fit_exponential_rate_over(b, {}).lags_used, 0);
}

TEST(Mixing, VectorPathAndBadInput) {
  // A vector path whose two columns encode one finite chain gives the scalar chain's estimate.
  Matrix P(2, 2);
  P << 0.8, 0.2, 0.35, 0.65;
  const Matrix x = chain_path(P, 20000, 5);
  Matrix xy(x.rows(), 2);
  xy.col(0) = x.col(0);
  xy.col(1) = 10.0 * x.col(0).array() + 1.0;
  MixingOptions o;
  o.bootstrap = 0;
  const Vector one = estimate_mixing(x, o).beta, two = estimate_mixing(xy, o).beta;
  for (int l = 0; l < 10; ++l) EXPECT_DOUBLE_EQ(one(l), two(l));
  EXPECT_THROW(estimate_mixing(Matrix(0, 1), o), InputError);
  Matrix bad = x;
  bad(10, 0) = std::nan("");
  EXPECT_THROW(estimate_mixing(bad, o), InputError);
  EXPECT_THROW(estimate_mixing(x.topRows(20), o), InputError);  // too short for lag 10
}

// Episodes of `len` steps of the chain P, each started from `start` (the stationary law when empty),
// one after another: the path and its labels.
std::pair<Matrix, std::vector<long>> episodes_path(const Matrix& P, long episodes, long len, const Vector& start, std::uint64_t seed) {
  Rng rng(seed);
  const Vector law = start.size() ? start : stationary_distribution(P);
  std::discrete_distribution<int> first(law.data(), law.data() + law.size());
  std::vector<std::discrete_distribution<int>> rows;
  for (Index i = 0; i < P.rows(); ++i) {
    const Vector r = P.row(i).transpose();
    rows.emplace_back(r.data(), r.data() + r.size());
  }
  Matrix path(episodes * len, 1);
  std::vector<long> label;
  for (long e = 0; e < episodes; ++e) {
    int x = first(rng);
    for (long t = 0; t < len; ++t, x = rows[static_cast<size_t>(x)](rng)) {
      path(e * len + t, 0) = x;
      label.push_back(e);
    }
  }
  return {path, label};
}

// Episodes of 20 steps restarting from the stationary law: treated as one path, β̂(a) estimates
// (20 − a)/20 · β(a) (a pair across a restart is independent); within episodes, β(a) itself, and the
// intervals of both bootstraps cover it. A restart from one state is flagged as non-stationary.
TEST(Mixing, EpisodesArePairedWithinThemselves) {
  Matrix P(3, 3);
  P << 0.9, 0.07, 0.03, 0.05, 0.9, 0.05, 0.03, 0.07, 0.9;
  const Vector exact = exact_beta_finite_chain(P, 10);
  ASSERT_GT(exact(9), 0.1);
  const auto [path, label] = episodes_path(P, 5000, 20, Vector(), 3);
  MixingOptions o;
  o.bootstrap = 200;
  const MixingEstimate one = estimate_mixing(path, o), within = estimate_mixing(path, o, label);
  EXPECT_EQ(one.segments, 1);
  EXPECT_EQ(within.segments, 5000);
  for (int a = 1; a <= 10; ++a) {
    EXPECT_NEAR(one.beta(a - 1), (20.0 - a) / 20.0 * exact(a - 1), 0.015) << a;
    EXPECT_NEAR(within.beta(a - 1), exact(a - 1), 0.015) << a;
  }
  EXPECT_LT(one.beta(9), exact(9) - 0.04);  // lag 10: half the pairs cross a restart
  for (MixingInterval interval : {MixingInterval::chain, MixingInterval::basic}) {
    o.interval = interval;
    const MixingEstimate e = estimate_mixing(path, o, label);
    EXPECT_EQ(e.interval, interval);
    int covered = 0;
    for (int a = 0; a < 10; ++a) covered += e.ci_low(a) <= exact(a) && exact(a) <= e.ci_high(a);
    EXPECT_GE(covered, 8) << to_string(interval);
  }
  EXPECT_GT(within.stationarity.p_value, 0.01);
  EXPECT_TRUE(within.stationarity.episodes);
  Vector from0 = Vector::Zero(3);
  from0(0) = 1.0;
  const auto [drift, drift_label] = episodes_path(P, 5000, 20, from0, 4);
  const MixingEstimate d = estimate_mixing(drift, o, drift_label);
  EXPECT_LT(d.stationarity.p_value, 0.01);
  EXPECT_EQ(d.stationarity.pieces, 5000);
  // Labels not one per row; episodes too short for the largest lag.
  EXPECT_THROW(estimate_mixing(path, o, std::vector<long>(10, 0)), InputError);
  std::vector<long> short_label(label.size());
  for (size_t t = 0; t < short_label.size(); ++t) short_label[t] = static_cast<long>(t / 10);
  EXPECT_THROW(estimate_mixing(path, o, short_label), InputError);
  o.max_lag = 5;  // 10 steps hold a pair at lag 5 and no more
  EXPECT_EQ(estimate_mixing(path, o, short_label).segments, 10000);
}

// A stationary path cut into pieces has a p-value of the sign-flip test that is not small; a path
// whose second half drifts has one near 1/(B + 1).
TEST(Mixing, StationarityTestOfOnePath) {
  Matrix P(2, 2);
  P << 0.8, 0.2, 0.35, 0.65;
  const Matrix x = chain_path(P, 20000, 9);
  std::vector<long> sym(static_cast<size_t>(x.rows()));
  for (size_t t = 0; t < sym.size(); ++t) sym[t] = static_cast<long>(x(static_cast<Index>(t), 0));
  const StationarityTest s = test_stationarity(sym, {{0, 20000}}, 999, 1);
  EXPECT_FALSE(s.episodes);
  EXPECT_EQ(s.pieces, kMinPieces);
  EXPECT_GT(s.p_value, 0.01);
  std::vector<long> drift = sym;  // within every piece, the second half all 1
  for (long piece = 0; piece < kMinPieces; ++piece)
    for (long t = piece * 1000 + 500; t < (piece + 1) * 1000; ++t) drift[static_cast<size_t>(t)] = 1;
  EXPECT_NEAR(test_stationarity(drift, {{0, 20000}}, 999, 1).p_value, 0.001, 1e-12);
  EXPECT_EQ(test_stationarity(sym, {{0, 20000}}, 999, 1).p_value, s.p_value);  // the seed fixes it
}

// --test-rate on the two-state chain, whose β(a) = 2π₀π₁ |λ|^a exactly: at the true rate (H₀ on its
// boundary at every lag) the test rejects at about its level over independent paths; at a faster
// rate than the chain's it rejects; bad nulls are refused.
TEST(Mixing, RateTestOfTheExponentialAssumption) {
  Matrix P(2, 2);
  P << 0.8, 0.2, 0.35, 0.65;
  const Vector pi = stationary_distribution(P);
  const MixingRateNull truth{2 * pi(0) * pi(1), -std::log(0.45), 1.0};
  MixingOptions o;
  o.max_lag = 4;
  o.bootstrap = 200;
  int rejected = 0;
  const int paths = 60;
  for (int k = 0; k < paths; ++k) {
    o.seed = 100 + k;
    o.test_rate = truth;
    const MixingEstimate e = estimate_mixing(chain_path(P, 20000, 1000 + k), o);
    ASSERT_TRUE(e.rate_test.run);
    rejected += e.rate_test.p_value < 0.05;
    EXPECT_EQ(e.rate_test.p_value >= 0.05, e.rate_test.rate_upper >= truth.b) << k;  // the test and its dual bound agree
    if (k == 0) {
      o.test_rate = MixingRateNull{truth.beta0, 1.5 * truth.b, 1.0};  // faster than the chain mixes
      EXPECT_LT(estimate_mixing(chain_path(P, 20000, 1000), o).rate_test.p_value, 0.01);
    }
  }
  std::printf("two-state chain at its own rate: rejected %d of %d paths at 5 %%\n", rejected, paths);
  EXPECT_LE(rejected, 9) << rejected << " of " << paths;  // nominal 3; a binomial(60, 0.05) exceeds 9 with p < 0.002
  EXPECT_THROW(parse_mixing_rate_null("1,2"), ConfigError);
  EXPECT_THROW(parse_mixing_rate_null("0,1,1"), ConfigError);
  EXPECT_THROW(parse_mixing_rate_null("1,x,1"), ConfigError);
  EXPECT_EQ(parse_mixing_rate_null("0.5,0.2,1").b, 0.2);
}

// test_mixing_rate on synthetic replicates whose bias differs by lag (0 at lags 1-2, 5 and 10 sd at
// lags 3, 4, as the plug-in's noise bias grows where β is small): β̂ = β + bias + s z, the replicates
// world + bias + s z*. With H₀ on its boundary at every lag the test rejects at about its nominal
// 5 %. With H₀ on its boundary at lag 1 only (β 1 sd below the bound at lags 2-4, as on AR(1)) the
// max-t test is conservative, but lag 1 still decides: uncentred replicates let lag 4's bias set the
// critical value and the test rejected in 12 of the 2000 trials (AR(1)'s size near 0).
int rate_test_rejections(double gap_sd, int trials) {
  const int L = 4, R = 200;
  const MixingRateNull null{0.5, 0.4, 1.0};
  const double s = 0.004;
  Vector world(L), bias(L);
  for (int a = 0; a < L; ++a) world(a) = null.beta0 * std::exp(-null.b * (a + 1)) - (a > 0 ? gap_sd * s : 0.0);
  bias << 0.0, 0.0, 5 * s, 10 * s;
  Rng rng(21);
  std::normal_distribution<double> z;
  int rejected = 0;
  for (int k = 0; k < trials; ++k) {
    Vector beta(L);
    for (int a = 0; a < L; ++a) beta(a) = world(a) + bias(a) + s * z(rng);
    std::vector<Vector> reps(R, Vector(L));
    for (Vector& r : reps)
      for (int a = 0; a < L; ++a) r(a) = world(a) + bias(a) + s * z(rng);
    rejected += test_mixing_rate(reps, world, beta, null, 0.95).p_value < 0.05;
  }
  return rejected;
}

TEST(Mixing, RateTestCentresTheReplicatesAtEveryLag) {
  const int boundary = rate_test_rejections(0.0, 600);
  EXPECT_GE(boundary, 12) << boundary << " of 600";  // nominal 30; binomial(600, 0.05) is outside [12, 52] with p < 0.001
  EXPECT_LE(boundary, 52) << boundary << " of 600";
  // One lag on the boundary: about P(z > the 95 % point of a max of four) ≈ 1.7 %, 34 of 2000.
  const int one_lag = rate_test_rejections(1.0, 2000);
  EXPECT_GE(one_lag, 18) << one_lag << " of 2000";  // uncentred: 12
  EXPECT_LE(one_lag, 100) << one_lag << " of 2000";
}

// The progress callback (check mixing's bar) sees every bootstrap replicate once, one call at a
// time, for both bootstraps, and leaves the estimate as it is.
TEST(Mixing, ProgressSeesEveryReplicate) {
  Matrix P(2, 2);
  P << 0.8, 0.2, 0.35, 0.65;
  const Matrix x = chain_path(P, 5000, 9);
  for (MixingInterval interval : {MixingInterval::chain, MixingInterval::basic}) {
    MixingOptions o;
    o.bootstrap = 40;
    o.interval = interval;
    const MixingEstimate plain = estimate_mixing(x, o);
    std::vector<long> seen;
    o.progress = [&](long done, long total) {
      EXPECT_EQ(total, 40);
      seen.push_back(done);
    };
    const MixingEstimate reported = estimate_mixing(x, o);
    ASSERT_EQ(seen.size(), 40u);
    EXPECT_EQ(seen.back(), 40);
    EXPECT_EQ(reported.ci_low, plain.ci_low);
  }
}

}  // namespace
}  // namespace apibrm::theory
