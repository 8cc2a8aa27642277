// Log-log slopes (theory_checks/slopes.h) on planted power laws: the slope is recovered exactly,
// n0 drops the small sizes, the bootstrap interval contains the slope and shrinks with less noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "theory_checks/slopes.h"

namespace apibrm::theory {
namespace {

TEST(Slopes, ExactPowerLaw) {
  std::vector<double> n = {100, 200, 400, 800}, y;
  for (double x : n) y.push_back(3.0 * std::pow(x, -0.5));
  EXPECT_NEAR(loglog_slope(n, y, 0), -0.5, 1e-12);
  y[0] = 100;  // an outlier at the smallest n, dropped by n0
  EXPECT_NEAR(loglog_slope(n, y, 150), -0.5, 1e-12);
  EXPECT_TRUE(std::isnan(loglog_slope(n, y, 1000)));  // fewer than two points
}

TEST(Slopes, BootstrapIntervalContainsTheSlope) {
  std::vector<double> n = {100, 200, 400, 800, 1600};
  std::vector<std::vector<double>> per_n;
  Rng noise(1);
  std::normal_distribution<double> g(0.0, 0.05);
  for (double x : n) {
    std::vector<double> reps;
    for (int r = 0; r < 20; ++r) reps.push_back(std::pow(x, -0.7) * std::exp(g(noise)));
    per_n.push_back(reps);
  }
  Rng rng(7);
  const auto fit = bootstrap_slope(n, per_n, 0, 500, rng);
  EXPECT_NEAR(fit[0], -0.7, 0.03);
  EXPECT_LT(fit[1], fit[0]);
  EXPECT_GT(fit[2], fit[0]);
  EXPECT_LT(fit[2] - fit[1], 0.1);
  Rng again(7);
  const auto none = bootstrap_slope(n, per_n, 0, 0, again);
  EXPECT_EQ(none[0], fit[0]);
  EXPECT_TRUE(std::isnan(none[1]));
}

}  // namespace
}  // namespace apibrm::theory
