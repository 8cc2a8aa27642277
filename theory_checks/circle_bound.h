// Theorem 4.3 on the circle testbed (thesis eq. 4.15; Farahmand, Munos & Szepesvári 2010, Theorem 3
// with p = 1; both forms as in theory_checks/bounds.h), on the N-point grid of circle_grid.h, for
// `apibrm check bound` on the circle:
//   loss   ‖Q* − Q^{π_K}‖_{1,ρ}: Q* by spectral value iteration, Q^{π_K} by grid policy evaluation of
//          π_K = greedy(Q̂_K), ρ = the initial law × uniform actions;
//   ε_k    Q̂_{k+1} − T^{π_k} Q̂_{k+1} at the grid points, ‖ε_k‖²_{2,ν} = Σ_{i,a} ν(i, a) ε_k(x_i, a)²,
//          π_k = greedy(Q̂_k) (π_0 = action 0, the greedy policy of Q̂_0 ≡ 0), ν = the data's law
//          (circle_data_weights) × uniform actions;
//   c(m1, m2; π) = (Σ_{i,a} μ(i, a)² / ν(i, a))^{1/2},  μ = ρ (P^{π*})^{m1} (P^π)^{m2}, a step carrying
//          the state weights Σ_a push_a μ(·, a) and splitting them by π(a′|x′);
//   C_PI(K, r) with π′_k = π_k, the run's own policies (π′_K = π_K), in place of the sup over every
//          policy sequence, which has no finite form on a continuous state space. It is the quantity
//          the proof of FMS 2010 bounds this run's loss with, and at most their C_PI: loss ≤ this
//          bound is Theorem 4.3 holding (the theorem's bound is larger still); loss above it would
//          refute the proof's inequality on this run, and leaves the theorem as stated undecided
//          (docs/DEVIATIONS.md T17). The thesis form (μ = ρ (P^{π*})^{m1+m2}, T1) does not depend on
//          the policies, so there it is the thesis' own C_PI.
// The series over m stops where its remainder is below 1e-10 (c ≤ (max 1/ν)^{1/2}), as bounds.h's.
// Every quantity is exact for the grid's operator (the trigonometric interpolant, circle_grid.h),
// which locates the greedy policies' switches to 1/N: an error that moves with N without a sign,
// within 0.3 % in the loss and 5·10⁻⁴ in ‖ε_k‖ and C_PI from N = 2048 on (circle_bound_test).
//   requires: q and pis of one length K ≥ 1, each N × |A| of the grid (pis rows of probabilities);
//             rho, nu grid weights (N, sum 1; nu > 0); q_star the grid's Q*; r_max > 0; r_grid ≥ 2.
//   ensures:  as check_api_bound: loss ≥ 0, K residuals, each side's rhs ≥ its horizon term and the
//             minimum over the r grid.
#pragma once

#include <vector>

#include "core/rl/api_brm.h"
#include "core/types.h"
#include "theory_checks/bounds.h"
#include "theory_checks/circle_grid.h"

namespace apibrm::theory {

struct CircleLaws {
  Vector rho, nu;  // state weights at the grid points, each summing to 1 (actions uniform under both)
};

BoundCheck check_circle_bound(const CircleGrid& grid, const std::vector<Matrix>& q, const std::vector<Matrix>& pis,
                              const CircleLaws& laws, const Matrix& q_star, double r_max, int r_grid = 21);

// Offline API-BRMε's iterates at the grid points: q[k] = Q̂_{k+1} of the result's record k (its values
// at x_i) and pi[k] = π_k = greedy(Q̂_k) (π_0 = action 0), k = 0..K−1: check_circle_bound's input.
struct CircleIterates {
  std::vector<Matrix> q, pi;
};
CircleIterates circle_iterates(const CircleGrid& grid, const ApiBrmResult& result, int num_actions);

// c(m1, m2; π) on the grid (pi_star and pi N × |A| rows of probabilities).
double circle_c1(const CircleGrid& grid, const CircleLaws& laws, const Matrix& pi_star, const Matrix& pi, int m1, int m2);

}  // namespace apibrm::theory
