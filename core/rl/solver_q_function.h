// A policy-evaluation solver's Q̂ as a kernel expansion (eqs. 3.69-3.72):
//   Q̂(s, a) = Σ_u α_u κ(z(s, a), z_u) + b,
// on the landmarks for a solver that keeps its own expansion (the low-rank one), else on the
// store's points with α_u = Σ_t β_t coef_{t,u} (BellmanSampleStore::point_weights). Only the points
// with α_u ≠ 0 are kept: offline and online API-BRMε evaluate the same Q̂ either way.
//   requires: the solver's ids held by the store; the map of the store's kernel.
//   ensures:  a Q̂ equal to Σ_t β_t κ̂(·; t) + b over the solver's samples (to rounding).
#pragma once

#include <memory>

#include "core/kernels/sample_stores.h"
#include "core/rl/q_function.h"
#include "core/svr/online_svr.h"

namespace apibrm {

std::shared_ptr<const KernelQFunction> kernel_q_of(const svr::OnlineSvr& solver, const BellmanSampleStore& store,
                                                   const StateActionMap& map);

}  // namespace apibrm
