#include "tests/support/reference_smo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace apibrm::testing {

namespace {

constexpr double kTau = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The 2n rescaled variables: a < n is α_a (y = +1), a ≥ n is α*_{a−n} (y = −1).
struct Variables {
  const Matrix& k;
  const svr::Problem& p;
  Index n;
  Vector x, upper, g, cinv;  // x̄, its box c C, the gradient G, 1/c_t

  Variables(const Matrix& kernel, const svr::Problem& problem)
      : k(kernel), p(problem), n(problem.size()), x(Vector::Zero(2 * n)), upper(2 * n), g(2 * n),
        cinv(problem.bias_coef.cwiseInverse()) {
    for (Index a = 0; a < 2 * n; ++a) {
      const Index t = a % n;
      upper(a) = p.bias_coef(t) * p.box(t);
      // At x̄ = 0 the gradient is p̄: (ε − r)/c for α, (ε + r)/c for α*.
      g(a) = (p.settings.epsilon - y(a) * p.target(t)) / p.bias_coef(t);
    }
  }
  double y(Index a) const { return a < n ? 1.0 : -1.0; }
  double kbar(Index a, Index b) const {  // K_ab / (c_a c_b), without the labels
    const Index s = a % n, t = b % n;
    return k(s, t) * cinv(s) * cinv(t);
  }
  bool in_up(Index a) const { return a < n ? x(a) < upper(a) : x(a) > 0.0; }
  bool in_low(Index a) const { return a < n ? x(a) > 0.0 : x(a) < upper(a); }
  double v(Index a) const { return -y(a) * g(a); }  // the b this variable proposes
  double room_up(Index a) const { return a < n ? upper(a) - x(a) : x(a); }   // along x̄_a += y_a λ
  double room_down(Index a) const { return a < n ? x(a) : upper(a) - x(a); }  // along x̄_a −= y_a λ
};

struct Pair {
  Index i = -1, j = -1;
  double gap = 0.0, curvature = 0.0;
};

// Working-set selection 2: i maximises v over I_up; j minimises −(v_i − v_j)² / curvature over I_low.
Pair select(const Variables& s) {
  Pair w;
  double m = -kInf, M = kInf;
  for (Index a = 0; a < 2 * s.n; ++a)
    if (s.in_up(a) && s.v(a) > m) { m = s.v(a); w.i = a; }
  if (w.i < 0) return w;
  double best = kInf;
  for (Index b = 0; b < 2 * s.n; ++b) {
    if (!s.in_low(b)) continue;
    M = std::min(M, s.v(b));
    const double diff = m - s.v(b);
    if (diff <= 0.0) continue;
    const double curv = (b % s.n == w.i % s.n) ? 0.0 : s.kbar(w.i, w.i) + s.kbar(b, b) - 2.0 * s.kbar(w.i, b);
    const double a = curv > 0.0 ? curv : kTau;
    if (-(diff * diff) / a < best) { best = -(diff * diff) / a; w.j = b; w.curvature = a; }
  }
  w.gap = m - M;
  return w;
}

// x̄_i += y_i λ, x̄_j −= y_j λ with λ the unconstrained minimiser clipped to the box; G updated.
void take_step(Variables& s, const Pair& w) {
  const double room_i = s.room_up(w.i), room_j = s.room_down(w.j);
  double lambda = (s.v(w.i) - s.v(w.j)) / w.curvature;
  lambda = std::min({lambda, room_i, room_j});
  s.x(w.i) = lambda == room_i ? (w.i < s.n ? s.upper(w.i) : 0.0) : s.x(w.i) + s.y(w.i) * lambda;
  s.x(w.j) = lambda == room_j ? (w.j < s.n ? 0.0 : s.upper(w.j)) : s.x(w.j) - s.y(w.j) * lambda;
  // G_a += y_a λ (K̄_{a,i} − K̄_{a,j}): the same change with opposite signs for α_t and α*_t.
  const Index ti = w.i % s.n, tj = w.j % s.n;
  const double ci = lambda * s.cinv(ti), cj = lambda * s.cinv(tj);
  for (Index t = 0; t < s.n; ++t) {
    const double d = s.cinv(t) * (s.k(t, ti) * ci - s.k(t, tj) * cj);
    s.g(t) += d;
    s.g(t + s.n) -= d;
  }
}

double bias_of(const Variables& s) {
  double sum = 0.0, lo = -kInf, hi = kInf;
  long free = 0;
  for (Index a = 0; a < 2 * s.n; ++a) {
    const bool up = s.in_up(a), low = s.in_low(a);
    if (up && low) { sum += s.v(a); ++free; }
    else if (up) lo = std::max(lo, s.v(a));  // can only grow: b ≥ v
    else hi = std::min(hi, s.v(a));
  }
  if (free > 0) return sum / static_cast<double>(free);
  return std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : (std::isfinite(lo) ? lo : hi);
}

}  // namespace

ReferenceSmoResult reference_smo(const Matrix& kernel, const svr::Problem& problem, double tolerance, long max_iterations) {
  problem.validate();
  if (!problem.settings.use_bias) throw ConfigError("reference_smo: the problem must have a bias");
  Variables s(kernel, problem);
  ReferenceSmoResult r;
  for (r.iterations = 0;; ++r.iterations) {
    const Pair w = select(s);
    r.gap = w.i < 0 ? 0.0 : w.gap;
    if (w.i < 0 || w.j < 0 || w.gap < tolerance) { r.converged = true; break; }
    if (r.iterations >= max_iterations) break;
    take_step(s, w);
  }
  const Index n = problem.size();
  r.beta = Vector(n);
  for (Index t = 0; t < n; ++t) r.beta(t) = (s.x(t) - s.x(t + n)) / problem.bias_coef(t);
  r.bias = bias_of(s);
  double mass = 0.0;  // Σ (α_t + α*_t)
  for (Index t = 0; t < n; ++t) mass += (s.x(t) + s.x(t + n)) * s.cinv(t);
  r.objective = 0.5 * r.beta.dot(kernel * r.beta) + problem.settings.epsilon * mass - problem.target.dot(r.beta);
  return r;
}

}  // namespace apibrm::testing
