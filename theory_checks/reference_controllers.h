// Reference controllers for the Chapter 5 domains, scored like a learned Q̂ (same grid, runs, caps,
// episode streams and actions): a reference, not a bound. A state a controller recovers from is
// recoverable; one it does not is "not shown recoverable".
//   grid_vi — value iteration on a regular grid of the raw state (theory_checks/grid_value_iteration),
//             the default for the 2-D domains (pendulum, car);
//   lqr     — the infinite-horizon (undiscounted) LQR of the noise-free linearisation at the upright
//             equilibrium, projected onto the actions by a one-step lookahead (theory_checks/lqr),
//             the default for the cart-pole and the bicycle. Undiscounted because the MDP's
//             γ = 0.98 at the bicycle's 0.01 s steps is a horizon of 0.5 s, too short to steer: with
//             it the riding bicycle turned away from the goal.
// Per domain, the box and node counts of grid_vi and the variables and cost scales of lqr are the
// table in reference_controllers.cc (docs/REFERENCE.md lists them under `apibrm reference`).
// requires: a config of a continuous domain (ConfigError otherwise, naming domain.name); nodes
//           one per state variable when given, ≥ 2 each; draws ≥ 0; lqr_r > 0.
// ensures:  q over the domain's actions, scored like any Q̂; iterations and last_change say how far
//           its value iteration or Riccati iteration went.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/mdp/domain.h"
#include "core/rl/q_function.h"

namespace apibrm::theory {

enum class ReferenceKind { automatic, grid_vi, lqr };
ReferenceKind parse_reference_kind(const std::string& name);  // "auto" | "grid_vi" | "lqr"

struct ReferenceSettings {
  ReferenceKind kind = ReferenceKind::automatic;
  std::vector<int> nodes;  // grid_vi: nodes per state variable (empty: the domain's)
  int draws = 0;           // grid_vi: next-state draws per node and action (0: 20, 1 on a noise-free domain)
  double lqr_r = 0.01;     // lqr: R = r·I on the centred action indicator
};

struct ReferenceController {
  std::shared_ptr<const QFunction> q;
  std::string kind;         // "grid_vi" or "lqr"
  std::string description;  // one line: the grid or the variables, scales and P's iterations
  int iterations = 0;       // value iteration sweeps or Riccati iterations
  double last_change = 0.0;
};

// Builds the controller for config's domain (domain.name and its parameters).
ReferenceController make_reference(const Config& config, const ReferenceSettings& settings, Rng& rng);

}  // namespace apibrm::theory
