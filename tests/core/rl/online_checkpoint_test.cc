// Checkpoints of online API-BRMε (core/rl/online_api_brm.h, OnlineCheckpoints): a run resumed from
// any saved state computes bit for bit what the uninterrupted run computes from there (the same
// reports, episodes and final Q̂), for the exact solver (merged samples with replacements, D₀ and
// repairs; per-transition samples), the tolerance and low-rank solvers with the exact one beside
// them, and growth;
// a damaged state is refused with InputError.
#include <gtest/gtest.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/domains/registry.h"
#include "core/rl/online_api_brm.h"

namespace apibrm {
namespace {

struct Learned {
  OnlineResult result;
  std::vector<std::pair<std::string, long>> saved;  // (state, step)
};

Learned run(const Domain& d, double sigma, const OnlineOptions& o, const std::string* resume = nullptr) {
  const StateActionMap map(d);
  Rng rng(resume ? 999 : 7);  // a resumed run takes its stream from the state
  Learned r;
  OnlineCheckpoints ck;
  ck.every_steps = 100;
  ck.save = [&](const std::string& state, long step) {
    r.saved.emplace_back(state, step);
    return true;
  };
  ck.resume = resume;
  r.result = online_api_brm(d, map, StateActionRbf::isotropic(map.dim(), sigma), o, rng, {}, {}, ck);
  return r;
}

Matrix q_at(const QFunction& q, const Domain& d, Rng& rng) {
  Matrix out(20, d.num_actions());
  for (Index i = 0; i < out.rows(); ++i) out.row(i) = q.values(d.initial_state(rng)).transpose();
  return out;
}

void expect_resumes_exactly(const Domain& d, double sigma, const OnlineOptions& o) {
  const Learned full = run(d, sigma, o);
  ASSERT_GE(full.saved.size(), 2u) << d.name();
  for (const size_t pick : {size_t{0}, full.saved.size() - 1}) {
    const auto& [state, step] = full.saved[pick];
    const Learned resumed = run(d, sigma, o, &state);
    ASSERT_EQ(resumed.result.reports.size(), full.result.reports.size()) << d.name() << " from step " << step;
    for (size_t i = 0; i < full.result.reports.size(); ++i) {
      const OnlineReport &a = full.result.reports[i], &b = resumed.result.reports[i];
      EXPECT_EQ(a.step, b.step);
      EXPECT_EQ(a.samples, b.samples);
      EXPECT_EQ(a.svr.objective, b.svr.objective) << "report " << i << " after resuming at " << step;
      EXPECT_EQ(a.svr.n_margin, b.svr.n_margin);
      EXPECT_EQ(a.svr.n_error, b.svr.n_error);
      EXPECT_EQ(a.svr.kkt_violation, b.svr.kkt_violation);
      EXPECT_TRUE(std::isnan(a.exact_q_gap) ? std::isnan(b.exact_q_gap) : a.exact_q_gap == b.exact_q_gap);
    }
    EXPECT_EQ(resumed.result.episodes, full.result.episodes);
    Rng r1(11), r2(11);
    EXPECT_EQ(q_at(*resumed.result.q, d, r1), q_at(*full.result.q, d, r2)) << d.name() << " from step " << step;
    // Later checkpoints are still saved, at the same steps.
    for (size_t i = 0; i < resumed.saved.size(); ++i) EXPECT_EQ(resumed.saved[i].second, full.saved[pick + 1 + i].second);
  }
}

TEST(OnlineCheckpoints, ChainWalkMergedSamplesWithInitialDataAndRepairs) {
  OnlineOptions o;
  o.steps = 600;
  o.initial_episodes = 3;
  o.repair_every = 150;
  expect_resumes_exactly(ChainWalk(), 1.0, o);
}

TEST(OnlineCheckpoints, PendulumPerTransitionExactSolver) {
  OnlineOptions o;
  o.steps = 700;
  o.episode_length = 300;
  o.explore_end_step = 500;
  expect_resumes_exactly(*make_domain("inverted_pendulum"), 0.5, o);
}

TEST(OnlineCheckpoints, BicycleToleranceSolverWithTheExactOneBeside) {
  OnlineOptions o;
  o.steps = 300;
  o.episode_length = 100;
  o.explore_end_step = 200;
  o.solver = OnlineSolver::tolerance;
  o.decomposition.tolerance = 1e-3;
  o.check_exact = true;
  expect_resumes_exactly(*make_domain("bicycle_balance", {{"random_psi", 1.0}}), 1.5, o);
}

TEST(OnlineCheckpoints, BicycleLowRankSolverWithTheExactOneBeside) {
  OnlineOptions o;
  o.steps = 400;
  o.episode_length = 100;
  o.explore_end_step = 200;
  o.solver = OnlineSolver::low_rank;
  o.low_rank.rank = 60;  // full before the end: both the growing and the full basis are resumed
  o.check_exact = true;
  expect_resumes_exactly(*make_domain("bicycle_balance", {{"random_psi", 1.0}}), 1.5, o);
}

TEST(OnlineCheckpoints, ChainWalkLowRankSolverWithInitialData) {
  OnlineOptions o;
  o.steps = 600;
  o.initial_episodes = 3;
  o.solver = OnlineSolver::low_rank;
  expect_resumes_exactly(ChainWalk(), 1.0, o);
}

TEST(OnlineCheckpoints, GrowthMethod) {
  OnlineOptions o;
  o.steps = 400;
  o.method = OnlineMethod::growth;
  o.evaluation.formulation = Formulation::per_transition;
  expect_resumes_exactly(ChainWalk(), 1.0, o);
}

TEST(OnlineCheckpoints, NoCheckpointAtTheLastStepAndDamagedStatesAreRefused) {
  OnlineOptions o;
  o.steps = 300;
  const ChainWalk cw;
  const Learned full = run(cw, 1.0, o);
  ASSERT_EQ(full.saved.size(), 2u);  // steps 100 and 200, not 300
  EXPECT_EQ(full.saved.back().second, 200);
  const std::string truncated = full.saved[0].first.substr(0, full.saved[0].first.size() / 2);
  EXPECT_THROW(run(cw, 1.0, o, &truncated), InputError);
  const std::string longer = full.saved[0].first + "x";
  EXPECT_THROW(run(cw, 1.0, o, &longer), InputError);
  const std::string other = "not a checkpoint";
  EXPECT_THROW(run(cw, 1.0, o, &other), InputError);
}

}  // namespace
}  // namespace apibrm
