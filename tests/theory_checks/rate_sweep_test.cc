// The rate sweep (theory_checks/rate_sweep.h): on chain walk the residuals are exact and positive,
// the loss is measured, C follows the λ_n rule, and the sweep is reproducible; on a continuous
// domain without a reference grid the loss is not measured; options and boxes are validated.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "theory_checks/rate_sweep.h"

namespace apibrm::theory {
namespace {

RateSweepOptions small() {
  RateSweepOptions o;
  o.n_min = 40;
  o.n_max = 160;
  o.reps = 3;
  o.bootstrap = 20;
  return o;
}

TEST(RateSweep, ChainWalk) {
  const RateSweep s = rate_sweep(Config::defaults(), small());
  EXPECT_TRUE(s.finite);
  EXPECT_EQ(s.n, (std::vector<double>{40, 80, 160}));
  ASSERT_EQ(s.rows.size(), 9u);
  int positive = 0;
  for (const RateRow& r : s.rows) {
    // 0 only when β = 0 fits exactly: n = 80, rep 2 visits interior states only (every r = 1,
    // Q̂ ≡ b = 10 solves Q = 1 + γQ)
    EXPECT_GE(r.residual, 0.0);
    positive += r.residual > 0 ? 1 : 0;
    EXPECT_EQ(r.residual_half, 0.0);  // exact
    EXPECT_FALSE(std::isnan(r.loss));
    EXPECT_EQ(r.C, 1.0);
  }
  EXPECT_GE(positive, 8);
  EXPECT_GT(s.h_norm2, 0.0);
  EXPECT_FALSE(std::isnan(s.residual_fit[0]));
  const RateSweep again = rate_sweep(Config::defaults(), small());
  EXPECT_EQ(again.residual_fit, s.residual_fit);
}

TEST(RateSweep, LambdaRuleSetsC) {
  RateSweepOptions o = small();
  o.c_rule = "lambda";
  o.alpha = 0.5;
  const RateSweep s = rate_sweep(Config::defaults(), o);
  for (const RateRow& r : s.rows) {
    const double lambda = std::pow(1.0 / (static_cast<double>(r.n) * s.h_norm2), 0.5);
    EXPECT_NEAR(r.C, 1.0 / (2.0 * static_cast<double>(r.n) * lambda), 1e-9 * r.C);
  }
}

TEST(RateSweep, ContinuousWithoutReference) {
  Config c = Config::defaults();
  c.set("domain.name=inverted_pendulum");
  RateSweepOptions o = small();
  o.n_max = 80;
  o.points = 30;
  const RateSweep s = rate_sweep(c, o);
  EXPECT_FALSE(s.finite);
  EXPECT_EQ(s.base.integer("api.iterations"), 1);
  for (const RateRow& r : s.rows) {
    EXPECT_TRUE(std::isnan(r.loss));
    EXPECT_GT(r.residual_half, 0.0);
  }
  EXPECT_TRUE(std::isnan(s.loss_fit[0]));
}

TEST(RateSweep, Validation) {
  RateSweepOptions o;
  o.draws = 1;
  EXPECT_THROW(o.validate(), ConfigError);
  o = RateSweepOptions();
  o.c_rule = "lambda";  // without alpha
  EXPECT_THROW(o.validate(), ConfigError);
  EXPECT_THROW(parse_grid_box("0:1", 2, "inverted_pendulum", 11), ConfigError);
  EXPECT_THROW(parse_grid_box("1:0,0:1", 2, "inverted_pendulum", 11), ConfigError);
  const GridSpec g = parse_grid_box("-1.5:1.5,-12:12", 2, "inverted_pendulum", 11);
  EXPECT_EQ(g.nodes, (std::vector<int>{11, 11}));
  EXPECT_EQ(g.lo(0), -1.5);
}

}  // namespace
}  // namespace apibrm::theory
