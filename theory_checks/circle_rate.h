// The rate sweep's measurements on the circle testbed with the periodic kernel, exactly
// (theory_checks/circle_truth.h, circle_grid.h), for `apibrm check rate` (rate_sweep.h):
//   residual  ‖Q̂₁ − T^{π₀}Q̂₁‖_{2,ν}  with Q̂₁ in Fourier form (fourier_of) and ν = uniform × uniform
//             (the behaviour chain's stationary law), π₀ = greedy(Q̂₀ ≡ 0) = action 0 everywhere;
//   q_error   ‖Q̂₁ − Q^{π₀}‖_{2,ν}, the evaluation error itself (Q^{π₀} by its Fourier blocks);
//   loss      ‖Q* − Q^{π_K}‖_{1,ρ}  on the grid: Q* by spectral value iteration, π_K greedy for
//             Q̂_K at the grid points, Q^{π_K} by grid policy evaluation, ρ the initial law
//             (uniform, or the von Mises law of domain.init_concentration, which check rate refuses:
//             its data's law would not be ν) times uniform actions.
// Q̂'s frequencies beyond `frequencies` enter through fourier_of's tails (added to the squared
// norms): exact for the observed points in closed form (even b), bounded for law points; a truncated
// kernel (odd b) has none beyond its terms.
//   requires: setup of the circle with kernel.type = "periodic"; results of offline_api_brm on it.
//   ensures:  residual, q_error, loss ≥ 0; the same numbers on any number of threads.
#pragma once

#include <memory>
#include <optional>

#include "config/setup.h"
#include "core/rl/api_brm.h"
#include "theory_checks/circle_grid.h"
#include "theory_checks/circle_truth.h"

namespace apibrm::theory {

struct CircleReference {
  std::shared_ptr<const CircleTruth> truth;  // π₀ = action 0, behaviour uniform
  CircleFunction q_pi0;
  std::shared_ptr<const CircleGrid> grid;
  Matrix q_star;  // on the grid
  Vector rho;     // ρ's weights at the grid points (sum 1)
  long frequencies = 0;
  double alpha = 0.0, h_norm2 = 0.0;  // 1/b and ‖Q^{π₀}‖²_H
};

// nullopt unless the setup is the circle with the periodic kernel.
std::optional<CircleReference> circle_reference(const Setup& setup);

struct CircleMeasure {
  double residual = 0.0, q_error = 0.0, loss = 0.0;
};
CircleMeasure circle_measure(const CircleReference& ref, const Setup& setup, const ApiBrmResult& res);

}  // namespace apibrm::theory
