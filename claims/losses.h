// The losses of §3.13 the ledger compares: ℓ_ε and ℓ_{ε,Δ} (thesis line 5505), and a sup-distance.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/svr/eps_delta_loss.h"

namespace apibrm::theory {

inline double eps_loss(double z, double eps) { return std::max(0.0, std::abs(z) - eps); }

// ℓ_{ε,Δ} (line 5505) and its rescaled form are the solver's own (core/svr/eps_delta_loss.h).
using svr::eps_delta_loss;
using svr::EpsDeltaLoss;

// sup over z ∈ [−5, 5] (20 001 points) of |f(z) − g(z)|.
template <class F, class G>
double sup_gap(F f, G g) {
  double m = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double z = -5.0 + 10.0 * i / 20000.0;
    m = std::max(m, std::abs(f(z) - g(z)));
  }
  return m;
}

}  // namespace apibrm::theory
