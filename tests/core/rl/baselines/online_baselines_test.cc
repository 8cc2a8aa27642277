// The online baselines (core/rl/baselines/online_loop.h, online_lspi.h, q_learning.h) with known
// answers: the loop's schedule (every transition observed once, improve() every policy period,
// episodes restarted, ε from behaviour_epsilon); online LSPI's Sherman–Morrison A⁻¹ equals the
// direct inverse of λI + Σ u vᵀ; Q-learning's fixed point on a one-state problem (r / (1 − γ)),
// with and without replay, and its divergence stopped with finite weights; both find RRRRLLLL on
// the 8-state chain walk.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/error.h"
#include "core/rl/baselines/online_lspi.h"
#include "core/rl/baselines/q_learning.h"
#include "core/rl/tabulate.h"

namespace apibrm {
namespace {

LinearBasis quadratic() { return LinearBasis(std::make_shared<PolynomialBasis>(std::vector<int>{0}, 2), 2); }

class Spy final : public OnlineLearner {
 public:
  void observe(const Transition&, Rng&) override { ++observed; }
  void improve() override { ++improved; }
  std::shared_ptr<const QFunction> q() const override { return std::make_shared<ZeroQFunction>(2); }
  long observed = 0, improved = 0;
};

TEST(OnlineBaselines, TheLoopsSchedule) {
  const ChainWalk domain;
  OnlineOptions o;
  o.steps = 95;
  o.policy_period = 10;
  o.episode_length = 20;
  o.explore_end_step = 50;
  Spy spy;
  Rng rng(1);
  std::vector<long> steps;
  std::vector<double> eps;
  const long episodes = run_online_loop(domain, spy, o, rng, [&](const OnlineLoopReport& r) {
    steps.push_back(r.step);
    eps.push_back(r.exploration);
  });
  EXPECT_EQ(spy.observed, 95);
  EXPECT_EQ(spy.improved, 10);  // 9 periods and the last step
  EXPECT_EQ(steps.back(), 95);
  EXPECT_EQ(episodes, 4);  // 95 steps in episodes of 20 (no terminal state on the chain)
  EXPECT_EQ(eps[0], behaviour_epsilon(o, 9));
  o.method = OnlineMethod::growth;
  EXPECT_THROW(run_online_loop(domain, spy, o, rng, [](const OnlineLoopReport&) {}), ConfigError);
}

TEST(OnlineBaselines, ShermanMorrisonEqualsTheDirectInverse) {
  const ChainWalk domain;
  const LinearBasis basis = quadratic();
  OnlineLspi lspi(basis, 0.9, 0.5);
  Rng rng(2);
  Matrix A = 0.5 * Matrix::Identity(6, 6);
  Vector b = Vector::Zero(6);
  State s = domain.initial_state(rng);
  for (int k = 0; k < 200; ++k) {
    const Action a = static_cast<Action>(k % 2);
    const StepResult r = domain.step(s, a, rng);
    const Transition t{s, a, r.reward, r.next_state, false};
    const Vector u = basis.features(t.state, a);
    const Vector v = u - 0.9 * basis.features(t.next_state, lspi.q()->greedy_action(t.next_state));
    lspi.observe(t, rng);
    A += u * v.transpose();
    b += t.reward * u;
    if (k % 25 == 24) lspi.improve();
    s = r.next_state;
  }
  EXPECT_LT((lspi.a_inverse() - A.inverse()).cwiseAbs().maxCoeff(), 1e-8 * A.inverse().cwiseAbs().maxCoeff());
  lspi.improve();
  EXPECT_LT((dynamic_cast<const LinearQFunction&>(*lspi.q()).weights() - A.inverse() * b).norm(), 1e-8 * (A.inverse() * b).norm());
  EXPECT_THROW(OnlineLspi(basis, 0.9, 0.0), ConfigError);
}

TEST(OnlineBaselines, QLearningFixedPointOnOneState) {
  // One state, one action, reward 1, never terminal: Q = 1 / (1 − γ) = 2 at γ = 0.5.
  const LinearBasis basis(std::make_shared<PolynomialBasis>(std::vector<int>{0}, 1), 1);
  const Transition t{State::Constant(1, 0.0), 0, 1.0, State::Constant(1, 0.0), false};
  for (long replay : {0L, 5L}) {
    QLearningSettings s;
    s.step_size = 0.5;
    s.replay_size = replay;
    QLearning q(basis, 0.5, s);
    Rng rng(3);
    for (int k = 0; k < 200; ++k) q.observe(t, rng);
    EXPECT_NEAR(q.q()->values(t.state)(0), 2.0, 1e-9) << "replay " << replay;
  }
  // A step size far too large for the features: the update that would overflow is refused, and
  // learning stops there with finite weights.
  {
    const LinearBasis big(std::make_shared<PolynomialBasis>(std::vector<int>{0}, 1), 1);
    QLearningSettings s;
    s.step_size = 1.0;
    s.replay_size = 0;
    QLearning q(big, 0.99, s);
    Rng rng(4);
    const Transition far{State::Constant(1, 1e3), 0, 1.0, State::Constant(1, 1e3), false};
    for (int k = 0; k < 400 && q.diverged_at() == 0; ++k) q.observe(far, rng);
    EXPECT_GT(q.diverged_at(), 0);
    EXPECT_TRUE(q.weights().allFinite());
  }
  QLearningSettings bad;
  bad.step_size = 0;
  EXPECT_THROW(QLearning(basis, 0.5, bad), ConfigError);
}

std::string policy_of(const QFunction& q, const ChainWalk& d) {
  return policy_string(TabularMdp::greedy(tabulate(q, d, 8)), d.action_names());
}

TEST(OnlineBaselines, BothFindTheChainWalksOptimalPolicy) {
  const ChainWalk domain;
  OnlineOptions o;
  o.steps = 2000;
  o.episode_length = 20;
  o.explore_end_step = 1000;
  OnlineLspi lspi(quadratic(), 0.9, 0.01);
  Rng rng(4);
  run_online_loop(domain, lspi, o, rng, [](const OnlineLoopReport&) {});
  EXPECT_EQ(policy_of(*lspi.q(), domain), "RRRRLLLL");
  const LinearBasis grid(std::make_shared<GridIndicatorBasis>(std::vector<int>{0}, Vector::Constant(1, 1.0), Vector::Constant(1, 9.0),
                                                               std::vector<int>{8}),
                         2);
  QLearning q(grid, 0.9, {});
  Rng rng2(5);
  run_online_loop(domain, q, o, rng2, [](const OnlineLoopReport&) {});
  EXPECT_EQ(policy_of(*q.q(), domain), "RRRRLLLL");
}

}  // namespace
}  // namespace apibrm
