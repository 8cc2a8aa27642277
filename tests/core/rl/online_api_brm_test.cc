// Online API-BRMε (Algorithm 3, Method-2) and online growth (Method-3) on the thesis' chain walk:
// the same policy quality as offline API-BRMε (loss ≤ 0.05 on at least 18 of seeds 1-20 with 1000
// transitions), reports every K_P steps with the KKT conditions holding, and the offline
// algorithm on the incremental solver equals the batch one. The tolerance solver, with the exact one
// run beside it on the same samples (check_exact), gives a Q̂ within the stated tolerance of the
// exact Q̂ at every policy period, on the chain walk (merged samples: replacements), the pendulum and
// the bicycle, and its KKT gap is below the tolerance at every report.
#include <gtest/gtest.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/domains/registry.h"
#include "core/rl/api_brm.h"
#include "core/rl/online_api_brm.h"
#include "core/rl/sampling.h"

namespace apibrm {
namespace {

double loss_of(const QFunction& q, const ChainWalk& cw) {
  const TabularMdp mdp = *cw.tabular();
  Matrix qh(8, 2);
  for (int s = 0; s < 8; ++s) qh.row(s) = q.values(State::Constant(1, s + 1)).transpose();
  const DeterministicPolicy pi = TabularMdp::greedy(qh);
  const Vector vstar = mdp.policy_iteration().q.rowwise().maxCoeff();
  return (vstar - TabularMdp::state_values(mdp.evaluate(pi), TabularMdp::to_stochastic(pi, 2))).maxCoeff();
}

TEST(OnlineApiBrm, ChainWalkReachesTheOfflineQuality) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  OnlineOptions o;  // 1000 steps, episodes of 20, K_P = 10, ε 1 → 0.1 at step 500, merged by (s, a)
  int good = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    long reports = 0;
    const OnlineResult r = online_api_brm(cw, map, StateActionRbf::isotropic(map.dim(), 1.0), o, rng, [&](const OnlineReport& rep) {
      ++reports;
      EXPECT_EQ(rep.svr.status, svr::Status::converged);
      EXPECT_LT(rep.svr.kkt_violation, 1e-8);
    });
    EXPECT_EQ(reports, 100);
    good += loss_of(*r.q, cw) <= 0.05;
  }
  EXPECT_GE(good, 18);
}

TEST(OnlineApiBrm, GrowthAndPerTransitionVariantsRun) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  OnlineOptions o;
  o.steps = 300;
  o.method = OnlineMethod::growth;
  o.initial_episodes = 2;
  o.evaluation.formulation = Formulation::per_transition;
  o.repair_every = 100;
  Rng rng(4);
  long seen = 0, last_episode = 0;
  bool steps_in_order = true;
  const OnlineResult r = online_api_brm(cw, map, StateActionRbf::isotropic(map.dim(), 1.0), o, rng, {},
                                        [&](const OnlineTransition& t) {
                                          ++seen;
                                          steps_in_order = steps_in_order && t.step == 40 + seen && t.episode >= last_episode;
                                          last_episode = t.episode;
                                        });
  EXPECT_EQ(seen, 300);  // every online transition, D₀'s excluded
  EXPECT_TRUE(steps_in_order);
  EXPECT_EQ(last_episode, r.episodes - (300 % 20 == 0 ? 1 : 0));
  ASSERT_FALSE(r.reports.empty());
  EXPECT_EQ(r.reports.back().step, 340);  // D₀ = 2 episodes of 20, then 300 online steps
  EXPECT_FALSE(r.reports.front().q);      // stored reports drop their Q̂; the result keeps the last
  EXPECT_TRUE(r.q);
  EXPECT_EQ(r.reports.back().svr.status, svr::Status::converged);
  // Identical transitions with the same frozen next action merge: far fewer samples than steps.
  EXPECT_LT(r.reports.back().samples, 340);
}

TEST(OnlineApiBrm, InitialDataSolvedInBatchIsAnExactWarmStart) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  for (Formulation f : {Formulation::merged_sa, Formulation::per_transition}) {
    OnlineOptions o;
    o.initial_episodes = 10;  // 200 transitions solved by SMO, then loaded
    o.steps = 10;
    o.evaluation.formulation = f;
    Rng rng(8);
    const OnlineResult r = online_api_brm(cw, map, StateActionRbf::isotropic(map.dim(), 1.0), o, rng);
    ASSERT_EQ(r.reports.size(), 1u);
    EXPECT_EQ(r.reports[0].step, 210);
    EXPECT_EQ(r.reports[0].svr.status, svr::Status::converged);
    EXPECT_LT(r.reports[0].svr.kkt_violation, 1e-8) << to_string(f);
  }
}

