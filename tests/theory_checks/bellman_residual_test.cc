// Bellman-residual norms: the generative-model estimator against the exact norms on the stochastic
// chain walk (uniform ν). The two-draw U-statistic is unbiased for ‖BR‖²_{2,ν} (the exact value lies
// in its interval) while the naive mean of d² is biased upward by the next-state variance; with many
// draws the L1 and sup estimates approach the exact norms; exact norms of Q^π are zero.
#include <gtest/gtest.h>

#include <random>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/error.h"
#include "tests/support/table_q.h"
#include "theory_checks/bellman_residual.h"

namespace apibrm::theory {
namespace {

using testing_support::TablePolicy;
using testing_support::TableQ;

TEST(BellmanResidual, ExactNormsOfQpiAreZero) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  const TabularPolicy pi = TabularMdp::to_stochastic(DeterministicPolicy(8, 1), 2);
  const ResidualNorms r = bellman_residual(mdp, mdp.evaluate(pi), pi);
  EXPECT_LT(r.sup, 1e-10);
}

TEST(BellmanResidual, GenerativeModelEstimatorMatchesExactNorms) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  Rng rng(5);
  std::uniform_real_distribution<double> u(-1.0, 3.0);
  Matrix q(8, 2);
  for (Index i = 0; i < q.size(); ++i) q.data()[i] = u(rng);
  Matrix pi(8, 2);
  for (Index s = 0; s < 8; ++s) pi.row(s) << 0.3, 0.7;
  const ResidualNorms exact = bellman_residual(mdp, q, pi);
  const TableQ tq(cw, q);
  const TablePolicy tp(cw, pi);
  std::vector<std::pair<State, Action>> points;
  for (int rep = 0; rep < 3000; ++rep)
    for (Index s = 0; s < 8; ++s)
      for (Action a = 0; a < 2; ++a) points.emplace_back(cw.state_of_index(s), a);
  const ResidualEstimate two = estimate_bellman_residual(cw, tq, tp, points, 2, rng);
  EXPECT_NEAR(two.l2_squared, exact.l2 * exact.l2, 3 * two.l2_squared_half);  // unbiased
  EXPECT_GT(two.naive_l2_squared, exact.l2 * exact.l2 + 3 * two.l2_squared_half);  // the double-sampling bias
  EXPECT_GT(two.l2_squared_half, 0.0);
  // Many draws per point: the plug-in L1 and sup norms approach the exact ones.
  std::vector<std::pair<State, Action>> few(points.begin(), points.begin() + 16 * 20);
  const ResidualEstimate many = estimate_bellman_residual(cw, tq, tp, few, 400, rng);
  EXPECT_NEAR(many.l1, exact.l1, 0.05);
  EXPECT_NEAR(many.sup, exact.sup, 0.1);
  EXPECT_NEAR(many.l2, exact.l2, 0.05);
  EXPECT_THROW(estimate_bellman_residual(cw, tq, tp, points, 1, rng), ConfigError);
  EXPECT_THROW(estimate_bellman_residual(cw, tq, tp, {}, 2, rng), InputError);
}

}  // namespace
}  // namespace apibrm::theory
