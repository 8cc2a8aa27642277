// Test helpers on finite domains: a Q-function and a policy given as tables over the states.
#pragma once

#include "core/mdp/domain.h"
#include "core/rl/policy.h"
#include "core/rl/q_function.h"

namespace apibrm::testing_support {

// Q(s, ·) = row tabular_index(s) of q.
class TableQ final : public QFunction {
 public:
  TableQ(const Domain& d, Matrix q) : d_(d), q_(std::move(q)) {}
  Vector values(const State& s) const override { return q_.row(d_.tabular_index(s)).transpose(); }

 private:
  const Domain& d_;
  Matrix q_;
};

// π(·|s) = row tabular_index(s) of pi.
class TablePolicy final : public Policy {
 public:
  TablePolicy(const Domain& d, Matrix pi) : d_(d), pi_(std::move(pi)) {}
  int num_actions() const override { return static_cast<int>(pi_.cols()); }
  Vector distribution(const State& s) const override { return pi_.row(d_.tabular_index(s)).transpose(); }

 private:
  const Domain& d_;
  Matrix pi_;
};

}  // namespace apibrm::testing_support
