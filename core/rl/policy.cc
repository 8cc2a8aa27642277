#include "core/rl/policy.h"

#include "core/error.h"

namespace apibrm {

Action Policy::sample(const State& s, Rng& rng) const {
  const Vector p = distribution(s);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double u = u01(rng), acc = 0.0;
  for (Index a = 0; a < p.size(); ++a) {
    acc += p(a);
    if (u < acc) return static_cast<Action>(a);
  }
  return static_cast<Action>(p.size() - 1);
}

GreedyPolicy::GreedyPolicy(std::shared_ptr<const QFunction> q, int num_actions)
    : q_(std::move(q)), num_actions_(num_actions) {}

Action GreedyPolicy::action(const State& s) const { return q_->greedy_action(s); }

Vector GreedyPolicy::distribution(const State& s) const {
  Vector p = Vector::Zero(num_actions_);
  p(action(s)) = 1.0;
  return p;
}

std::optional<Vector> GreedyPolicy::constant_distribution() const {
  if (dynamic_cast<const ZeroQFunction*>(q_.get()) == nullptr) return std::nullopt;
  Vector p = Vector::Zero(num_actions_);
  p(0) = 1.0;  // argmax_lowest of Q ≡ 0
  return p;
}

EpsilonGreedyPolicy::EpsilonGreedyPolicy(std::shared_ptr<const QFunction> q, int num_actions, double epsilon)
    : greedy_(std::move(q), num_actions), epsilon_(epsilon) {
  require(epsilon >= 0.0 && epsilon <= 1.0, "epsilon-greedy epsilon", epsilon, "in [0, 1]");
}

Vector EpsilonGreedyPolicy::distribution(const State& s) const {
  Vector p = Vector::Constant(num_actions(), epsilon_ / num_actions());
  p(greedy_.action(s)) += 1.0 - epsilon_;
  return p;
}

std::optional<Vector> EpsilonGreedyPolicy::constant_distribution() const {
  std::optional<Vector> g = greedy_.constant_distribution();
  if (!g) return std::nullopt;
  return Vector((1.0 - epsilon_) * *g + Vector::Constant(num_actions(), epsilon_ / num_actions()));
}

Action EpsilonGreedyPolicy::sample(const State& s, Rng& rng) const {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  if (u01(rng) < epsilon_) {
    std::uniform_int_distribution<int> pick(0, num_actions() - 1);
    return pick(rng);
  }
  return greedy_.action(s);
}

Vector UniformPolicy::distribution(const State&) const {
  return Vector::Constant(num_actions_, 1.0 / num_actions_);
}

Action UniformPolicy::sample(const State&, Rng& rng) const {
  std::uniform_int_distribution<int> pick(0, num_actions_ - 1);
  return pick(rng);
}

}  // namespace apibrm
