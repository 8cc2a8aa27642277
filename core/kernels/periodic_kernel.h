// The periodic kernel of the circle testbed, a kernel whose spectrum is known exactly:
//   k_b(t) = 1 + 2 Σ_{j≥1} j^{−b} cos 2πjt,    t = x − x' on the circle R/Z.
// Its Mercer eigenvalues under the uniform law on [0, 1) are 1 (eigenfunction 1) and j^{−b} twice
// (eigenfunctions √2 cos 2πjx and √2 sin 2πjx), so the i-th eigenvalue decays as i^{−b}: the
// capacity exponent of the thesis' Assumption 4.3 (eq. 4.9, log N ≲ (R/u)^{2α}, which eigenvalues
// λ_i ≍ i^{−1/α} give) is α = 1/b.
// For an even b = 2k it is summed in closed form (the Fourier series of the Bernoulli polynomials):
//   Σ_{j≥1} cos(2πjt) / j^{2k} = (−1)^{k+1} (2π)^{2k} B_{2k}({t}) / (2 (2k)!),
// so k_2(t) = 1 + 2π² ({t}² − {t} + 1/6). Otherwise the series is truncated at J = `terms` terms,
// an error of at most 2 Σ_{j>J} j^{−b} ≤ 2 J^{1−b} / (b − 1) (truncation_bound()), and the
// truncated series is tabulated, O(1) per value: on G = max(2¹⁶, the power of two ≥ 4J) nodes
// y_i = i/G its values and derivatives are exact (one inverse FFT each, rounding ~1e-15), and
// between nodes the cubic Hermite interpolant of them, an error of at most
// h⁴/384 · max|f⁗| ≤ h⁴/384 · 2(2π)⁴ Σ_{j≤J} j^{4−b}, h = 1/G (interpolation_bound(): 2e-13
// for b = 3, J = 1000).
// On state-action points z = (φ(s), ψ(a)) the kernel is per action independent,
//   κ(z, z') = 1[ψ(a) = ψ(a')] Π_{i < state_dim} k_b(φ_i(s) − φ_i(s')),
// the tensor product over the state components (one on the circle; α = 1/b holds for one).
// Law points (sampling.next_state = "expectation"): with law_variance v > 0 the last component of z
// counts m ∈ {0, 1} convolutions of the point's state with the wrapped Gaussian N(0, v), the law
// of the circle's step noise, so a point with m = 1 stands for the kernel mean embedding
// E κ(z(x + ξ, a), ·). The kernel between such points is the inner product of the embeddings, for
// independent noises: k_b^{(m v)}(t) with m = m₁ + m₂ and
//   k_b^{(w)}(t) = 1 + 2 Σ_j j^{−b} e^{−2π² w j²} cos 2πjt   (E cos 2πjξ = e^{−2π²vj²}),
// summed to the j where the rest is below 1e-17 (smoothed_weights()).
//   requires: b in (1, 16] and finite; terms in [1, 10⁶]; z of dim() entries, dim() > state_dim ≥ 1
//             (+ 1 with law points, whose last entry is 0 or 1); law_variance ≥ 0 and finite.
//   ensures:  k_b(t) = k_b(t + 1) = k_b(−t); k_b(0) = 1 + 2ζ(b) (truncated: 1 + 2 Σ_{j≤J} j^{−b})
//             = the maximum; κ positive semi-definite, symmetric, row(z, P)[u] == κ(z, P.row(u)).
#pragma once

#include <memory>
#include <vector>

#include "core/types.h"

namespace apibrm {

class PeriodicKernel {
 public:
  PeriodicKernel(double b, int terms);
  double operator()(double t) const;
  double b() const { return b_; }
  int terms() const { return terms_; }
  bool closed_form() const { return !bernoulli_.empty(); }
  double truncation_bound() const;     // 0 in closed form
  double interpolation_bound() const;  // 0 in closed form
  // 1 + 2 Σ_{j=1}^{J} j^{−b} cos 2πjt, the series itself (for tests and for b not even).
  static double series(double b, long terms, double t);
  // 2 j^{−b} e^{−2π² w j²}, j = 1, 2, … (index j − 1) while the rest exceeds 1e-17, at most the
  // kernel's J terms when it is truncated: the cosine weights of k_b^{(w)}, w > 0.
  std::vector<double> smoothed_weights(double w) const;

 private:
  double b_;
  int terms_;
  std::vector<double> bernoulli_;  // the coefficients of (−1)^{k+1}(2π)^{2k} B_{2k}(y)/(2k)!, y⁰ first
  struct Table {
    std::vector<double> value, slope;  // f(y_i) and h·f'(y_i), i = 0..G (the last = the first)
  };
  std::shared_ptr<const Table> table_;  // when not in closed form (shared by the copies)
};

class StateActionPeriodic {
 public:
  StateActionPeriodic(int state_dim, int dim, PeriodicKernel k, double law_variance = 0.0);
  int dim() const { return dim_; }
  int state_dim() const { return state_dim_; }
  const PeriodicKernel& periodic() const { return k_; }
  bool law_points() const { return law_variance_ > 0.0; }
  double law_variance() const { return law_variance_; }
  // k_b^{(m v)}(t): k_b(t) for m = 0, the smoothed series for m = 1, 2.
  double smoothed(double t, int m) const;
  double operator()(const Eigen::Ref<const Vector>& z1, const Eigen::Ref<const Vector>& z2) const;
  void row(const Eigen::Ref<const Vector>& z, const Matrix& points, Eigen::Ref<Vector> out) const;

 private:
  int state_dim_, dim_;
  PeriodicKernel k_;
  double law_variance_;
  std::vector<double> smooth1_, smooth2_;  // smoothed_weights(v), smoothed_weights(2v)
};

}  // namespace apibrm
