// Exact Bellman-residual norms on a finite MDP (thesis §3.7, eq. 3.23; issue "theory_checks" §2):
//   BR = Q − T^π Q, reported in sup norm and in L1(ν), L2(ν) for a distribution ν over (s, a)
//   (uniform when ν is empty).
#pragma once

#include "core/mdp/tabular_mdp.h"

namespace apibrm::theory {

struct ResidualNorms {
  double sup = 0.0;
  double l1 = 0.0;
  double l2 = 0.0;
};

ResidualNorms bellman_residual(const TabularMdp& mdp, const Matrix& q, const TabularPolicy& pi,
                               const Matrix& nu = Matrix());

}  // namespace apibrm::theory
