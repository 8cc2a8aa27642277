// Coverage cases of `check concentrability`'s interval (concentrability_histogram.h): the chain walk
// of the default config started in state 1 (domain.initial_state = 1, so that ρ P^m is far from ν),
// ν = n transitions of the uniform behaviour in episodes of sampling.steps (as the check samples
// it), μ_m = ρ (P^π)^m from n trajectories, one histogram cell per state (bins = |S|) and action.
// π: the uniform behaviour, or the optimal policy. Truth: the exact c(m) = ‖d(ρ(P^π)^m)/dν‖_{2,ν}
// of concentrability.h with ν the exact law of the episodes' transitions,
//   ν = (1/steps) Σ_{t<steps} ρ_u M_u^t  (M_u the state-action kernel of the uniform behaviour),
// for n a multiple of steps (the case's sizes are).
#include <memory>

#include "config/config.h"
#include "config/setup.h"
#include "core/rl/sampling.h"
#include "core/rl/tabulate.h"
#include "theory_checks/concentrability.h"
#include "theory_checks/concentrability_histogram.h"
#include "theory_checks/coverage_cases.h"

namespace apibrm::theory {

namespace {

constexpr int kSteps[] = {0, 1, 2, 5};

struct ChainCase {
  Setup setup;
  TabularMdp mdp;
  int steps = 0;
};

// ρ ⊗ π on state-action pairs, index s·|A| + a.
Vector start_law(const ChainCase& w, const TabularPolicy& pi) {
  const int na = w.mdp.num_actions();
  Vector rho = Vector::Zero(w.mdp.num_states() * na);
  Rng any(0);  // domain.initial_state = 1: the initial state is fixed
  const Index s0 = w.setup.domain->tabular_index(w.setup.domain->initial_state(any));
  for (int a = 0; a < na; ++a) rho(s0 * na + a) = pi(s0, a);
  return rho;
}

// The law of the transitions `collect_transitions` returns (episodes of `steps` from ρ).
Vector episode_law(const ChainCase& w) {
  const int na = w.mdp.num_actions();
  const TabularPolicy uniform = TabularPolicy::Constant(w.mdp.num_states(), na, 1.0 / na);
  const Matrix M = state_action_kernel(w.mdp, uniform);
  Eigen::RowVectorXd d = start_law(w, uniform).transpose(), sum = Eigen::RowVectorXd::Zero(d.size());
  for (int t = 0; t < w.steps; ++t, d = d * M) sum += d;
  return sum.transpose() / w.steps;
}

CoverageCase concentrability_case(std::shared_ptr<const ChainCase> w, const std::string& name, const TabularPolicy& pi, bool percentile) {
  CoverageCase c;
  c.estimator = "concentrability";
  c.name = name;
  c.size_meaning = "transitions of nu and trajectories of mu (a multiple of sampling.steps)";
  c.min_n = 1000;
  const Vector rho = start_law(*w, pi), nu = episode_law(*w);
  for (int m : kSteps) {
    c.parameters.push_back("c(" + std::to_string(m) + ")");
    c.truth.push_back(concentrability_c1(w->mdp, rho, nu, pi, pi, 0, m));
  }
  const auto kind = percentile ? ConcentrabilityInterval::percentile : ConcentrabilityInterval::basic;
  c.replicate = [w, pi, kind](long n, double level, Rng& rng) {
    const Domain& domain = *w->setup.domain;
    const TablePolicy policy(domain, pi);
    const StateActionSample nu = uniform_transition_sample(domain, n, w->steps, rng);
    const CellHistogram cells(nu, static_cast<int>(w->mdp.num_states()));
    const std::vector<StateActionSample> mus = propagate_distribution(domain, policy, kSteps[3], n, rng);
    std::vector<IntervalDraw> out;
    for (int m : kSteps) {
      const StateActionSample& mu = mus[static_cast<size_t>(m)];
      const auto ci = histogram_concentrability_interval(mu, nu, cells, w->steps, 200, rng(), level, kind);
      out.push_back({histogram_concentrability(mu, cells).c, ci[0], ci[1]});
    }
    return out;
  };
  return c;
}

}  // namespace

std::vector<CoverageCase> concentrability_coverage_cases(bool percentile) {
  Config config = Config::defaults();
  config.set("domain.initial_state=1");
  Setup setup = make_setup(config);
  TabularMdp mdp = *setup.domain->tabular();
  auto w = std::make_shared<const ChainCase>(ChainCase{std::move(setup), mdp, static_cast<int>(config.integer("sampling.steps"))});
  const int na = mdp.num_actions();
  const TabularPolicy uniform = TabularPolicy::Constant(mdp.num_states(), na, 1.0 / na);
  const TabularPolicy optimal = TabularMdp::to_stochastic(mdp.policy_iteration().policy, na);
  return {concentrability_case(w, "chain walk uniform pi", uniform, percentile),
          concentrability_case(w, "chain walk optimal pi", optimal, percentile)};
}

}  // namespace apibrm::theory
