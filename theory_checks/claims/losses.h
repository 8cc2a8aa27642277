// The losses of §3.13 the ledger compares: ℓ_ε and ℓ_{ε,Δ} (thesis line 5505), and a sup-distance.
#pragma once

#include <algorithm>
#include <cmath>

namespace apibrm::theory {

inline double eps_loss(double z, double eps) { return std::max(0.0, std::abs(z) - eps); }

// ℓ_{ε,Δ}: 0 in the tube, (|z| − ε)² up to Δ, (Δ − ε)(2|z| − Δ − ε) beyond.
inline double eps_delta_loss(double z, double eps, double delta) {
  const double a = std::abs(z);
  if (a <= eps) return 0.0;
  if (a < delta) return (a - eps) * (a - eps);
  return (delta - eps) * (2 * a - delta - eps);
}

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
