// The two Gram matrices whose spectra `apibrm check capacity` fits (eq. 3.40): the base kernel
// K(z_t, z_u) over the data's state-action points, and the Bellman kernel K̃ of the same
// transitions under π_0 = greedy(Q̂_0 ≡ 0), per transition. capacity_grams stores both (n × n, the
// window fit's dense eigenproblem); capacity_kernels serves their rows on demand (the effective
// dimension's pivoted Cholesky factor, so n = 10⁵ needs no n × n matrix).
// requires: a non-empty data set of the setup's domain.
// ensures:  base and bellman symmetric positive semi-definite, n × n (base: over the data's
//           state-action points in data order, repeated points repeated); the kernels' rows equal
//           the stored matrices' rows.
#pragma once

#include <memory>

#include "config/setup.h"
#include "core/kernels/kernel_matrix.h"
#include "core/mdp/transition.h"

namespace apibrm::theory {

struct CapacityGrams {
  Matrix base;
  Matrix bellman;
};

CapacityGrams capacity_grams(const Setup& setup, const Dataset& data);

struct CapacityKernels {
  std::unique_ptr<KernelMatrix> base;
  std::unique_ptr<KernelMatrix> bellman;
};

CapacityKernels capacity_kernels(const Setup& setup, const Dataset& data);

}  // namespace apibrm::theory
