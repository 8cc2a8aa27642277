// The learner of a run (experiment.algorithm) and the baselines' options read from a config:
// lspi.* for LSPI and LSBRM (core/rl/baselines/lspi.h) with their linear architecture, fqi.* for
// fitted Q iteration with extremely randomised trees (core/rl/baselines/fitted_q.h).
// Where a config leaves the basis empty it is the literature's for the domain, else a documented
// grid of ours (docs/REFERENCE.md, "Baselines"):
//   chain_walk         1, s, s² per action (Lagoudakis & Parr 2003, thesis line 8034)
//   inverted_pendulum  constant + 3 × 3 RBFs on {−π/4, 0, π/4} × {−1, 0, 1}, σ = 1 (thesis 8107-8112)
//   car_on_hill        constant + 13 × 13 RBFs on [−1, 1] × [−3, 3] (Buşoniu et al.'s 13 × 13
//                      grid, thesis line 8423, with Gaussians for their bilinear interpolation)
//   cart_pole          constant + 3⁴ RBFs on θ, θ̇, x, ẋ
//   bicycle_balance    constant + 3⁴ RBFs on ω, ω̇, θ, θ̇ (9 actions: 738 weights)
//   bicycle_ride       the same and ψ (3⁵ centres, 2196 weights)
// The widths are the grid spacings unless the literature gives them. lspi.basis = "grid" is the
// one-hot cell of a uniform grid over the same box (a tabular discretisation), counts as given;
// "bilinear" is multilinear interpolation on the same nodes (Buşoniu et al.'s car: 13 × 13).
#pragma once

#include <string>

#include "config/config.h"
#include "core/mdp/domain.h"
#include "core/rl/baselines/fitted_q.h"
#include "core/rl/baselines/lspi.h"
#include "core/rl/baselines/q_learning.h"

namespace apibrm {

enum class Algorithm { api_brm, lspi, lsbrm, fqi_extra_trees, q_learning };
// The methods an algorithm runs: api_brm every one, lspi offline and online, lsbrm and
// fqi_extra_trees offline, q_learning online.
bool runs_offline(Algorithm a);
bool runs_online(Algorithm a);
std::string to_string(Algorithm a);
Algorithm parse_algorithm(const std::string& name);  // ConfigError naming experiment.algorithm otherwise
// experiment.algorithm, checked against experiment.method (ConfigError naming both).
Algorithm algorithm_of(const Config& c);
LspiSettings lspi_settings(const Config& c, Algorithm a);
// lspi.basis: "auto" (polynomial on chain_walk, rbf_grid elsewhere), or one architecture.
enum class BasisKind { automatic, polynomial, rbf_grid, grid, bilinear };
BasisKind parse_basis_kind(const std::string& name);  // ConfigError naming lspi.basis otherwise
LinearBasis linear_basis(const Config& c, const Domain& domain);
FqiSettings fqi_settings(const Config& c, int inputs);
QLearningSettings q_learning_settings(const Config& c);  // q_learning.*  // fqi.*; inputs: the state variables + 1 (the action)

}  // namespace apibrm
