// A transition (s, a, r, s', terminal) and a dataset D_n of them (thesis §3.2; docs/ARCHITECTURE.md).
// terminal = true means s' is absorbing with Q(s', ·) = 0, so no bootstrap term is formed from it.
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
};

using Dataset = std::vector<Transition>;

}  // namespace apibrm