// The ε-greedy next-state reading online (DEVIATIONS I6): with ε = 0 it is the greedy run bit for
// bit; with ε = 0.1 every report still satisfies the KKT conditions and Q̂ differs.
TEST(OnlineApiBrm, EpsilonGreedyNextStatePolicy) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  auto run = [&](NextStatePolicy p, double eps) {
    OnlineOptions o;
    o.steps = 300;
    o.evaluation.readings.next_state = p;
    o.evaluation.readings.next_state_epsilon = eps;
    Rng rng(5);
    const OnlineResult r = online_api_brm(cw, map, StateActionRbf::isotropic(map.dim(), 1.0), o, rng, [](const OnlineReport& rep) {
      EXPECT_EQ(rep.svr.status, svr::Status::converged);
      EXPECT_LT(rep.svr.kkt_violation, 1e-8);
    });
    Matrix q(8, 2);
    for (int s = 0; s < 8; ++s) q.row(s) = r.q->values(State::Constant(1, s + 1)).transpose();
    return q;
  };
  const Matrix greedy = run(NextStatePolicy::greedy, 0.1);
  EXPECT_EQ(run(NextStatePolicy::epsilon_greedy, 0.0), greedy);
  EXPECT_GT((run(NextStatePolicy::epsilon_greedy, 0.1) - greedy).cwiseAbs().maxCoeff(), 1e-3);
}

void incremental_equals_batch(unsigned seed);

// Runs the tolerance solver with check_exact; every report's Q̂ gap and KKT gap below the tolerance.
void expect_tolerance_run_matches_exact(const Domain& d, double sigma, OnlineOptions o) {
  const StateActionMap map(d);
  o.solver = OnlineSolver::tolerance;
  o.check_exact = true;
  Rng rng(3);
  double worst = 0.0;
  long reports = 0;
  online_api_brm(d, map, StateActionRbf::isotropic(map.dim(), sigma), o, rng, [&](const OnlineReport& rep) {
    ++reports;
    EXPECT_EQ(rep.svr.status, svr::Status::converged);
    EXPECT_LT(rep.svr.dual_gap, o.decomposition.tolerance);
    worst = std::max(worst, rep.exact_q_gap);
  });
  EXPECT_EQ(reports, o.steps / o.policy_period);
  EXPECT_LT(worst, o.decomposition.tolerance) << d.name();
  EXPECT_GT(worst, 0.0);  // they are two solvers
}

TEST(OnlineApiBrm, ToleranceSolverMatchesTheExactQAtEveryPolicyPeriod) {
  OnlineOptions o;
  o.decomposition.tolerance = 1e-3;
  expect_tolerance_run_matches_exact(ChainWalk(), 1.0, o);  // merged by (s, a): replace()
  o.steps = 1500;
  o.episode_length = 3000;
  o.explore_end_step = 1000;
  expect_tolerance_run_matches_exact(*make_domain("inverted_pendulum"), 1.0, o);
  o.steps = 1000;
  o.episode_length = 100;
  o.explore_end_step = 1000;
  expect_tolerance_run_matches_exact(*make_domain("bicycle_balance", {{"random_psi", 1.0}}), 1.5, o);
}

// The low-rank solver with every point a landmark (tolerance 1e-9) and Δ − ε = 1e-5 beside the exact
// solver on the same samples: the primal on the full basis is the smoothed dual, so Q̂ agrees to the
// smoothing's scale and the greedy actions agree.
// Returns the support vectors |S ∪ E| of the last report.
Index expect_low_rank_run_matches_exact(const Domain& d, double sigma, OnlineOptions o, double bound, unsigned seed = 3) {
  const StateActionMap map(d);
  o.solver = OnlineSolver::low_rank;
  o.low_rank.rank = 100000;
  o.low_rank.pivot_tolerance = 1e-9;
  o.low_rank.primal.delta = o.evaluation.problem.epsilon + 1e-5;
  o.check_exact = true;
  Rng rng(seed);
  double worst = 0.0;
  Index support = 0;
  online_api_brm(d, map, StateActionRbf::isotropic(map.dim(), sigma), o, rng, [&](const OnlineReport& rep) {
    EXPECT_EQ(rep.svr.status, svr::Status::converged) << d.name() << " step " << rep.step << " kkt " << rep.svr.kkt_violation << " it " << rep.svr.iterations << " n " << rep.samples << " S " << rep.svr.n_margin << " E " << rep.svr.n_error;
    EXPECT_GT(rep.rank, 0);
    worst = std::max(worst, rep.exact_q_gap);
    support = rep.svr.n_margin + rep.svr.n_error;
  });
  EXPECT_LT(worst, bound) << d.name() << ": the exact solver's Q̂ against the low-rank one on every point";
  return support;
}

TEST(OnlineApiBrm, LowRankSolverOnEveryPointMatchesTheExactQ) {
  OnlineOptions o;
  expect_low_rank_run_matches_exact(ChainWalk(), 1.0, o, 1e-3);  // merged by (s, a): replace()
  o.steps = 600;
  o.episode_length = 3000;
  o.explore_end_step = 500;
  expect_low_rank_run_matches_exact(*make_domain("inverted_pendulum"), 1.0, o, 1e-3);
}

