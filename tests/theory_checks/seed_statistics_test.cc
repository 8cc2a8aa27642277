// theory_checks/seed_statistics.h against scipy (the values below are scipy.stats.mannwhitneyu's U/(NM)
// and scipy.stats.trim_mean(v, 0.25), rliable's IQM, on the same vectors), the bootstrap intervals'
// coverage of a known P(X > Y) = Φ(δ/√2), and the success summary of bimodal seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "theory_checks/seed_statistics.h"

namespace apibrm::theory {
namespace {

const std::vector<double> kPendulumLike{0.74, 0.76, 0.0, 0.75, 0.73, 0.77, 0.75, 0.74, 0.76, 0.72};
const std::vector<double> kBaseline{0.70, 0.71, 0.69, 0.72, 0.70, 0.68, 0.73, 0.70, 0.71, 0.69};

TEST(SeedStatistics, AgreeWithScipy) {
  EXPECT_DOUBLE_EQ(probability_of_improvement(kPendulumLike, kBaseline), 0.88);
  EXPECT_DOUBLE_EQ(probability_of_improvement({1, 2, 2, 3}, {2, 2, 1}), 0.625);  // ties count ½
  EXPECT_DOUBLE_EQ(probability_of_improvement(kPendulumLike, kBaseline) + probability_of_improvement(kBaseline, kPendulumLike), 1.0);
  EXPECT_NEAR(interquartile_mean(kPendulumLike), 0.745, 1e-15);  // the failed seed is trimmed
  EXPECT_DOUBLE_EQ(interquartile_mean({1, 2, 3, 4, 5, 6, 7}), 4.0);
  EXPECT_DOUBLE_EQ(interquartile_mean({3, 1, 2, 10, 4, 5, 6, 7, 8, 9, 100}), 6.0);
}

TEST(SeedStatistics, ProbabilityOfImprovementIntervalCovers) {
  // X ~ N(δ, 1), Y ~ N(0, 1): P(X > Y) = Φ(δ/√2) = 0.760 at δ = 1. 10 seeds each, as the study has.
  const double truth = 0.5 * std::erfc(-1.0 / std::sqrt(2.0) / std::sqrt(2.0));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  int covered = 0;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(10), y(10);
    for (double& v : x) v = 1.0 + g(rng);
    for (double& v : y) v = g(rng);
    const BootstrapEstimate e = probability_of_improvement_interval(x, y, 500, static_cast<std::uint64_t>(t));
    EXPECT_LE(e.low, e.value);
    EXPECT_LE(e.value, e.high);
    covered += e.low <= truth && truth <= e.high;
  }
  EXPECT_GE(covered, 0.88 * trials);  // a percentile bootstrap of 10 + 10 seeds: near, not at, 0.95
  const BootstrapEstimate a = probability_of_improvement_interval(kPendulumLike, kBaseline, 1000, 9);
  const BootstrapEstimate b = probability_of_improvement_interval(kPendulumLike, kBaseline, 1000, 9);
  EXPECT_EQ(a.low, b.low);  // the same seed, the same interval
  EXPECT_EQ(a.high, b.high);
}

TEST(SeedStatistics, InterquartileMeanIntervalHoldsItsValue) {
  const BootstrapEstimate e = interquartile_mean_interval(kPendulumLike, 1000, 2);
  EXPECT_NEAR(e.value, 0.745, 1e-15);
  EXPECT_LE(e.low, e.value);
  EXPECT_GE(e.high, e.value);
  EXPECT_GT(e.low, 0.5);  // the one failed seed cannot pull the IQM down as it does the mean (0.672)
}

TEST(SeedStatistics, SuccessSummaryOfBimodalSeeds) {
  const SuccessSummary s = success_summary(kPendulumLike, 0.5);
  EXPECT_EQ(s.successes, 9);
  EXPECT_EQ(s.seeds, 10);
  EXPECT_NEAR(s.low, 0.5549839, 1e-6);  // Clopper-Pearson for 9 of 10
  EXPECT_NEAR(s.high, 0.9974714215, 1e-9);
  EXPECT_NEAR(s.success_mean, 0.74666666666666, 1e-12);
  EXPECT_TRUE(std::isnan(success_summary({0.0, 0.1}, 0.5).success_mean));
  EXPECT_THROW(success_summary({}, 0.5), InputError);
  EXPECT_THROW(probability_of_improvement({1.0, NAN}, {0.0}), InputError);
  EXPECT_THROW(interquartile_mean_interval({1.0, 2.0}, 10), ConfigError);
}

}  // namespace
}  // namespace apibrm::theory
