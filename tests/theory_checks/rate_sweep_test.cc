// The rate sweep (theory_checks/rate_sweep.h): on chain walk the residuals are exact and positive,
// the loss is measured, C follows the λ_n rule, and the sweep is reproducible; on a continuous
// domain without a reference grid the loss is not measured; options and boxes are validated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

Config circle_config() {
  Config c = Config::defaults();
  c.set("domain.name=circle");
  c.set("domain.reward_terms=100");
  c.set("kernel.type=periodic");
  c.set("kernel.b=2");
  c.set("svr.C=10");
  c.set("api.iterations=2");
  return c;
}

// On the circle with the periodic kernel every quantity is exact: the residual, the evaluation
// error and the loss. (I − γP^{π₀}) maps Q̂ − Q^{π₀} to the residual and ‖P^{π₀} f‖_{2,ν} ≤ √|A| ‖f‖_{2,ν}
// (ν uniform and invariant, π₀ one action), so residual ≤ (1 + γ√|A|) q_error.
TEST(RateSweep, CircleIsExact) {
  RateSweepOptions o = small();
  o.c_rule = "lambda";  // α = 1/b and ‖Q^{π₀}‖²_H from the truth
  const RateSweep s = rate_sweep(circle_config(), o);
  EXPECT_TRUE(s.circle);
  EXPECT_TRUE(s.exact());
  EXPECT_EQ(s.alpha, 0.5);
  EXPECT_GT(s.h_norm2, 0.0);
  ASSERT_EQ(s.rows.size(), 9u);
  for (const RateRow& r : s.rows) {
    EXPECT_GT(r.residual, 0.0);
    EXPECT_EQ(r.residual_half, 0.0);
    EXPECT_LE(r.residual, (1.0 + 0.9 * std::sqrt(3.0)) * r.q_error + 1e-12);
    EXPECT_GE(r.loss, 0.0);
    EXPECT_NEAR(r.C, 1.0 / (2.0 * r.n * std::pow(1.0 / (r.n * s.h_norm2), 1.0 / 2.0)), 1e-12 * r.C);
  }
  EXPECT_FALSE(std::isnan(s.q_error_fit[0]));
  EXPECT_FALSE(std::isnan(s.loss_fit[0]));
  // The analyses: residual, loss, q_error (norms), then the residual's and q_error's squares; the
  // norms' slopes are the fits, the squares' about twice them (Jensen aside), 2 local slopes each.
  ASSERT_EQ(s.analyses.size(), 5u);
  EXPECT_EQ(s.analyses[0].fit, s.residual_fit);
  EXPECT_EQ(s.analyses[3].power, 2);
  EXPECT_EQ(s.analyses[3].quantity, s.analyses[0].quantity);
  EXPECT_NEAR(s.analyses[3].fit[0], 2 * s.analyses[0].fit[0], 0.5 * std::abs(s.analyses[0].fit[0]) + 0.05);
  for (const RateAnalysis& a : s.analyses) EXPECT_EQ(a.local.size(), 2u);
  RateSweepOptions grid = small();
  grid.reference = GridSpec{Vector::Zero(1), Vector::Ones(1), {11}};
  EXPECT_THROW(rate_sweep(circle_config(), grid), ConfigError);  // its own Q* is exact
  Config von_mises = circle_config();
  von_mises.set("domain.init_concentration=4");  // the data's law is then not the uniform ν it measures under
  EXPECT_THROW(rate_sweep(von_mises, small()), ConfigError);
}

// --epsilon-rule sqrt: ε_n = svr.epsilon·√(100/n) on every row; fixed: svr.epsilon.
TEST(RateSweep, EpsilonRule) {
  RateSweepOptions o = small();
  o.epsilon_rule = "sqrt";
  Config c = Config::defaults();
  c.set("svr.epsilon=0.2");
  for (const RateRow& r : rate_sweep(c, o).rows) EXPECT_DOUBLE_EQ(r.epsilon, 0.2 * std::sqrt(100.0 / static_cast<double>(r.n)));
  for (const RateRow& r : rate_sweep(c, small()).rows) EXPECT_EQ(r.epsilon, 0.2);
  o.epsilon_rule = "linear";
  EXPECT_THROW(o.validate(), ConfigError);
}

