#include "core/rl/certified_greedy.h"

#include <cmath>

#include "core/kernels/fast_exp.h"

namespace apibrm {

namespace {

// Ulps allowed for the two exponentials together (the fast one measures ≤ 1, fast_exp_test).
constexpr double kExpUlps = 8.0;
constexpr double kUnit = 0x1p-52;
constexpr double kSafety = 4.0;

struct Sums {
  double t = 0.0, s = 0.0, sd = 0.0;  // Σ W e, Σ |W| e, Σ |W| e d
};

// d_k += h (x_k − φ)² over the components in the reference order, then the three sums.
__attribute__((target_clones("avx512f", "avx2", "default")))
void group_sums(const double* const* coords, const double* phi, const double* h, long dim, const double* w,
                const double* aw, long m, double* d, Sums* out) {
  for (long k = 0; k < m; ++k) d[k] = 0.0;
  for (long i = 0; i < dim; ++i) {
    const double* x = coords[i];
    const double p = phi[i], hi = h[i];
    for (long k = 0; k < m; ++k) {
      const double diff = x[k] - p;
      d[k] += hi * (diff * diff);
    }
  }
  double t = 0.0, s = 0.0, sd = 0.0;
#pragma omp simd reduction(+ : t, s, sd)
  for (long k = 0; k < m; ++k) {
    const double e = apibrm::exp_neg(d[k]);
    t += w[k] * e;
    const double ae = aw[k] * e;
    s += ae;
    sd += ae * d[k];
  }
  *out = {t, s, sd};
}

}  // namespace

CertifiedGreedy::CertifiedGreedy(const Matrix& state_points, const Matrix& state_weights, const Matrix& action_factor,
                                 const Vector& half_w2, double bias)
    : action_factor_(action_factor), half_w2_(half_w2), bias_(bias), m_(state_points.rows()) {
  const Index na = state_weights.rows(), dim = state_points.cols();
  groups_.resize(static_cast<size_t>(na));
  for (Index b = 0; b < na; ++b) {
    std::vector<Index> members;
    for (Index u = 0; u < state_weights.cols(); ++u)
      if (state_weights(b, u) != 0.0) members.push_back(u);
    Group& g = groups_[static_cast<size_t>(b)];
    const Index mb = static_cast<Index>(members.size());
    g.coords.assign(static_cast<size_t>(dim), Vector(mb));
    g.weights.resize(mb);
    for (Index k = 0; k < mb; ++k) {
      const Index u = members[static_cast<size_t>(k)];
      for (Index i = 0; i < dim; ++i) g.coords[static_cast<size_t>(i)](k) = state_points(u, i);
      g.weights(k) = state_weights(b, u);
    }
    g.abs_weights = g.weights.cwiseAbs();
    g.l1 = g.abs_weights.sum();
  }
}

int CertifiedGreedy::action(const Vector& phi) const {
  if (!phi.allFinite() || phi.size() != half_w2_.size()) return -1;
  const Index na = static_cast<Index>(groups_.size()), dim = phi.size();
  thread_local std::vector<double> scratch;
  thread_local std::vector<const double*> columns;
  Vector t(na), err(na);
  for (Index b = 0; b < na; ++b) {
    const Group& g = groups_[static_cast<size_t>(b)];
    const long mb = static_cast<long>(g.weights.size());
    if (scratch.size() < static_cast<size_t>(mb)) scratch.resize(static_cast<size_t>(mb));
    columns.clear();
    for (const Vector& c : g.coords) columns.push_back(c.data());
    Sums sums;
    group_sums(columns.data(), phi.data(), half_w2_.data(), static_cast<long>(dim), g.weights.data(),
               g.abs_weights.data(), mb, scratch.data(), &sums);
    t(b) = sums.t;
    err(b) = kSafety * kUnit *
                 ((kExpUlps + 2.0 * static_cast<double>(m_ + 2)) * sums.s + static_cast<double>(dim + 2) * sums.sd) +
             1e-300 * g.l1;
  }
  const Vector q = (action_factor_ * t).array() + bias_;
  // The products F t and the bias, rounded in both paths.
  const Vector round = kSafety * kUnit * static_cast<double>(na + 2) * ((action_factor_ * t.cwiseAbs()).array() + std::abs(bias_));
  const Vector eq = action_factor_ * err + round;
  if (!q.allFinite() || !eq.allFinite()) return -1;
  Index best = 0;
  for (Index a = 1; a < na; ++a)
    if (q(a) > q(best)) best = a;
  for (Index a = 0; a < na; ++a)
    if (a != best && !(q(best) - q(a) > eq(best) + eq(a))) return -1;
  return static_cast<int>(best);
}

}  // namespace apibrm
