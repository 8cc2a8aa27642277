// theory_checks/sequential_confirmation.h: the error rate of looking at 10, 20 and 40 seeds, on
// synthetic metrics whose mean is the threshold (every decision is an error), with each correction,
// against the uncorrected looks (which err about twice as often: the test fails if the correction is
// dropped); power where the mean is off the threshold; the betting sequence's coverage on bounded,
// bimodal outcomes like the pendulum's seeds; the cap's report; bad plans.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "theory_checks/sequential_confirmation.h"

namespace apibrm::theory {
namespace {

// The fraction of `trials` sequences of 40 draws that reach a decision under the plan.
template <class Draw>
double decision_rate(const SequentialPlan& plan, double threshold, int trials, Draw draw) {
  std::mt19937_64 rng(20261225);
  int decided = 0;
  std::vector<double> v(static_cast<size_t>(plan.looks.back()));
  for (int t = 0; t < trials; ++t) {
    for (double& x : v) x = draw(rng);
    decided += confirm_sequentially(plan, v, threshold).decision != Side::undecided;
  }
  return static_cast<double>(decided) / trials;
}

TEST(SequentialConfirmation, BonferroniHoldsTheErrorRateWhereNoneDoesNot) {
  std::normal_distribution<double> g(0.7, 0.2);
  const auto draw = [&](std::mt19937_64& r) { return g(r); };
  SequentialPlan plan;  // 10, 20, 40 seeds, alpha 0.05
  const double corrected = decision_rate(plan, 0.7, 20000, draw);
  plan.correction = LookCorrection::none;
  const double uncorrected = decision_rate(plan, 0.7, 20000, draw);
  EXPECT_LE(corrected, 0.05 + 3 * std::sqrt(0.05 * 0.95 / 20000));  // sd of the rate: 0.0015
  EXPECT_GT(corrected, 0.02);                                     // a union bound over correlated looks, not far below
  EXPECT_GT(uncorrected, 0.08);                                   // three looks at 0.05 each
}

TEST(SequentialConfirmation, BettingIsValidOnBimodalSeedOutcomes) {
  // Nine in ten seeds near 0.75, one in ten at 0: the pendulum's confirmation seeds. Mean 0.675.
  std::bernoulli_distribution fails(0.1);
  std::uniform_real_distribution<double> near(0.70, 0.80);
  const auto draw = [&](std::mt19937_64& r) { return fails(r) ? 0.0 : near(r); };
  SequentialPlan plan;
  plan.correction = LookCorrection::betting;
  EXPECT_LE(decision_rate(plan, 0.675, 1500, draw), 0.05 + 3 * std::sqrt(0.05 * 0.95 / 1500));
  EXPECT_GT(decision_rate(plan, 0.4, 500, draw), 0.8);  // and it decides where the mean is 0.275 off
  // The t interval at one look of 10 seeds errs on these outcomes whenever no seed fails (0.9¹⁰ = 0.35):
  // nine values near 0.75 and no spread say "above 0.675" with confidence.
  plan.correction = LookCorrection::none;
  plan.looks = {10};
  EXPECT_GT(decision_rate(plan, 0.675, 20000, draw), 0.25);
}

TEST(SequentialConfirmation, BettingSequenceCoversAtEverySeedAtOnce) {
  std::mt19937_64 rng(7);
  std::bernoulli_distribution b(0.3);
  int missed = 0;
  for (int t = 0; t < 800; ++t) {
    std::vector<double> x(60);
    for (double& v : x) v = b(rng);
    bool ever = false;
    for (const auto& [lo, hi] : betting_sequence(x, 0.05)) ever = ever || lo > 0.3 || hi < 0.3;
    missed += ever;
  }
  EXPECT_LE(missed / 800.0, 0.05);
}

TEST(SequentialConfirmation, DecidesWhenTheMeanIsOffTheThreshold) {
  std::normal_distribution<double> g(0.85, 0.2);
  const auto draw = [&](std::mt19937_64& r) { return g(r); };
  SequentialPlan plan;
  EXPECT_GT(decision_rate(plan, 0.7, 2000, draw), 0.9);
  std::vector<double> v(40, 0.0);
  for (size_t i = 0; i < v.size(); ++i) v[i] = 0.9 + 0.01 * static_cast<double>(i % 3);
  const SequentialVerdict d = confirm_sequentially(plan, v, 0.5);
  EXPECT_EQ(d.decision, Side::above);
  EXPECT_EQ(d.decided_at, 1);
  EXPECT_EQ(d.looks.size(), 1u);  // no further look once decided
}

TEST(SequentialConfirmation, TheCapSaysWhatItCouldDetect) {
  std::vector<double> v(40);
  for (size_t i = 0; i < v.size(); ++i) v[i] = 0.7 + (i % 2 ? 0.1 : -0.1) + 0.001;  // mean 0.701, sd ≈ 0.1
  SequentialPlan plan;
  const SequentialVerdict d = confirm_sequentially(plan, v, 0.7);
  EXPECT_EQ(d.decision, Side::undecided);
  EXPECT_EQ(d.decided_at, 0);
  ASSERT_EQ(d.looks.size(), 3u);
  EXPECT_NEAR(d.cap_half_width, (d.looks[2].high - d.looks[2].low) / 2, 1e-15);
  EXPECT_GT(d.cap_half_width, 0.03);
  EXPECT_GT(d.seeds_needed, 40000);  // (z σ / 0.001)² with z = 2.39, σ = 0.101
  EXPECT_LT(d.seeds_needed, 80000);
}

TEST(SequentialConfirmation, BadPlansAndValuesAreRefused) {
  SequentialPlan plan;
  plan.looks = {10, 10};
  EXPECT_THROW(confirm_sequentially(plan, std::vector<double>(20, 0.5), 0.5), ConfigError);
  plan.looks = {1, 4};
  EXPECT_THROW(confirm_sequentially(plan, std::vector<double>(4, 0.5), 0.5), ConfigError);
  plan.looks = {10, 20};
  const SequentialVerdict part = confirm_sequentially(plan, std::vector<double>(15, 0.5), 0.5);  // undecided at 10; 20 needed
  EXPECT_TRUE(part.pending);
  EXPECT_EQ(part.looks.size(), 1u);
  EXPECT_EQ(part.decision, Side::undecided);
  EXPECT_THROW(look_at(plan, std::vector<double>(15, 0.5), 2, 0.5), InputError);
  plan.correction = LookCorrection::betting;
  EXPECT_THROW(confirm_sequentially(plan, std::vector<double>(20, 1.5), 0.5), InputError);  // outside [0, 1]
  EXPECT_EQ(parse_look_correction("betting"), LookCorrection::betting);
  EXPECT_THROW(parse_look_correction("holm"), ConfigError);
}

}  // namespace
}  // namespace apibrm::theory
