// The base Gram matrix over the state-action pairs of a finite domain, and ‖Q‖²_H of the
// minimum-norm interpolant of a tabulated Q (the ‖Q^π‖²_H of Theorem 4.2's λ_n rule).
// requires: a finite domain of num_states states; q num_states × |A|; K positive definite (distinct
//           pairs, σ > 0).
// ensures:  pair_gram symmetric (N·|A|)²; interpolant_norm2 ≥ 0, the RKHS norm² of the interpolant.
#pragma once

#include "config/setup.h"
#include "core/types.h"

namespace apibrm::theory {

// K over all pairs of a finite domain, index s·|A| + a.
Matrix pair_gram(const Setup& setup, Index num_states, int num_actions);
// qᵀ K⁻¹ q for q (num_states × |A|) on those pairs.
double interpolant_norm2(const Setup& setup, const Matrix& q);

}  // namespace apibrm::theory
