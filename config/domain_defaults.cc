#include "config/domain_defaults.h"

#include <numbers>

#include "core/error.h"

namespace apibrm {

DomainDefaults domain_defaults(const std::string& name) {
  constexpr double pi = std::numbers::pi;
  DomainDefaults d;
  if (name == "inverted_pendulum") {
    // 5 × 5 initial states around upright; the score balances up to 300 s (3000 steps), §5.6.
    d.evaluation = {{-0.5, -0.5}, {0.5, 0.5}, {5, 5}};
    d.runs = 10;
    d.max_steps = 3000;
    d.slice = {{-pi / 2, -6.0}, {pi / 2, 6.0}, {41, 41}};
    d.trajectory_start = {0.2, 0.0};
    d.trajectory_steps = 3000;
  } else if (name == "cart_pole") {
    // θ ∈ {−0.1, 0, 0.1} × x ∈ {−1, 0, 1}, at rest; balancing up to 60 s (3000 steps), §5.7.
    d.evaluation = {{-0.1, 0, -1, 0}, {0.1, 0, 1, 0}, {3, 1, 3, 1}};
    d.runs = 10;
    d.max_steps = 3000;
    d.slice = {{-pi / 15, -pi, 0, 0}, {pi / 15, pi, 0, 0}, {41, 41, 1, 1}};
    d.trajectory_start = {0.05, 0, 0, 0};
    d.trajectory_steps = 3000;
  } else if (name == "car_on_hill") {
    // Ernst et al. 2005: the 289 states (0.125 i, 0.375 j), i, j ∈ −8..8; deterministic (1 run).
    d.evaluation = {{-1, -3}, {1, 3}, {17, 17}};
    d.runs = 1;
    d.max_steps = 300;
    d.slice = {{-1, -3}, {1, 3}, {61, 61}};
    d.trajectory_start = {-0.5, 0.0};
    d.trajectory_steps = 300;
  } else if (name == "bicycle_balance" || name == "bicycle_ride") {
    // §5.9: S₀ = {(0, 0, 0, 0, ψ₀)}, ψ₀ ∈ [−π, π] (8 headings, π/4 apart); trials of 50 s (5000 steps).
    d.evaluation = {{0, 0, 0, 0, -pi, 0, 0}, {0, 0, 0, 0, 3 * pi / 4, 0, 0}, {1, 1, 1, 1, 8, 1, 1}};
    d.runs = 10;
    d.max_steps = 5000;
    d.slice = {{-pi / 15, -2, 0, 0, 0, 0, 0}, {pi / 15, 2, 0, 0, 0, 0, 0}, {41, 41, 1, 1, 1, 1, 1}};
    // Fig. 5.23 / 5.25: the final policy from (0, 0, 0, 0, π/2) over 500 s.
    d.trajectory_start = {0, 0, 0, 0, pi / 2, 0, 0};
    d.trajectory_steps = 50000;
  } else {
    throw ConfigError("domain.name = \"" + name + "\": no evaluation defaults; set evaluation.grid_low, grid_high, grid_counts");
  }
  return d;
}

}  // namespace apibrm
