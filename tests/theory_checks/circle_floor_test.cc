// The single-sample floor of the circle testbed (theory_checks/circle_floor.h): each row is its
// population problem at λ, whatever the quadrature's size. The expectation row has one law-point
// sample per (x_i, a), so its box is 1/(2 S A λ) and its minimiser cannot depend on the number of
// Gaussian nodes the one-sample row uses; the one-sample row weighs each of its S A M samples by
// 1/(S A M).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/config.h"
#include "theory_checks/circle_floor.h"

namespace apibrm::theory {
namespace {

Config small_circle() {
  Config c = Config::from_file(std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/checks/circle.toml");
  c.set("domain.reward_terms=50");
  return c;
}

TEST(CircleFloor, EachRowIsThePopulationProblemAtLambda) {
  constexpr int kStates = 16, kActions = 3;
  const auto few = circle_floor(small_circle(), 400, kStates, 2), many = circle_floor(small_circle(), 400, kStates, 6);
  ASSERT_EQ(few.size(), 2u);
  ASSERT_EQ(many.size(), 2u);
  EXPECT_EQ(few[0].next_states, "one sample");
  EXPECT_EQ(few[1].next_states, "expectation");
  const double lambda = few[0].lambda;
  EXPECT_GT(lambda, 0.0);
  EXPECT_EQ(many[1].lambda, lambda);
  EXPECT_NEAR(2.0 * kStates * kActions * 2 * lambda * few[0].C, 1.0, 1e-12);
  EXPECT_NEAR(2.0 * kStates * kActions * 6 * lambda * many[0].C, 1.0, 1e-12);
  EXPECT_NEAR(2.0 * kStates * kActions * lambda * few[1].C, 1.0, 1e-12);
  // The expectation row ignores the nodes: the same problem, the same minimiser.
  EXPECT_EQ(few[1].C, many[1].C);
  EXPECT_NEAR(few[1].residual, many[1].residual, 1e-9 * few[1].residual);
  EXPECT_NEAR(few[1].q_error, many[1].q_error, 1e-9 * few[1].q_error);
  // The one-sample rows are the biased problem: far above the expectation's residual.
  EXPECT_GT(few[0].residual, 3.0 * few[1].residual);
  EXPECT_GT(many[0].residual, 3.0 * many[1].residual);
}

TEST(CircleFloor, BadSizesAreRefused) {
  EXPECT_THROW(circle_floor(small_circle(), 0, 16, 2), std::invalid_argument);
  EXPECT_THROW(circle_floor(small_circle(), 400, 4, 2), std::invalid_argument);
  EXPECT_THROW(circle_floor(small_circle(), 400, 16, 1), std::invalid_argument);
}

}  // namespace
}  // namespace apibrm::theory
