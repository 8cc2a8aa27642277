// From a dataset and a next-state policy to the SVR samples of API-BRMε.
//   per_transition — one sample per distinct transition (thesis eqs. 3.37-3.38, 3.52): target r_t,
//                    Ψ̂_t = Φ(s_t,a_t) − γ(1 − d_t) Σ_a' π(a'|s'_t) Φ(s'_t,a'); identical
//                    transitions merge into one sample with C_t = multiplicity·C (DEVIATIONS K8).
//   merged_sa      — the thesis' §3.11 formulation (eqs. 3.74-3.79): one sample per distinct (s,a)
//                    with the empirical averages R̄_i = Σ_j (n_ij/n_i) r̄_ij and
//                    Ψ̄_i = Σ_j (n_ij/n_i) Ψ̂_ij, box bound C_i = n_i·C.
// The bias coefficient of every sample is the sum of its expansion coefficients (1 − γ(1 − d_t),
// or its average over a merged group), or 1 − γ under the thesis reading (BellmanReadings).
//   requires: a non-empty data set of the map's domain; γ in [0, 1); the next-state policy over
//             the domain's actions; for NextStateTerm::expectation a map with law points, a domain
//             with next_state_law and a constant next-state policy (ConfigError naming
//             sampling.next_state otherwise).
//   ensures:  one sample per distinct transition (per_transition) or per distinct (s, a)
//             (merged_sa), count ≥ 1 each, Σ count = n; target, bias_coef, count of the
//             expansion's size; bias_coef > 0 for γ < 1; problem(C) has C_t = count_t·C.
#pragma once

#include <memory>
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

// Two readings of the thesis' residual that change verdicts (docs/DEVIATIONS.md K1, K9):
//   bias coefficient — absorbing: c_t = 1 − γ(1 − d_t), the sum of the expansion's coefficients;
//                      thesis: c_t = 1 − γ for every sample, as printed in eqs. 3.45-3.52.
//   terminal         — absorbing: no next-state term after a terminal transition (Q(terminal) = 0);
//                      bootstrap: the −γ Σ π Φ(s′, a′) term is kept (the formulas without a special case).
//   next-state policy — greedy: π = π̂(·, Q̂) (Algorithms 1 and 3); epsilon_greedy: π(a′|s′) mixes
//                      the greedy action with the uniform one, the term averaged over a′ (I6).
enum class BiasCoefficient { absorbing, thesis };
enum class NextStatePolicy { greedy, epsilon_greedy };
enum class TerminalReading { absorbing, bootstrap };
BiasCoefficient parse_bias_coefficient(const std::string& name);  // "absorbing" | "thesis"
TerminalReading parse_terminal_reading(const std::string& name);  // "absorbing" | "bootstrap"
std::string to_string(BiasCoefficient b);
std::string to_string(TerminalReading t);
NextStatePolicy parse_next_state_policy(const std::string& name);  // "greedy" | "epsilon_greedy"
std::string to_string(NextStatePolicy p);

// The next-state term of Ψ̂ (sampling.next_state; docs/DEVIATIONS.md T15):
//   sampled     — Σ_a′ π(a′|s′_t) Φ(s′_t, a′) at the transition's sampled s′_t (the thesis);
//   expectation — its conditional expectation given (s_t, a_t), exactly: Σ_a′ π(a′) E Φ(s′, a′)
//                 through the map's law points (Domain::next_state_law, periodic_kernel.h), for a
//                 next-state policy that does not depend on the state (Policy::constant_distribution);
//                 the sampled s′_t are then left out of the samples (and of their grouping).
enum class NextStateTerm { sampled, expectation };
NextStateTerm parse_next_state_term(const std::string& name);  // "sampled" | "expectation"
std::string to_string(NextStateTerm t);

struct BellmanReadings {
  BiasCoefficient bias = BiasCoefficient::thesis;  // as printed (DEVIATIONS K1)
  TerminalReading terminal = TerminalReading::absorbing;
  NextStatePolicy next_state = NextStatePolicy::greedy;
  double next_state_epsilon = 0.1;  // for epsilon_greedy
  NextStateTerm next_term = NextStateTerm::sampled;  // sampling.next_state
  // c_t of a sample of which a fraction `bootstrapped` of its transitions keep the next-state term:
  // absorbing gives 1 − γ·bootstrapped, the sum of the expansion's coefficients in exact arithmetic
  // (Σ_a′ π(a′|s′) = 1), computed from the count so that rounding in the π weights cannot make
  // equal coefficients differ (which the incremental solver's degeneracy test would see).
  double bias_coefficient(double bootstrapped, double gamma) const {
    return bias == BiasCoefficient::thesis ? 1.0 - gamma : 1.0 - gamma * bootstrapped;
  }
  bool bootstraps(bool terminal) const { return !terminal || this->terminal == TerminalReading::bootstrap; }
  // The policy of the next-state term, derived from the current Q̂.
  std::unique_ptr<Policy> next_policy(std::shared_ptr<const QFunction> q, int num_actions) const;
};

struct BellmanSamples {
  BellmanExpansion expansion;
  Vector target;              // r_t or R̄_i
  Vector bias_coef;           // c_t
  std::vector<Index> count;   // transitions behind each sample (multiplicity or n_i)
  // The SVR problem with C_t = count·C.
  svr::Problem problem(double C, const svr::ProblemSettings& settings) const;
};

BellmanSamples build_bellman_samples(const Dataset& data, const StateActionMap& map, const Policy& next_policy,
                                     double gamma, Formulation formulation, const BellmanReadings& readings = {});

}  // namespace apibrm
