// Q-learning with a linear architecture (Watkins; thesis §1.7.1, line 1400; Lagoudakis & Parr
// 2003 compare LSPI with it "using the same value function architecture"), with and without
// experience replay (Lin 1992). After each transition (s, a, r, s', d):
//   w ← w + α δ φ(s, a),  δ = r + γ(1 − d) max_a' φ(s', a')ᵀw − φ(s, a)ᵀw,
// and with replay the transition joins a buffer of the last replay_size transitions, from which
// replay_updates transitions drawn uniformly are updated the same way. With the one-hot basis of a
// uniform grid (lspi.basis = "grid") this is tabular Q-learning on that discretisation.
// The greedy Q used by the behaviour is the current w (improve() is a no-op: every step learns).
// Linear Q-learning can diverge (off-policy with function approximation, thesis lines 1436-1441):
// an update that would make w non-finite is not applied, learning stops there, and diverged_at()
// reports the transition (the run's summary and manifest say so).
// requires: settings valid; transitions of the basis' domain.
// ensures:  weights() finite always (a diverging update is not applied: diverged_at() > 0 names it);
//           the same rng gives the same replay draws and weights.
#pragma once

#include <deque>
#include <memory>

#include "core/rl/baselines/linear_basis.h"
#include "core/rl/baselines/online_loop.h"

namespace apibrm {

struct QLearningSettings {
  double step_size = 0.1;   // α
  long replay_size = 10000; // the buffer (0: no experience replay)
  int replay_updates = 10;  // replayed transitions per step
  void validate() const;    // ConfigError naming q_learning.*
};

class QLearning final : public OnlineLearner {
 public:
  QLearning(LinearBasis basis, double gamma, QLearningSettings settings);
  void observe(const Transition& t, Rng& rng) override;
  std::shared_ptr<const QFunction> q() const override { return std::make_shared<LinearQFunction>(basis_, w_); }
  const Vector& weights() const { return w_; }
  long diverged_at() const { return diverged_at_; }  // the transition whose update diverged (0: none)

 private:
  bool update(const Transition& t);  // false: the update would make w non-finite (not applied)
  LinearBasis basis_;
  double gamma_;
  QLearningSettings s_;
  Vector w_;
  std::deque<Transition> buffer_;
  long observed_ = 0, diverged_at_ = 0;
};

}  // namespace apibrm
