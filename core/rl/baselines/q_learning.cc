#include "core/rl/baselines/q_learning.h"

#include <cmath>
#include <random>

#include "core/error.h"

namespace apibrm {

void QLearningSettings::validate() const {
  require(step_size > 0 && step_size <= 1, "q_learning.step_size", step_size, "in (0, 1]");
  require(replay_size >= 0 && replay_size <= 100000000, "q_learning.replay_size", static_cast<double>(replay_size), "in [0, 1e8] (0: no replay)");
  require(replay_updates >= 1 && replay_updates <= 100000, "q_learning.replay_updates", replay_updates, "in [1, 1e5]");
}

QLearning::QLearning(LinearBasis basis, double gamma, QLearningSettings settings)
    : basis_(std::move(basis)), gamma_(gamma), s_(settings), w_(Vector::Zero(basis_.size())) {
  s_.validate();
}

bool QLearning::update(const Transition& t) {
  const StateBasis& b = basis_.state_basis();
  const Index m = basis_.block();
  const Vector f = b.values(t.state);
  double target = t.reward;
  if (!t.terminal) {
    const Vector g = b.values(t.next_state);
    double best = -INFINITY;
    for (int a = 0; a < basis_.num_actions(); ++a) best = std::max(best, w_.segment(a * m, m).dot(g));
    target += gamma_ * best;
  }
  auto block = w_.segment(static_cast<Index>(t.action) * m, m);
  const Vector next = block + s_.step_size * (target - block.dot(f)) * f;
  if (!next.allFinite()) return false;
  block = next;
  return true;
}

void QLearning::observe(const Transition& t, Rng& rng) {
  ++observed_;
  if (diverged_at_ > 0) return;
  bool ok = update(t);
  if (s_.replay_size > 0) {
    buffer_.push_back(t);
    if (static_cast<long>(buffer_.size()) > s_.replay_size) buffer_.pop_front();
    std::uniform_int_distribution<size_t> pick(0, buffer_.size() - 1);
    for (int k = 0; k < s_.replay_updates && ok; ++k) ok = update(buffer_[pick(rng)]);
  }
  if (!ok) diverged_at_ = observed_;
}

}  // namespace apibrm
