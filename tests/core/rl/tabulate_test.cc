// core/rl/tabulate.h on the thesis' chain walk: tabulating Q* gives Q*, its greedy policy is
// RRRRLLLL with loss 0 and score mean V*; a worse Q has the exact loss of its greedy policy.
#include <gtest/gtest.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/rl/tabulate.h"
#include "tests/support/table_q.h"

namespace apibrm {
namespace {

using testing_support::TableQ;

TEST(Tabulate, OptimalQHasLossZero) {
  const ChainWalk domain;
  const TabularMdp mdp = *domain.tabular();
  const Matrix q_star = mdp.policy_iteration().q;
  const Vector v_star = q_star.rowwise().maxCoeff();
  const TableQ q(domain, q_star);
  EXPECT_TRUE(tabulate(q, domain, mdp.num_states()).isApprox(q_star));
  const GreedyQuality g = greedy_quality(q, domain, mdp, v_star);
  EXPECT_EQ(policy_string(g.policy, domain.action_names()), "RRRRLLLL");
  EXPECT_NEAR(g.loss, 0.0, 1e-12);
  EXPECT_NEAR(g.score, v_star.mean(), 1e-12);
}

TEST(Tabulate, AllLeftHasItsExactLoss) {
  const ChainWalk domain;
  const TabularMdp mdp = *domain.tabular();
  const Vector v_star = mdp.policy_iteration().q.rowwise().maxCoeff();
  Matrix left = Matrix::Zero(mdp.num_states(), 2);
  left.col(0).setOnes();
  const GreedyQuality g = greedy_quality(TableQ(domain, left), domain, mdp, v_star);
  const DeterministicPolicy all_left(static_cast<size_t>(mdp.num_states()), 0);
  const Vector v = TabularMdp::state_values(mdp.evaluate(all_left), TabularMdp::to_stochastic(all_left, 2));
  EXPECT_EQ(g.policy, all_left);
  EXPECT_NEAR(g.loss, (v_star - v).maxCoeff(), 1e-12);
  EXPECT_GT(g.loss, 0.1);
}

}  // namespace
}  // namespace apibrm
