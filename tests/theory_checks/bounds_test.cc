// Theorem 4.3 with exact quantities: exact policy iteration (ε_k = 0) leaves only the horizon term
// 2γ/(1−γ)² γ^{K−1} R_max; perturbed iterates add a residual term that grows with the perturbation;
// the loss is ‖Q* − Q^{greedy(Q_{K−1})}‖_{1,ρ}; the bound holds in both forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/domains/chain_walk/chain_walk.h"
#include "theory_checks/bounds.h"

namespace apibrm::theory {
namespace {

TEST(Bounds, ExactPolicyIterationLeavesOnlyTheHorizonTerm) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  std::vector<Matrix> qs;
  std::vector<TabularPolicy> pis;
  DeterministicPolicy pi(8, 0);
  for (int k = 0; k < 3; ++k) {
    const TabularPolicy sp = TabularMdp::to_stochastic(pi, 2);
    pis.push_back(sp);
    qs.push_back(mdp.evaluate(sp));
    pi = TabularMdp::greedy(qs.back(), 1e-12);
  }
  const Vector uni = Vector::Constant(16, 1.0 / 16);
  const BoundCheck b = check_api_bound(mdp, qs, pis, uni, uni, 1.0);
  const double g = 0.9, horizon = 2 * g / ((1 - g) * (1 - g)) * std::pow(g, 2);
  for (double e : b.residual_l2) EXPECT_LT(e, 1e-10);
  EXPECT_NEAR(b.fms.rhs, horizon, 1e-6);
  EXPECT_NEAR(b.thesis.rhs, horizon, 1e-6);
  EXPECT_LE(b.loss, b.fms.rhs);
  // Policy iteration from all-L reaches π* in 3 steps here: loss 0.
  const Matrix q_star = mdp.policy_iteration().q;
  const Matrix q_k = mdp.evaluate(TabularMdp::greedy(qs.back()));
  EXPECT_NEAR(b.loss, (q_star - q_k).cwiseAbs().mean(), 1e-12);
}

TEST(Bounds, PerturbedIteratesAddAResidualTerm) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  const TabularPolicy pi0 = TabularMdp::to_stochastic(DeterministicPolicy(8, 0), 2);
  const Vector uni = Vector::Constant(16, 1.0 / 16);
  double previous = 0;
  for (double shift : {0.0, 0.1, 0.5}) {
    Matrix q = mdp.evaluate(pi0);
    q(3, 1) += shift;  // a Bellman residual at one pair
    const BoundCheck b = check_api_bound(mdp, {q}, {pi0}, uni, uni, 1.0);
    EXPECT_GE(b.fms.rhs, previous);
    EXPECT_LE(b.loss, b.fms.rhs);
    EXPECT_LE(b.loss, b.thesis.rhs);
    if (shift > 0) {
      EXPECT_GT(b.residual_l2[0], 0.0);
    }
    previous = b.fms.rhs;
  }
}

}  // namespace
}  // namespace apibrm::theory
