// Coverage cases of the Bellman-residual estimator (bellman_residual.h, as `check rate` uses it on
// continuous domains): on the chain walk of the default config, Q̂₁ of API-BRMε and π₀ (the first
// policy evaluation, theory_checks/finite_run.h), n points (s, a) drawn as `check rate` draws them
// (transitions of the uniform behaviour in episodes of sampling.steps, whose law ν is uniform over
// the state-action pairs: the uniform initial state is stationary for the uniform walk) and 4
// next-state draws each. Truth: the exact ‖Q̂₁ − T^{π₀}Q̂₁‖²_{2,ν} and its root (bellman_residual.h on
// tabular_mdp.h).
#include <algorithm>
#include <cmath>
#include <memory>

#include "config/config.h"
#include "core/rl/sampling.h"
#include "core/rl/tabulate.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/coverage_cases.h"
#include "theory_checks/finite_run.h"

namespace apibrm::theory {

std::vector<CoverageCase> residual_coverage_cases() {
  constexpr int kDraws = 4;
  Config config = Config::defaults();
  config.set("api.iterations=1");
  auto run = std::make_shared<const FiniteRun>(finite_run(config));
  const ResidualNorms exact = bellman_residual(run->mdp, run->q[0], run->pi[0]);  // ν uniform
  CoverageCase c;
  c.estimator = "residual";
  c.name = "chain walk Q1";
  c.size_meaning = "points (s, a), 4 next states each";
  c.min_n = 100;
  c.parameters = {"l2_squared", "l2"};  // the interval of l2: the square roots of l2_squared's bounds
  c.truth = {exact.l2 * exact.l2, exact.l2};
  const int steps = static_cast<int>(config.integer("sampling.steps"));
  c.replicate = [run, steps](long n, double level, Rng& rng) {
    const Domain& domain = *run->setup.domain;
    const TableQFunction q(domain, run->q[0]);
    const TablePolicy pi(domain, run->pi[0]);
    std::vector<std::pair<State, Action>> points;
    for (const Transition& t : collect_transitions(domain, UniformPolicy(domain.num_actions()), n, steps, rng)) points.emplace_back(t.state, t.action);
    const ResidualEstimate e = estimate_bellman_residual(domain, q, pi, points, kDraws, rng, level);
    const double lo = e.l2_squared - e.l2_squared_half, hi = e.l2_squared + e.l2_squared_half;
    return std::vector<IntervalDraw>{{e.l2_squared, lo, hi}, {e.l2, std::sqrt(std::max(0.0, lo)), std::sqrt(std::max(0.0, hi))}};
  };
  return {c};
}

}  // namespace apibrm::theory
