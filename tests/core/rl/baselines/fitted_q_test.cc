// core/rl/baselines/fitted_q.h with known answers. With data holding, for every (s, a) of the
// 8-state chain walk, 9 copies of the intended move and 1 of the opposite one, each input (s, a)
// is its own leaf of every tree (identical inputs are never split) holding the mean of its ten
// targets, the exact Bellman backup: FQI is value iteration, so Q_N is Q* to within γ^N ‖Q*‖.
// A terminal transition has no next-state term; the same seed gives the same Q.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/error.h"
#include "core/rl/baselines/fitted_q.h"
#include "core/rl/tabulate.h"

namespace apibrm {
namespace {

Dataset exact_counts(const ChainWalk& domain) {
  Dataset data;
  for (int s = 1; s <= 8; ++s)
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 10; ++c) {
        const int dir = (a == 1 ? 1 : -1) * (c < 9 ? 1 : -1);
        data.push_back({State::Constant(1, s), a, domain.reward(s), State::Constant(1, std::clamp(s + dir, 1, 8)), false});
      }
  return data;
}

TEST(FittedQ, IsValueIterationOnExactCounts) {
  const ChainWalk domain;
  FqiSettings s;
  s.iterations = 150;
  s.trees.trees = 5;
  const FqiResult r = fitted_q_iteration(exact_counts(domain), 2, 0.9, s, 1);
  const Matrix q_star = domain.tabular()->policy_iteration().q;
  const double bound = std::pow(0.9, 150) * q_star.cwiseAbs().maxCoeff() / (1 - 0.9);
  EXPECT_LT((tabulate(*r.q, domain, 8) - q_star).cwiseAbs().maxCoeff(), bound + 1e-9);
  EXPECT_EQ(r.iterations.size(), 150u);
  EXPECT_LT(r.iterations.back().max_change, 1e-5);
}

TEST(FittedQ, TerminalTransitionsHaveNoNextStateTerm) {
  const Dataset data = {{State::Constant(1, 1.0), 0, 2.0, State::Constant(1, 1.0), true},
                        {State::Constant(1, 2.0), 0, 0.0, State::Constant(1, 1.0), false}};
  FqiSettings s;
  s.iterations = 3;
  const FqiResult r = fitted_q_iteration(data, 1, 0.5, s, 1);
  EXPECT_NEAR(r.q->values(State::Constant(1, 1.0))(0), 2.0, 1e-12);  // not 2 + 0.5 Q(1)
  EXPECT_NEAR(r.q->values(State::Constant(1, 2.0))(0), 1.0, 1e-12);  // 0 + 0.5 · 2
}

TEST(FittedQ, SameSeedSameQAndBadInput) {
  const ChainWalk domain;
  FqiSettings s;
  s.iterations = 5;
  const Dataset data = exact_counts(domain);
  EXPECT_EQ(tabulate(*fitted_q_iteration(data, 2, 0.9, s, 4).q, domain, 8), tabulate(*fitted_q_iteration(data, 2, 0.9, s, 4).q, domain, 8));
  EXPECT_THROW(fitted_q_iteration({}, 2, 0.9, s, 1), InputError);
  s.iterations = 0;
  EXPECT_THROW(fitted_q_iteration(data, 2, 0.9, s, 1), ConfigError);
}

}  // namespace
}  // namespace apibrm
