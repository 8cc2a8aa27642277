// A reference Q* for low-dimensional continuous domains, to measure the performance loss
// ‖Q* − Q^{π_K}‖_{1,ρ} of Theorem 4.4 where no exact Q* exists: value iteration on a regular grid
// of the raw state box with multilinear interpolation (a convex-combination "averager", so the
// iteration is a γ-contraction and converges), through the generative model:
//   Q(x, a) = (1/m) Σ_k [ r_k + γ (1 − d_k) Σ_c w_c(s'_k) max_b Q(x_c, b) ],  s'_k ~ P(·|x, a),
// over the grid nodes x, with m next-state draws per node and action, drawn once; the corners x_c
// and weights w_c interpolate s'_k clamped into the box. Q*(s, ·) off the grid is interpolated the
// same way. Its error comes from the grid (refine it: the check reports two resolutions) and from
// the m draws; terminal transitions continue with 0 (absorbing states, docs/ARCHITECTURE.md).
// requires: lo < hi and nodes ≥ 2 per raw state variable (Π nodes ≤ limits::kMaxGridNodes);
//           node_q of Π nodes rows and |A| columns; draws ≥ 1; tolerance > 0.
// ensures:  values(s) interpolates the node values (exact at the nodes, clamped outside the box);
//           the corners' weights are ≥ 0 and sum to 1; iterations ≤ max_iterations, last_change
//           below the tolerance unless it reached the cap.
#pragma once

#include <memory>
#include <vector>

#include "core/mdp/domain.h"
#include "core/rl/q_function.h"

namespace apibrm::theory {

struct GridSpec {
  Vector lo, hi;           // the box, one entry per raw state variable
  std::vector<int> nodes;  // nodes per variable (≥ 2)
};

class GridQFunction final : public QFunction {
 public:
  GridQFunction(GridSpec grid, Matrix node_q);  // node_q: nodes × |A|, nodes in row-major order
  Vector values(const State& s) const override;
  const Matrix& node_values() const { return q_; }
  // The 2^d corners and weights interpolating s (clamped into the box).
  void corners(const State& s, std::vector<Index>& index, std::vector<double>& weight) const;

 private:
  GridSpec g_;
  Matrix q_;
};

struct GridValueIterationResult {
  std::shared_ptr<const GridQFunction> q;
  int iterations = 0;
  double last_change = 0.0;  // sup-norm change of the last sweep
};

GridValueIterationResult grid_value_iteration(const Domain& domain, const GridSpec& grid, int draws, Rng& rng,
                                              double tolerance = 1e-8, int max_iterations = 100000);

}  // namespace apibrm::theory
