// Reference controllers (theory_checks/reference_controllers.h), with known answers: LQR balances
// the cart-pole from θ = 0.1 and the bicycle from rest for the evaluation caps; grid value iteration
// (a coarse grid) brings the car to the top from (−0.5, 0) and balances the pendulum from upright,
// while from (0.5, 0.5), leaning and falling away, the pendulum falls within a second under it;
// a domain without a controller and an unknown kind are refused with ConfigError.
#include <gtest/gtest.h>

#include "core/domains/registry.h"
#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "theory_checks/reference_controllers.h"

namespace apibrm::theory {
namespace {

EvaluationResult score(const std::string& domain, const State& s0, long steps, ReferenceSettings settings = {}) {
  Config c = Config::defaults();
  c.set("domain.name=\"" + domain + "\"");
  Rng rng(3);
  const ReferenceController ref = make_reference(c, settings, rng);
  const auto d = make_domain(domain, c.domain_params());
  EvaluationOptions o;
  o.initial_states = {s0};
  o.runs_per_state = 2;
  o.max_steps = steps;
  return evaluate_policy(*d, GreedyPolicy(ref.q, d->num_actions()), o, {1, 0});
}

TEST(ReferenceControllers, LqrBalancesTheCartPoleAndTheBicycle) {
  EXPECT_EQ(score("cart_pole", (State(4) << 0.1, 0, 0, 0).finished(), 3000).survived_fraction, 1.0);
  State bike = State::Zero(7);
  bike(4) = 1.5707963267948966;
  EXPECT_EQ(score("bicycle_balance", bike, 2000).survived_fraction, 1.0);
}

TEST(ReferenceControllers, GridValueIterationOnTheCarAndThePendulum) {
  ReferenceSettings coarse;
  coarse.nodes = {81, 81};
  EXPECT_EQ(score("car_on_hill", (State(2) << -0.5, 0).finished(), 300, coarse).goal_fraction, 1.0);
  coarse.draws = 5;
  EXPECT_EQ(score("inverted_pendulum", State::Zero(2), 3000, coarse).survived_fraction, 1.0);
  const EvaluationResult lost = score("inverted_pendulum", (State(2) << 0.5, 0.5).finished(), 3000, coarse);
  EXPECT_EQ(lost.survived_fraction, 0.0);
  EXPECT_LT(lost.mean_steps, 10.0);  // 1 s at dt = 0.1 s
}

TEST(ReferenceControllers, RefusedWithANamedReason) {
  EXPECT_THROW(score("chain_walk", State::Constant(1, 1), 10), ConfigError);
  EXPECT_THROW(parse_reference_kind("pid"), ConfigError);
  ReferenceSettings lqr;
  lqr.kind = ReferenceKind::lqr;
  EXPECT_THROW(score("car_on_hill", State::Zero(2), 10, lqr), ConfigError);
}

}  // namespace
}  // namespace apibrm::theory
