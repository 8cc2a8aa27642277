// Policies over a domain's actions (thesis §2.2, §5.4).
//   GreedyPolicy         π̂(s) = argmax_a Q(s, a), ties to the lowest action index.
//   EpsilonGreedyPolicy  greedy w.p. 1 − ε, uniformly random action w.p. ε
//                        (π(a|s) = (1 − ε)·1[a = π̂(s)] + ε/|A|).
//   UniformPolicy        the random behaviour policy of Method-1 (§5.4).
//   requires: states of the domain's state_dim(); ε in [0, 1]; num_actions ≥ 1.
//   ensures:  distribution(s) is a probability vector over num_actions() actions; sample draws
//             from it (greedy: the argmax, ties to the lowest index, no draw).
#pragma once

#include <memory>
#include <optional>

#include "core/rl/q_function.h"

namespace apibrm {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual int num_actions() const = 0;
  // π(·|s), one probability per action.
  virtual Vector distribution(const State& s) const = 0;
  virtual Action sample(const State& s, Rng& rng) const;
  // π(·|s) when it is known not to depend on s (the uniform policy; a greedy one of Q ≡ 0, which
  // ties to action 0), else std::nullopt.
  virtual std::optional<Vector> constant_distribution() const { return std::nullopt; }
};

class GreedyPolicy final : public Policy {
 public:
  explicit GreedyPolicy(std::shared_ptr<const QFunction> q, int num_actions);
  int num_actions() const override { return num_actions_; }
  Action action(const State& s) const;
  Vector distribution(const State& s) const override;
  Action sample(const State& s, Rng&) const override { return action(s); }
  std::optional<Vector> constant_distribution() const override;

 private:
  std::shared_ptr<const QFunction> q_;
  int num_actions_;
};

class EpsilonGreedyPolicy final : public Policy {
 public:
  EpsilonGreedyPolicy(std::shared_ptr<const QFunction> q, int num_actions, double epsilon);
  int num_actions() const override { return greedy_.num_actions(); }
  Vector distribution(const State& s) const override;
  Action sample(const State& s, Rng& rng) const override;
  std::optional<Vector> constant_distribution() const override;

 private:
  GreedyPolicy greedy_;
  double epsilon_;
};

class UniformPolicy final : public Policy {
 public:
  explicit UniformPolicy(int num_actions) : num_actions_(num_actions) {}
  int num_actions() const override { return num_actions_; }
  Vector distribution(const State&) const override;
  Action sample(const State&, Rng& rng) const override;
  std::optional<Vector> constant_distribution() const override { return distribution(State()); }

 private:
  int num_actions_;
};

}  // namespace apibrm
