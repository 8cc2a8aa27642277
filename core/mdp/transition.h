// A transition (s, a, r, s', terminal) and a dataset D_n of them (thesis §3.2; docs/ARCHITECTURE.md).
// terminal = true means s' is absorbing with Q(s', ·) = 0, so no bootstrap term is formed from it.
// episode and draw place it on the behaviour's sample path (transitions.csv writes them; the learner
// ignores them): the path of episode e is its draw-0 transitions in order.
#pragma once

#include <vector>

#include "core/types.h"

namespace apibrm {

struct Transition {
  State state;
  Action action = 0;
  double reward = 0.0;
  State next_state;
  bool terminal = false;
  long episode = -1;  // the behaviour episode, 0-based (−1: not known)
  int draw = 0;       // 0: the behaviour's step; m ≥ 1: the generative model's m-th further next state
};

using Dataset = std::vector<Transition>;

}  // namespace apibrm
