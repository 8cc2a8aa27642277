// Exact dynamic programming on finite MDPs: Q^π is the fixed point of T^π, value iteration and
// policy iteration agree, on random MDPs (with terminal states) and on every chain-walk variant.
#include <gtest/gtest.h>

#include <random>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/error.h"
#include "core/mdp/tabular_mdp.h"

namespace apibrm {
namespace {

TabularMdp random_mdp(int n, int a, unsigned seed, bool with_terminal) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Matrix> p(static_cast<size_t>(a), Matrix(n, n));
  for (auto& m : p) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) m(i, j) = u(rng);
      m.row(i) /= m.row(i).sum();
    }
  }
  Matrix r = Matrix::NullaryExpr(n, a, [&](Index, Index) { return u(rng) * 2 - 1; });
  std::vector<bool> term(static_cast<size_t>(n), false);
  if (with_terminal) term[0] = true;
  return TabularMdp(p, r, 0.95, term);
}

TEST(TabularMdp, EvaluationIsTheFixedPointOfTpi) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const TabularMdp mdp = random_mdp(7, 3, seed, seed % 2 == 0);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    TabularPolicy pi = Matrix::NullaryExpr(7, 3, [&](Index, Index) { return u(rng); });
    for (int s = 0; s < 7; ++s) pi.row(s) /= pi.row(s).sum();
    const Matrix q = mdp.evaluate(pi);
    EXPECT_LT((mdp.bellman(q, pi) - q).cwiseAbs().maxCoeff(), 1e-11);
    if (seed % 2 == 0) {
      EXPECT_EQ(q.row(0).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(TabularMdp, PolicyIterationEqualsValueIteration) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const TabularMdp mdp = random_mdp(9, 2, seed, false);
    const auto vi = mdp.value_iteration(1e-13);
    const auto pi = mdp.policy_iteration();
    EXPECT_LT((vi.q - pi.q).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((mdp.bellman_optimal(pi.q) - pi.q).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(TabularMdp, ChainWalkOptimalPolicies) {
  auto optimal = [](const std::string& variant) {
    const ChainWalk cw(ChainWalk::Options::variant_defaults(variant));
    const auto pi = cw.tabular()->policy_iteration();
    std::string s;
    for (Action a : pi.policy) s += a == 0 ? 'L' : 'R';
    return s;
  };
  EXPECT_EQ(optimal("thesis8"), "RRRRLLLL");  // thesis §5.5
  EXPECT_EQ(optimal("lspi4"), "RRLL");         // Lagoudakis & Parr 2003, Fig. 9
  EXPECT_EQ(optimal("lspi20"), "LLLLLLLLLLRRRRRRRRRR");
  // 50 states, rewards at 10 and 41: R on 1-9, L on 10-25, R on 26-41, L on 42-50.
  EXPECT_EQ(optimal("lspi50"), std::string(9, 'R') + std::string(16, 'L') + std::string(16, 'R') + std::string(9, 'L'));
}

TEST(TabularMdp, RejectsBadModels) {
  std::vector<Matrix> p{Matrix::Identity(2, 2)};
  EXPECT_THROW(TabularMdp(p, Matrix::Zero(2, 1), 1.0), ConfigError);
  std::vector<Matrix> bad{Matrix::Constant(2, 2, 0.7)};
  EXPECT_THROW(TabularMdp(bad, Matrix::Zero(2, 1), 0.9), std::invalid_argument);
}

}  // namespace
}  // namespace apibrm
