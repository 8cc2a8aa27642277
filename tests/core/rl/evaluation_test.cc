// Score by simulation (§5.4): exact values on chain walk with noise 0 (deterministic, computable by
// hand), Monte-Carlo agreement with the exact V^π on the stochastic chain walk, the balancing and
// goal fractions on the continuous domains, and the state grid (Ernst's 289 states).
#include <gtest/gtest.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/domains/registry.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/rl/evaluation.h"

namespace apibrm {
namespace {

// A fixed policy: always action a.
class Always final : public Policy {
 public:
  Always(int n, Action a) : n_(n), a_(a) {}
  int num_actions() const override { return n_; }
  Vector distribution(const State&) const override {
    Vector p = Vector::Zero(n_);
    p(a_) = 1.0;
    return p;
  }

 private:
  int n_;
  Action a_;
};

TEST(Evaluation, DeterministicChainWalkByHand) {
  const auto d = make_domain("chain_walk", {{"noise", 0.0}});
  EvaluationOptions o;
  o.initial_states = {State::Constant(1, 3.0)};
  o.runs_per_state = 1;
  o.max_steps = 4;
  Rng rng(1);
  // From 3 always R: states 3, 4, 5, 6 → rewards 1, 1, 1, 1 → 1 + 0.9 + 0.81 + 0.729.
  const EvaluationResult r = evaluate_policy(*d, Always(2, 1), o, EpisodeStreams{5, 0});
  EXPECT_NEAR(r.score, 1 + 0.9 + 0.81 + 0.729, 1e-12);
  EXPECT_EQ(r.mean_steps, 4.0);
  EXPECT_EQ(r.survived_fraction, 1.0);
}

TEST(Evaluation, MonteCarloMatchesExactValue) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  const DeterministicPolicy pi(8, 1);
  const Vector v = TabularMdp::state_values(mdp.evaluate(pi), TabularMdp::to_stochastic(pi, 2));
  EvaluationOptions o;
  o.initial_states = {State::Constant(1, 2.0)};
  o.runs_per_state = 4000;
  o.max_steps = 300;  // 0.9^300: truncation negligible
  Rng rng(2);
  const EvaluationResult r = evaluate_policy(cw, Always(2, 1), o, EpisodeStreams{5, 0});
  EXPECT_NEAR(r.score, v(1), 0.05);
}

// monte_carlo_q: the first action is the given one, then π; the mean equals the exact Q^π(s, a).
TEST(Evaluation, MonteCarloQMatchesExactActionValues) {
  const ChainWalk cw;
  const TabularMdp mdp = *cw.tabular();
  const DeterministicPolicy pi(8, 1);
  const Matrix q = mdp.evaluate(pi);
  Rng rng(4);
  for (Index s : {0, 3, 6})
    for (int a = 0; a < 2; ++a) EXPECT_NEAR(monte_carlo_q(cw, Always(2, 1), cw.state_of_index(s), a, 4000, 300, rng), q(s, a), 0.05) << s << a;
  EXPECT_THROW(monte_carlo_q(cw, Always(2, 1), cw.state_of_index(0), 0, 0, 10, rng), ConfigError);
}

// The episodes run in parallel; every number is the same, to the bit, for 1, 2 and 3 threads.
TEST(Evaluation, IdenticalForEveryThreadCount) {
  EvaluationOptions o;
  o.runs_per_state = 4;
  o.max_steps = 200;
  for (double x : {-0.2, 0.0, 0.15}) o.initial_states.push_back(State::Constant(2, x));
  const auto domain = make_domain("inverted_pendulum");
  const UniformPolicy noisy(3);  // a random policy: the episodes' streams matter
  std::vector<EvaluationResult> r;
  for (int t : {1, 2, 3}) {
    set_threads(t);
    r.push_back(evaluate_policy(*domain, noisy, o, EpisodeStreams{9, 4}));
  }
  set_threads(0);
  for (const EvaluationResult& x : r) {
    EXPECT_EQ(x.score, r[0].score);
    EXPECT_EQ(x.mean_steps, r[0].mean_steps);
    EXPECT_EQ(x.survived_fraction, r[0].survived_fraction);
    ASSERT_EQ(x.per_state.size(), 3u);
    for (size_t k = 0; k < 3; ++k) EXPECT_EQ(x.per_state[k].mean_return, r[0].per_state[k].mean_return);
  }
}

TEST(Evaluation, BalancingAndGoalFractions) {
  Rng rng(3);
  EvaluationOptions o;
  o.runs_per_state = 3;
  o.max_steps = 300;
  o.initial_states = {State::Constant(2, 0.0)};
  // Pushing always right makes the pendulum fall: nothing survives, every return is −γ^(T−1).
  const EvaluationResult fall = evaluate_policy(*make_domain("inverted_pendulum"), Always(3, 2), o, EpisodeStreams{5, 0});
  EXPECT_EQ(fall.survived_fraction, 0.0);
  EXPECT_LT(fall.score, 0.0);
  EXPECT_LT(fall.mean_steps, 300.0);
  // Car on the hill from (0.9, 2): full throttle reaches the goal at once.
  State top(2);
  top << 0.9, 2.0;
  o.initial_states = {top};
  const EvaluationResult goal = evaluate_policy(*make_domain("car_on_hill"), Always(2, 1), o, EpisodeStreams{5, 0});
  EXPECT_EQ(goal.goal_fraction, 1.0);
  EXPECT_EQ(goal.score, 1.0);
  // Per initial state: the averages over the grid are the means of the per-state values.
  State bottom(2);
  bottom << -0.5, 0.0;
  o.initial_states = {top, bottom};
  const EvaluationResult two = evaluate_policy(*make_domain("car_on_hill"), Always(2, 1), o, EpisodeStreams{5, 0});
  ASSERT_EQ(two.per_state.size(), 2u);
  EXPECT_EQ(two.per_state[0].state, top);
  EXPECT_EQ(two.per_state[0].goal_fraction, 1.0);
  EXPECT_EQ(two.per_state[1].goal_fraction, 0.0);  // full throttle from the bottom never reaches the top
  EXPECT_NEAR(0.5 * (two.per_state[0].mean_return + two.per_state[1].mean_return), two.score, 1e-12);
  EXPECT_NEAR(0.5 * (two.per_state[0].mean_steps + two.per_state[1].mean_steps), two.mean_steps, 1e-12);
}

// A domain whose policy input differs from its state: acting_state negates the state. From x = 1,
// action 1 ends the episode at a goal, action 0 at a failure.
class Mirrored final : public Domain {
 public:
  std::string name() const override { return "mirrored"; }
  int state_dim() const override { return 1; }
  int num_actions() const override { return 2; }
  double discount() const override { return 0.5; }
  std::vector<std::string> state_names() const override { return {"x"}; }
  State initial_state(Rng&) const override { return State::Constant(1, 1.0); }
  State acting_state(const State& s) const override { return -s; }
  StepResult transition(const State& s, Action a, Rng&) const override {
    StepResult r;
    r.next_state = s;
    r.terminal = true;
    r.goal = a == 1;
    r.reward = 0.0;  // the goal is a flag, not a reward sign
    return r;
  }
};

// Action 1 where x < 0, action 0 elsewhere.
class SignPolicy final : public Policy {
 public:
  int num_actions() const override { return 2; }
  Vector distribution(const State& s) const override {
    Vector p = Vector::Zero(2);
    p(s(0) < 0 ? 1 : 0) = 1.0;
    return p;
  }
};

TEST(Evaluation, PolicyActsOnTheActingStateAndGoalIsTheDomainsFlag) {
  const Mirrored d;
  EvaluationOptions o;
  o.initial_states = {State::Constant(1, 1.0)};
  o.runs_per_state = 2;
  o.max_steps = 5;
  Rng rng(1);
  const EvaluationResult r = evaluate_policy(d, SignPolicy(), o, EpisodeStreams{5, 0});  // acts on −1: action 1, the goal
  EXPECT_EQ(r.goal_fraction, 1.0);
  EXPECT_EQ(r.survived_fraction, 0.0);
  EXPECT_EQ(r.mean_steps, 1.0);
}

TEST(Evaluation, ErnstGrid) {
  std::vector<double> lo{-1.0, -3.0}, hi{1.0, 3.0}, n{17, 17};
  const auto g = state_grid(lo, hi, n);
  ASSERT_EQ(g.size(), 289u);  // (0.125 i, 0.375 j), i, j ∈ −8..8
  EXPECT_NEAR(g[1](1), -3.0 + 0.375, 1e-15);
  EXPECT_NEAR(g[17](0), -1.0 + 0.125, 1e-15);
  EXPECT_THROW(state_grid({0.0}, {1.0, 2.0}, {3}), ConfigError);
  EvaluationOptions empty;
  Rng rng(1);
  EXPECT_THROW(evaluate_policy(*make_domain("car_on_hill"), Always(2, 0), empty, EpisodeStreams{5, 0}), ConfigError);
}

}  // namespace
}  // namespace apibrm
