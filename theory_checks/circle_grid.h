// The circle testbed on an N-point grid x_i = i/N, for what has no closed form: Q* (value
// iteration, for the loss ‖Q* − Q^{π_K}‖ of Theorem 4.4) and Q^π of a state-dependent policy (the
// greedy policies API-BRMε produces). A grid function is read as its trigonometric interpolant, on
// which P_a acts exactly by the multipliers m_{a,j} of theory_checks/circle_truth.h (an FFT, the
// multiplier of frequency j − N for the bins above N/2, the real part at the Nyquist bin):
//   Q_{k+1}(x_i, a) = r(x_i, a) + γ (P_a V_k)(x_i),  V_k = Σ_a π(a|x_i) Q_k(x_i, a)  or  max_a Q_k(x_i, a),
// from Q_0 = 0 until max |Q_{k+1} − Q_k| ≤ tolerance. The reward's J < N/2 frequencies are exact on
// the grid; V* has kinks where the maximising action changes, so Q* carries an aliasing error of
// order N^{−2} (compare two N: the check reports its change).
//   requires: N ≥ 64 a power of two > 2J; policy N × |A| rows of probabilities; tolerance > 0.
//   ensures:  the returned Q is N × |A|; iterations ≤ max_iterations (else NumericalError naming it).
#pragma once

#include <complex>
#include <vector>

#include "core/domains/circle/circle.h"
#include "core/types.h"

namespace apibrm::theory {

class CircleGrid {
 public:
  CircleGrid(const Circle& domain, int points);

  int points() const { return n_; }
  double discount() const { return domain_.discount(); }
  double x(int i) const { return static_cast<double>(i) / n_; }
  const Matrix& reward() const { return r_; }            // N × |A|
  Vector apply(Action a, const Vector& v) const;          // (P_a v) at the grid points
  // The adjoint: weights w of a measure on the grid points carried one step under action a,
  // Σ_i w_i p_a(x_i, ·) at the grid points (the multipliers conjugated, x' − x − d_a for x − x' − d_a).
  Vector push(Action a, const Vector& w) const;
  Matrix q_of_policy(const Matrix& policy, double tolerance = 1e-12) const;  // Q^π
  Matrix q_star(double tolerance = 1e-12) const;                            // Q*
  // ‖Q* − Q^π‖_{1,ρ}: Q^π by q_of_policy, ρ = state weights rho (sum 1) × uniform actions.
  double loss(const Matrix& q_star, const Vector& rho, const Matrix& policy) const;
  int last_iterations() const { return iterations_; }

 private:
  Matrix iterate(const Matrix* policy, double tolerance) const;  // nullptr: the max
  Vector multiply(Action a, const Vector& v, bool conjugate) const;
  const Circle& domain_;
  int n_;
  Matrix r_;
  std::vector<std::vector<std::complex<double>>> m_;  // m[a][bin]
  mutable int iterations_ = 0;
};

// The greedy policy of a grid function q (N × |A|) as rows of probabilities: argmax_a, ties to the
// lowest action (as QFunction::argmax_lowest).
Matrix greedy_on_grid(const Matrix& q);

}  // namespace apibrm::theory
