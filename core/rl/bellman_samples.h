// From a dataset and a next-state policy to the SVR samples of API-BRMε.
//   per_transition — one sample per distinct transition (thesis eqs. 3.37-3.38, 3.52): target r_t,
//                    Ψ̂_t = Φ(s_t,a_t) − γ(1 − d_t) Σ_a' π(a'|s'_t) Φ(s'_t,a'); identical
//                    transitions merge into one sample with C_t = multiplicity·C (DEVIATIONS K8).
//   merged_sa      — the thesis' §3.11 formulation (eqs. 3.74-3.79): one sample per distinct (s,a)
//                    with the empirical averages R̄_i = Σ_j (n_ij/n_i) r̄_ij and
//                    Ψ̄_i = Σ_j (n_ij/n_i) Ψ̂_ij, box bound C_i = n_i·C.
// The bias coefficient of every sample is the sum of its expansion coefficients
// (1 − γ(1 − d_t), or its average over a merged group).
#pragma once

#include <string>
#include <vector>

#include "core/kernels/bellman_kernel.h"
#include "core/mdp/transition.h"
#include "core/rl/policy.h"
#include "core/svr/problem.h"

namespace apibrm {

enum class Formulation { per_transition, merged_sa };
Formulation parse_formulation(const std::string& name);  // "per_transition" | "merged_sa"
std::string to_string(Formulation f);

struct BellmanSamples {
  BellmanExpansion expansion;
  Vector target;              // r_t or R̄_i
  Vector bias_coef;           // c_t
  std::vector<Index> count;   // transitions behind each sample (multiplicity or n_i)
  // The SVR problem with C_t = count·C.
  svr::Problem problem(double C, const svr::ProblemSettings& settings) const;
};

BellmanSamples build_bellman_samples(const Dataset& data, const StateActionMap& map, const Policy& next_policy,
                                     double gamma, Formulation formulation);

}  // namespace apibrm
