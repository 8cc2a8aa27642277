// Policies (core/rl/policy.h): greedy ties go to the lowest action, the ε-greedy distribution is
// (1 − ε)·1[a = π̂(s)] + ε/|A| and its samples follow it, the uniform policy is uniform.
#include <gtest/gtest.h>

#include <memory>

#include "core/rl/policy.h"

namespace apibrm {
namespace {

// Q(s, ·) = the given row, whatever s.
class ConstantQ final : public QFunction {
 public:
  explicit ConstantQ(Vector q) : q_(std::move(q)) {}
  Vector values(const State&) const override { return q_; }

 private:
  Vector q_;
};

std::shared_ptr<const QFunction> q_of(std::initializer_list<double> v) {
  Vector q(static_cast<Index>(v.size()));
  Index i = 0;
  for (double x : v) q(i++) = x;
  return std::make_shared<ConstantQ>(q);
}

TEST(Policy, GreedyTiesGoToTheLowestAction) {
  const State s = State::Zero(1);
  EXPECT_EQ(GreedyPolicy(q_of({1.0, 3.0, 3.0}), 3).action(s), 1);
  EXPECT_EQ(GreedyPolicy(q_of({0.0, 0.0}), 2).action(s), 0);
  EXPECT_TRUE(GreedyPolicy(q_of({-1.0, 2.0, 0.5}), 3).distribution(s).isApprox((Vector(3) << 0, 1, 0).finished()));
}

TEST(Policy, EpsilonGreedyDistributionAndSamples) {
  const State s = State::Zero(1);
  const EpsilonGreedyPolicy pi(q_of({0.0, 5.0, 1.0, 2.0}), 4, 0.2);
  const Vector d = pi.distribution(s);
  EXPECT_NEAR(d(1), 0.8 + 0.05, 1e-15);
  EXPECT_NEAR(d(0), 0.05, 1e-15);
  EXPECT_NEAR(d.sum(), 1.0, 1e-15);
  Rng rng(9);
  Vector counts = Vector::Zero(4);
  const int n = 40000;
  for (int i = 0; i < n; ++i) counts(pi.sample(s, rng)) += 1.0 / n;
  EXPECT_LE((counts - d).cwiseAbs().maxCoeff(), 0.01);
}

TEST(Policy, UniformIsUniform) {
  const UniformPolicy pi(3);
  EXPECT_TRUE(pi.distribution(State::Zero(2)).isApprox(Vector::Constant(3, 1.0 / 3)));
  Rng rng(4);
  Vector counts = Vector::Zero(3);
  for (int i = 0; i < 30000; ++i) counts(pi.sample(State::Zero(2), rng)) += 1.0 / 30000;
  EXPECT_LE((counts - Vector::Constant(3, 1.0 / 3)).cwiseAbs().maxCoeff(), 0.01);
}

}  // namespace
}  // namespace apibrm
