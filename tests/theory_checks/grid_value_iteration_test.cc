// Grid value iteration (theory_checks/grid_value_iteration.h): the multilinear interpolation
// reproduces affine functions; on chain walk, whose states are the grid nodes, it recovers the exact
// Q* of the TabularMdp up to the sampling of the model; on the pendulum Q* lies in [−1, 0], is at
// least the Monte-Carlo value of the uniform policy, and changes by < 0.05 near the upright position
// when the grid is refined from 81² to 161² nodes (at |θ| = 0.2 it still moves by 0.05 from 161² to
// 241²: the check reports two resolutions).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/domains/registry.h"
#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "theory_checks/grid_value_iteration.h"

namespace apibrm::theory {
namespace {

TEST(GridValueIteration, InterpolationReproducesAffineFunctions) {
  GridSpec g{Vector(2), Vector(2), {4, 7}};
  g.lo << -1, 0;
  g.hi << 2, 3;
  Matrix q(28, 2);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 7; ++j) {
      const double x = -1 + 3.0 * i / 3, y = 3.0 * j / 6;
      q(i * 7 + j, 0) = 2 * x - 3 * y + 1;
      q(i * 7 + j, 1) = -x + 0.5 * y;
    }
  const GridQFunction f(g, q);
  State s(2);
  for (double x : {-1.0, -0.3, 0.77, 2.0})
    for (double y : {0.0, 1.3, 2.9}) {
      s << x, y;
      const Vector v = f.values(s);
      EXPECT_NEAR(v(0), 2 * x - 3 * y + 1, 1e-12);
      EXPECT_NEAR(v(1), -x + 0.5 * y, 1e-12);
    }
  s << 5.0, -1.0;  // clamped into the box: the value at (2, 0)
  EXPECT_NEAR(f.values(s)(0), 5.0, 1e-12);
}

TEST(GridValueIteration, RecoversTheExactChainWalkOptimum) {
  const auto domain = make_domain("chain_walk", {{"variant", "thesis8"}});
  const TabularMdp mdp = *domain->tabular();
  GridSpec g{Vector::Constant(1, 1.0), Vector::Constant(1, 8.0), {8}};
  Rng rng(2);
  const GridValueIterationResult r = grid_value_iteration(*domain, g, 20000, rng);
  const Matrix exact = mdp.policy_iteration().q;
  EXPECT_LT(r.last_change, 1e-8);
  for (Index s = 0; s < 8; ++s) {
    const Vector v = r.q->values(domain->state_of_index(s));
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(v(a), exact(s, a), 0.03) << s << "," << a;
  }
  EXPECT_THROW(grid_value_iteration(*domain, GridSpec{Vector::Constant(1, 1.0), Vector::Constant(1, 8.0), {1}}, 10, rng), InputError);
}

TEST(GridValueIteration, PendulumOptimumBoundsAndRefinement) {
  const auto domain = make_domain("inverted_pendulum", {});
  const double tm = std::numbers::pi / 2, vm = 4 * std::numbers::pi;
  GridSpec coarse{Vector(2), Vector(2), {81, 81}}, fine{Vector(2), Vector(2), {161, 161}};
  coarse.lo << -tm, -vm;
  coarse.hi << tm, vm;
  fine.lo = coarse.lo;
  fine.hi = coarse.hi;
  Rng rng(6);
  const auto qc = grid_value_iteration(*domain, coarse, 10, rng).q, qf = grid_value_iteration(*domain, fine, 10, rng).q;
  const UniformPolicy uniform(3);
  Rng mc(9);
  double max_refine = 0;
  for (double th : {-0.1, 0.0, 0.1})
    for (double om : {-0.2, 0.1}) {
      State s(2);
      s << th, om;
      const Vector v = qf->values(s);
      EXPECT_LE(v.maxCoeff(), 1e-12);
      EXPECT_GE(v.minCoeff(), -1 - 1e-12);
      max_refine = std::max(max_refine, (v - qc->values(s)).cwiseAbs().maxCoeff());
      // Monte-Carlo Q^uniform(s, 1): 400 rollouts until the fall (γ^t beyond 300 steps is < 2e-7).
      double mean = 0;
      for (int k = 0; k < 400; ++k) {
        State x = s;
        double g = 1, ret = 0;
        for (int t = 0; t < 300; ++t) {
          const StepResult r = domain->step(x, t == 0 ? 1 : uniform.sample(x, mc), mc);
          ret += g * r.reward;
          if (r.terminal) break;
          g *= domain->discount();
          x = r.next_state;
        }
        mean += ret / 400;
      }
      EXPECT_GE(v(1), mean - 0.05) << th << "," << om;
    }
  EXPECT_LT(max_refine, 0.05);
  // The greedy policy of the grid Q* balances: its Monte-Carlo Q is close to Q* from the initial
  // states, so a loss ‖Q* − Q^{π_K}‖ near 0.6 (falling within about 10 steps) is the learner's.
  const GreedyPolicy greedy(qf, 3);
  Rng init(12);
  double loss = 0;
  for (int i = 0; i < 20; ++i) {
    const State s = domain->initial_state(init);
    const Vector v = qf->values(s);
    for (int a = 0; a < 3; ++a) loss += std::abs(v(a) - monte_carlo_q(*domain, greedy, s, a, 5, 180, mc)) / 60;
  }
  EXPECT_LT(loss, 0.05);
}

}  // namespace
}  // namespace apibrm::theory
