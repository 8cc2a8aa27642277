// The certified greedy action (core/rl/certified_greedy.h) against the reference path, the argmax
// of KernelQFunction::values (its exponential is tested in tests/core/kernels/fast_exp_test.cc): on random expansions over four domains (2 to 9 actions) every certified action is the reference
// argmax and almost every state is certified; exact ties (symmetric weights, an all-zero expansion)
// and a NaN state are never certified, and greedy_action() then still returns the reference argmax.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/domains/registry.h"
#include "core/rl/q_function.h"

namespace apibrm {
namespace {

State jitter(const Domain& domain, Rng& rng, double sd) {
  std::normal_distribution<double> g(0.0, sd);
  State s = domain.initial_state(rng);
  for (Index i = 0; i < s.size(); ++i) s(i) += g(rng);
  return s;
}

// m points on the domain's states, random actions and weights (a third zero), bias 0.2.
KernelQFunction random_q(const Domain& domain, ActionEncoding enc, int m, Rng& rng) {
  const StateActionMap map(domain, enc);
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix pts(m, map.dim());
  Vector alpha(m);
  for (int u = 0; u < m; ++u) {
    pts.row(u) = map(jitter(domain, rng, 0.3), u % domain.num_actions()).transpose();
    alpha(u) = u % 3 == 0 ? 0.0 : 5.0 * g(rng);
  }
  return KernelQFunction(map, StateActionRbf::isotropic(map.dim(), 0.8), pts, alpha, 0.2);
}

TEST(CertifiedGreedy, CertifiedActionsAreTheReferenceArgmax) {
  Rng rng(7);
  for (const char* name : {"inverted_pendulum", "cart_pole", "car_on_hill", "bicycle_ride"})
    for (ActionEncoding enc : {ActionEncoding::index, ActionEncoding::one_hot}) {
      const auto domain = make_domain(name, {});
      const KernelQFunction q = random_q(*domain, enc, 600, rng);
      ASSERT_NE(q.certified_greedy(), nullptr) << name;
      int certified = 0;
      const int trials = 400;
      for (int k = 0; k < trials; ++k) {
        const State s = jitter(*domain, rng, 0.3);
        const Action ref = QFunction::argmax_lowest(q.values(s));
        const int fast = q.certified_greedy()->action(domain->features(s));
        if (fast >= 0) {
          ++certified;
          EXPECT_EQ(fast, ref) << name;
        }
        EXPECT_EQ(q.greedy_action(s), ref) << name;
      }
      EXPECT_GE(certified, trials * 95 / 100) << name;
    }
}

TEST(CertifiedGreedy, TiesAndNaNFallBackToTheReference) {
  const auto domain = make_domain("inverted_pendulum", {});
  const StateActionMap map(*domain, ActionEncoding::one_hot);
  Rng rng(3);
  // One-hot actions (F_ab the same for every a ≠ b); actions 0 and 2 carry the same states and
  // positive weights, action 1 none: Q̂(s, 0) = Q̂(s, 2) > Q̂(s, 1) in exact arithmetic everywhere.
  const int half = 50;
  Matrix pts(2 * half, map.dim());
  Vector alpha(2 * half);
  for (int u = 0; u < half; ++u) {
    const State s = jitter(*domain, rng, 0.3);
    pts.row(u) = map(s, 0).transpose();
    pts.row(half + u) = map(s, 2).transpose();
    alpha(u) = alpha(half + u) = 1.0 + 0.01 * u;
  }
  const KernelQFunction tied(map, StateActionRbf::isotropic(map.dim(), 0.8), pts, alpha, 0.0);
  for (int k = 0; k < 50; ++k) {
    const State s = jitter(*domain, rng, 0.3);
    EXPECT_EQ(tied.certified_greedy()->action(domain->features(s)), -1);
    EXPECT_EQ(tied.greedy_action(s), QFunction::argmax_lowest(tied.values(s)));
  }
  // Every weight zero and no bias: all actions tie at 0, the reference answers action 0.
  const KernelQFunction zero(map, StateActionRbf::isotropic(map.dim(), 0.8), pts, Vector::Zero(2 * half), 0.0);
  EXPECT_EQ(zero.certified_greedy()->action(domain->features(State::Zero(2))), -1);
  EXPECT_EQ(zero.greedy_action(State::Zero(2)), 0);
  // A NaN state is never certified.
  State nan = State::Zero(2);
  nan(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(tied.certified_greedy()->action(domain->features(nan)), -1);
  EXPECT_EQ(tied.greedy_action(nan), QFunction::argmax_lowest(tied.values(nan)));
}

}  // namespace
}  // namespace apibrm
