// The greedy action of a factorised kernel Q̂ (q_function.h, eqs. 3.69-3.72), fast and exact:
//   argmax_a Q̂(s, a),  Q̂(s, a) = Σ_b F_ab t_b(s) + bias,  t_b(s) = Σ_{u ∈ U_b} W_bu exp(−d_u(s)),
//   d_u(s) = ½‖φ(s) − φ_u‖²_Σ,  F_ab = exp(−½‖ψ(a) − ψ(b)‖²_Σ),
// where U_b are the distinct states that carry weight for action b (most states carry one action,
// so the sums run over the nonzeros of W only). The exponential is core/kernels/fast_exp.h's, in a
// loop compiled for AVX-512, AVX2 and SSE2 and chosen at run time; next to each t_b it sums the bound
//   |t_b − t_b^ref| ≤ E_b = c·2⁻⁵²·Σ_u |W_bu| e_u (K + (dim φ + 2)·d_u + 2m) + 10⁻³⁰⁰‖W_b‖₁,
// on how far it can lie from the reference path (KernelQFunction::values: Eigen's exponential and
// products; K covers both exponentials' error in ulps, m the summation order, the last term the
// underflow of exp(−d) for d > 700). When the best action a* beats every other action a by more than
// the two bounds, Q̂(s, a*) − Q̂(s, a) > EQ_a* + EQ_a, a* is also the reference path's argmax; when it
// does not (a near-tie, a non-finite value) action() says so and the caller uses the reference path.
// So every greedy action, and every episode, score and file built on them, is the reference path's
// on every machine and for every thread count.
//   requires: state_weights |A| × m over the m rows of state_points; action_factor |A| × |A|;
//             half_w2 and phi of dim φ entries.
//   ensures:  action(phi) is −1 or the reference path's argmax (ties to the lowest index), never
//             another action.
#pragma once

#include <vector>

#include "core/types.h"

namespace apibrm {

class CertifiedGreedy {
 public:
  // state_points: m × dim φ (one distinct state per row); state_weights: |A| × m; action_factor: F;
  // half_w2: ½ w_i² over the φ components. The same arrays KernelQFunction::values uses.
  CertifiedGreedy(const Matrix& state_points, const Matrix& state_weights, const Matrix& action_factor,
                  const Vector& half_w2, double bias);
  // The reference path's argmax (ties to the lowest index), or −1 when the bound cannot tell.
  int action(const Vector& phi) const;

 private:
  struct Group {                   // the states that carry weight for one action b
    std::vector<Vector> coords;    // coords[i](k): component i of the k-th state (contiguous)
    Vector weights, abs_weights;   // W_bu and |W_bu|
    double l1 = 0.0;               // ‖W_b‖₁
  };
  std::vector<Group> groups_;
  Matrix action_factor_;
  Vector half_w2_;
  double bias_;
  Index m_;                        // distinct states of the reference sum
};

}  // namespace apibrm
