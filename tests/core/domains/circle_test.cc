// The circle (core/domains/circle/circle.h): the reward is the stated Fourier series with |r| ≤ 1
// (its coefficients recovered by exact quadrature), the steps wrap onto [0, 1) with the stated
// drift, the von Mises initial law has its mean and resultant length, and every bad parameter is a
// ConfigError naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/domains/circle/circle.h"
#include "core/domains/registry.h"
#include "core/error.h"

namespace apibrm {
namespace {

Circle circle(Circle::Options o = {}) { return Circle(o); }

TEST(Circle, TheRewardIsItsFourierSeriesAndBounded) {
  Circle::Options o;
  o.reward_terms = 50;
  o.actions = 2;
  const Circle d = circle(o);
  // N-point quadrature is exact for trigonometric polynomials of degree < N/2 (here 50 < 512).
  const int N = 1024;
  for (Action a = 0; a < 2; ++a)
    for (int j : {1, 2, 7, 50}) {
      double c = 0.0, s = 0.0, peak = 0.0;
      for (int k = 0; k < N; ++k) {
        const double x = static_cast<double>(k) / N, r = d.reward(x, a);
        c += 2.0 * r * std::cos(2.0 * std::numbers::pi * j * x) / N;
        s += 2.0 * r * std::sin(2.0 * std::numbers::pi * j * x) / N;
        peak = std::max(peak, std::abs(r));
      }
      EXPECT_NEAR(c, d.cos_coefficients(a)[static_cast<size_t>(j - 1)], 1e-12);
      EXPECT_NEAR(s, d.sin_coefficients(a)[static_cast<size_t>(j - 1)], 1e-12);
      EXPECT_NEAR(std::abs(d.cos_coefficients(a)[static_cast<size_t>(j - 1)]), d.reward_scale() * std::pow(j, -2.0), 1e-15);
      EXPECT_LE(peak, 1.0);
    }
}

TEST(Circle, StepsWrapOntoTheCircleWithTheirDrift) {
  Circle::Options o;
  o.noise = 0.01;
  const Circle d = circle(o);
  EXPECT_DOUBLE_EQ(d.drift_of(0), -0.1);
  EXPECT_DOUBLE_EQ(d.drift_of(1), 0.0);
  EXPECT_DOUBLE_EQ(d.drift_of(2), 0.1);
  Rng rng(3);
  double sin_sum = 0.0, cos_sum = 0.0;
  State s(1);
  for (int t = 0; t < 20000; ++t) {
    s(0) = 0.97;
    const StepResult r = d.step(s, 2, rng);
    ASSERT_GE(r.next_state(0), 0.0);
    ASSERT_LT(r.next_state(0), 1.0);
    EXPECT_FALSE(r.terminal);
    const double move = 2.0 * std::numbers::pi * (r.next_state(0) - 0.97);
    sin_sum += std::sin(move);
    cos_sum += std::cos(move);
  }
  // The circular mean of the displacement is the drift (0.1), through the wrap at 1.
  EXPECT_NEAR(std::atan2(sin_sum, cos_sum) / (2.0 * std::numbers::pi), 0.1, 5e-4);
}

// next_state_law: the mean x + d_a on the circle and the variance noise², which the simulated
// steps reproduce through E cos 2πj(x′ − mean) = e^{−2π²σ²j²} and E sin … = 0 (j = 1, 3).
TEST(Circle, TheNextStateLawIsTheStepsLaw) {
  const Circle d = circle();
  const State s = State::Constant(1, 0.95);
  const auto law = d.next_state_law(s, 2);
  ASSERT_TRUE(law.has_value());
  EXPECT_NEAR(law->mean(0), 0.05, 1e-15);  // 0.95 + 0.1, wrapped
  EXPECT_DOUBLE_EQ(law->variance, 0.05 * 0.05);
  Rng rng(11);
  const int M = 40000;
  for (int j : {1, 3}) {
    double c = 0.0, sn = 0.0;
    for (int t = 0; t < M; ++t) {
      const double u = 2.0 * std::numbers::pi * j * (d.step(s, 2, rng).next_state(0) - law->mean(0));
      c += std::cos(u) / M;
      sn += std::sin(u) / M;
    }
    EXPECT_NEAR(c, std::exp(-2.0 * std::numbers::pi * std::numbers::pi * law->variance * j * j), 4.0 / std::sqrt(M)) << "j " << j;
    EXPECT_NEAR(sn, 0.0, 4.0 / std::sqrt(M)) << "j " << j;
  }
}

TEST(Circle, TheVonMisesInitialLawHasItsMeanAndConcentration) {
  Circle::Options o;
  o.init_concentration = 2.0;
  o.init_mean = 0.9;
  const Circle d = circle(o);
  Rng rng(5);
  double sin_sum = 0.0, cos_sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = d.initial_state(rng)(0);
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sin_sum += std::sin(2.0 * std::numbers::pi * (x - 0.9));
    cos_sum += std::cos(2.0 * std::numbers::pi * (x - 0.9));
  }
  EXPECT_NEAR(std::atan2(sin_sum, cos_sum), 0.0, 0.01);
  // E cos θ = I₁(κ)/I₀(κ) for von Mises(κ).
  EXPECT_NEAR(cos_sum / n, std::cyl_bessel_i(1.0, 2.0) / std::cyl_bessel_i(0.0, 2.0), 0.005);
}

std::string refusal(const DomainParams& p) {
  try {
    make_domain("circle", p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Circle, EveryBadParameterIsRefusedByName) {
  EXPECT_NE(refusal({{"noise", 0.0}}).find("domain.noise"), std::string::npos);
  EXPECT_NE(refusal({{"reward_decay", 0.5}}).find("domain.reward_decay"), std::string::npos);
  EXPECT_NE(refusal({{"actions", 0.0}}).find("domain.actions"), std::string::npos);
  EXPECT_NE(refusal({{"actions", 1.5}}).find("domain.actions"), std::string::npos);
  EXPECT_NE(refusal({{"reward_terms", 0.0}}).find("domain.reward_terms"), std::string::npos);
  EXPECT_NE(refusal({{"gamma", 1.0}}).find("domain.gamma"), std::string::npos);
  EXPECT_NE(refusal({{"drift", -0.1}}).find("domain.drift"), std::string::npos);
  EXPECT_NE(refusal({{"init_mean", 1.0}}).find("domain.init_mean"), std::string::npos);
  EXPECT_NE(refusal({{"reward_seed", 1.5}}).find("domain.reward_seed"), std::string::npos);
  EXPECT_NE(refusal({{"unknown", 1.0}}).find("domain.unknown"), std::string::npos);
  EXPECT_EQ(refusal({}), "");
}

}  // namespace
}  // namespace apibrm