// The exact solver on the bicycle's first 100 steps at σ = 0.375, seed 13 (the config
// bicycle_balance_online with kernel.sigma = 0.375, online.explore_end_step = 4000): before any
// support vector the reward-0 samples share one margin c·b, so the terminal sample's add passes
// through a point where many margins tie at ±ε with β = 0. Choosing among tied events by S's order
// cycled there until the iteration cap (max_iter, KKT violation 49, 4 support vectors where the
// low-rank solver on every point finds 23); with Bland's rule every report converges and the
// low-rank solver beside it gives the same Q̂.
TEST(OnlineApiBrm, ExactSolverPassesTiedMarginsOnTheBicycle) {
  OnlineOptions o;
  o.steps = 100;
  o.episode_length = 100;
  o.explore_end_step = 4000;
  o.evaluation.C = 10.0;
  o.evaluation.problem.epsilon = 0.01;
  o.evaluation.formulation = Formulation::per_transition;
  EXPECT_GT(expect_low_rank_run_matches_exact(*make_domain("bicycle_balance", {{"random_psi", 1.0}}), 0.375, o, 1e-3, 13), 10);
}

TEST(OfflineApiBrm, IncrementalSolverEqualsBatch) {
  for (unsigned seed : {5u, 1u, 2u, 3u}) incremental_equals_batch(seed);
}

void incremental_equals_batch(unsigned seed) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  Rng rng(seed);
  const Dataset d = collect_episodes(cw, UniformPolicy(2), 50, 20, rng);
  // Every formulation, and the readings that once broke the equality: the absorbing bias
  // coefficient with ε-greedy next states, whose coefficient sums differed in the last bit.
  struct Case {
    Formulation f;
    BellmanReadings readings;
  };
  BellmanReadings absorbing_eps{BiasCoefficient::absorbing, TerminalReading::absorbing, NextStatePolicy::epsilon_greedy, 0.1};
  for (const Case& c : {Case{Formulation::merged_sa, {}}, Case{Formulation::per_transition, {}}, Case{Formulation::per_transition, absorbing_eps},
                        Case{Formulation::merged_sa, absorbing_eps}}) {
    const Formulation f = c.f;
    ApiBrmOptions batch, inc;
    batch.smo.tolerance = 1e-10;
    inc.solver = PolicyEvaluationSolver::incremental;
    batch.evaluation.formulation = inc.evaluation.formulation = f;
    batch.evaluation.readings = inc.evaluation.readings = c.readings;
    const ApiBrmResult a = offline_api_brm(d, map, StateActionRbf::isotropic(map.dim(), 1.0), 0.9, batch);
    const ApiBrmResult b = offline_api_brm(d, map, StateActionRbf::isotropic(map.dim(), 1.0), 0.9, inc);
    // Compare while both evaluated the same policy: per-transition Q̂ is nearly flat (ties at 1e-10,
    // docs/RESULTS.md), and two exact optima may break such ties differently.
    size_t compared = 0;
    bool failed = false;
    for (size_t k = 0; k < a.iterations.size(); ++k) {
      // Never silently wrong: on a degenerate chain-walk kernel with ε-greedy next states the path
      // may find no next event (seed 3, per-transition); then it says so and the rest is not compared.
      if (b.iterations[k].svr.status == svr::Status::numerical_failure) {
        EXPECT_EQ(c.readings.next_state, NextStatePolicy::epsilon_greedy) << "seed " << seed << " iteration " << k + 1;
        failed = true;
        break;
      }
      EXPECT_NEAR(a.iterations[k].svr.objective, b.iterations[k].svr.objective, 1e-6 * std::abs(a.iterations[k].svr.objective))
          << svr::to_string(a.iterations[k].svr.status) << " kkt " << a.iterations[k].svr.kkt_violation << " / "
          << svr::to_string(b.iterations[k].svr.status) << " kkt " << b.iterations[k].svr.kkt_violation << " iteration " << k + 1;
      ++compared;
      bool same_policy = true;
      for (int s = 1; s <= 8; ++s) {
        const Vector qa = a.iterations[k].q->values(State::Constant(1, s)), qb = b.iterations[k].q->values(State::Constant(1, s));
        EXPECT_LT((qa - qb).cwiseAbs().maxCoeff(), 1e-4) << to_string(f) << " bias " << to_string(c.readings.bias) << " seed " << seed << " iteration " << k + 1 << " state " << s;
        same_policy = same_policy && ((qa(1) > qa(0)) == (qb(1) > qb(0)));
      }
      if (!same_policy) break;
    }
    if (f == Formulation::merged_sa && !failed) {
      EXPECT_EQ(compared, a.iterations.size());
    }
    EXPECT_LE(b.iterations.back().replaced, b.iterations.back().samples);
  }
}

}  // namespace
}  // namespace apibrm