// The chain walk's λ_n sweep to 51 200 (docs/results/chain_walk_rate): a slope near −0.5 over the
// whole range, but not a power law on any range of three or more sizes.
TEST(RateSweep, ChainWalkLambdaSweepIsNotAPowerLaw) {
  const Config c = Config::from_file(std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/chain_walk_8.toml");
  RateSweepOptions o;
  o.n_min = 100;
  o.n_max = 51200;
  o.reps = 20;
  o.bootstrap = 0;
  o.c_rule = "lambda";
  o.alpha = 0.5;
  const RateSweep s = rate_sweep(c, o);
  const RateAnalysis& r = s.analyses.front();
  EXPECT_NEAR(r.fit[0], -0.48, 0.03);
  EXPECT_LT(r.law.p_value, 1e-6);
  EXPECT_TRUE(std::isnan(r.from));
  double lo = 0, hi = -10;
  for (const LocalSlope& l : r.local) lo = std::min(lo, l.slope), hi = std::max(hi, l.slope);
  EXPECT_LT(lo, -1.0);
  EXPECT_GT(hi, -0.2);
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

// With M next-state draws the n·M transitions share the λ_n objective: C = 1/(2nMλ_n), so that each
// merged (s, a) sample's box M·C is 1/(2nλ_n).
TEST(RateSweep, LambdaRuleCountsTheDraws) {
  RateSweepOptions o = small();
  o.c_rule = "lambda";
  Config c = circle_config();
  c.set("sampling.next_state_draws=4");
  c.set("api.iterations=1");
  const RateSweep s = rate_sweep(c, o);
  for (const RateRow& r : s.rows) {
    const double lambda = std::pow(1.0 / (static_cast<double>(r.n) * s.h_norm2), 0.5);
    EXPECT_NEAR(r.C, 1.0 / (2.0 * 4.0 * static_cast<double>(r.n) * lambda), 1e-12 * r.C);
  }
}

// sampling.next_state = "expectation" (DEVIATIONS T15): without the single-sample bias the residual
// falls far below the one-sample loss's at the same n, λ_n and ε (n = 800, ε = 1e-5, 100 reward
// terms: measured 0.0095, 0.0086, 0.0084 against 0.134, 0.123, 0.122 on the sweep's seeds).
TEST(RateSweep, ExactExpectationRemovesTheSingleSampleFloor) {
  RateSweepOptions o = small();
  o.c_rule = "lambda";
  o.n_min = o.n_max = 800;
  Config c = circle_config();
  c.set("api.iterations=1");
  c.set("svr.epsilon=1e-5");
  const RateSweep sampled = rate_sweep(c, o);
  c.set("sampling.next_state=expectation");
  const RateSweep exact = rate_sweep(c, o);
  ASSERT_EQ(exact.rows.size(), sampled.rows.size());
  for (size_t i = 0; i < exact.rows.size(); ++i) {
    EXPECT_EQ(exact.rows[i].C, sampled.rows[i].C);
    EXPECT_LT(exact.rows[i].residual, 0.25 * sampled.rows[i].residual) << "rep " << i;
    std::printf("n 800 rep %zu: residual %.4g sampled, %.4g exact\n", i, sampled.rows[i].residual, exact.rows[i].residual);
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
  o.c_rule = "lambda";  // without alpha: valid options, refused by a domain whose α is unknown
  EXPECT_NO_THROW(o.validate());
  o.n_max = 200;
  EXPECT_THROW(rate_sweep(Config::defaults(), o), ConfigError);
  o.alpha = 1.5;
  EXPECT_THROW(o.validate(), ConfigError);
  EXPECT_THROW(parse_grid_box("0:1", 2, "inverted_pendulum", 11), ConfigError);
  EXPECT_THROW(parse_grid_box("1:0,0:1", 2, "inverted_pendulum", 11), ConfigError);
  const GridSpec g = parse_grid_box("-1.5:1.5,-12:12", 2, "inverted_pendulum", 11);
  EXPECT_EQ(g.nodes, (std::vector<int>{11, 11}));
  EXPECT_EQ(g.lo(0), -1.5);
}

}  // namespace
}  // namespace apibrm::theory
