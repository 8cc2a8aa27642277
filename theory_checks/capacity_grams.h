// The two Gram matrices whose spectra `apibrm check capacity` fits (eq. 3.40): the base kernel
// K(z_t, z_u) over the data's state-action points, and the Bellman kernel K̃ of the same
// transitions under π_0 = greedy(Q̂_0 ≡ 0), per transition.
// requires: a non-empty data set of the setup's domain.
// ensures:  base and bellman symmetric positive semi-definite; base over the data's distinct
//           state-action points, bellman n × n.
#pragma once

#include "config/setup.h"
#include "core/mdp/transition.h"

namespace apibrm::theory {

struct CapacityGrams {
  Matrix base;
  Matrix bellman;
};

CapacityGrams capacity_grams(const Setup& setup, const Dataset& data);

}  // namespace apibrm::theory
