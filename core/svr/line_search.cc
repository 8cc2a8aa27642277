// The exact line search on a piecewise-quadratic objective (line_search.h).
#include "core/svr/line_search.h"

#include <cmath>

namespace apibrm::svr {

double Line::slope(double rho, double* scale) const {
  double s = a + rho * q, m = std::abs(a) + std::abs(rho * q);
  for (Index t = 0; t < z.size(); ++t) {
    if (dz(t) == 0.0) continue;
    const double g = C(t) * loss.derivative(z(t) + rho * dz(t)) * dz(t);
    s += g;
    m += std::abs(g);
  }
  if (scale) *scale = m;
  return s;
}

double Line::curvature(double rho) const {
  double c = q;
  for (Index t = 0; t < z.size(); ++t)
    if (dz(t) != 0.0) c += C(t) * loss.curvature(z(t) + (rho + 1e-12 * (1.0 + rho)) * dz(t)) * dz(t) * dz(t);
  return c;
}

double exact_step(const Line& line) {
  double scale = 0.0;
  const double g0 = line.slope(0.0, &scale);
  if (g0 >= -1e-14 * scale) return 0.0;
  double lo = 0.0, hi = 1.0, ghi = line.slope(1.0, &scale);
  if (std::abs(ghi) <= 1e-12 * scale) return 1.0;
  for (int k = 0; ghi < 0.0 && k < 60; ++k) {
    lo = hi;
    hi *= 2.0;
    ghi = line.slope(hi);
  }
  if (ghi < 0.0) return hi;
  double x = lo;
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
    const double gx = line.slope(x, &scale);
    if (std::abs(gx) <= 1e-13 * scale) return std::abs(x - 1.0) < 1e-8 ? 1.0 : x;  // a full step, to rounding
    if (gx < 0.0) lo = x; else hi = x;
    const double c = line.curvature(x);
    const double next = c > 0.0 ? x - gx / c : 0.5 * (lo + hi);
    x = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
  }
  return std::abs(x - 1.0) < 1e-8 ? 1.0 : x;
}

}  // namespace apibrm::svr
