// Offline API-BRMε (Algorithm 1) and its pieces: Bellman samples (merging, targets, bias
// coefficients, terminal transitions), the Q̂ reconstruction of eq. (3.72), and the learned
// chain-walk policy against the exact optimum.
#include <gtest/gtest.h>

#include "core/domains/chain_walk/chain_walk.h"
#include "core/error.h"
#include "core/kernels/bellman_kernel.h"
#include "core/rl/api_brm.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/sampling.h"
#include "core/svr/smo.h"

namespace apibrm {
namespace {

State st(double s) { return State::Constant(1, s); }

TEST(BellmanSamples, MergingRules) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  const UniformPolicy uniform(2);
  Dataset d = {{st(3), 1, 1.0, st(4), false}, {st(3), 1, 1.0, st(4), false}, {st(3), 1, 1.0, st(2), false},
               {st(5), 0, 1.0, st(4), true}};
  const BellmanSamples per = build_bellman_samples(d, map, uniform, 0.9, Formulation::per_transition, {BiasCoefficient::absorbing});
  ASSERT_EQ(per.target.size(), 3);  // the two identical transitions merge
  EXPECT_EQ(per.count, (std::vector<Index>{2, 1, 1}));
  EXPECT_NEAR(per.bias_coef(0), 0.1, 1e-15);
  EXPECT_NEAR(per.bias_coef(2), 1.0, 1e-15);  // terminal: c_t = 1
  const svr::Problem p = per.problem(2.0, svr::ProblemSettings{0.01, true});
  EXPECT_EQ(p.box(0), 4.0);  // multiplicity · C
  const BellmanSamples merged = build_bellman_samples(d, map, uniform, 0.9, Formulation::merged_sa);
  ASSERT_EQ(merged.target.size(), 2);  // (3,R) and (5,L)
  EXPECT_EQ(merged.count, (std::vector<Index>{3, 1}));
  EXPECT_NEAR(merged.target(0), 1.0, 1e-15);
  // Ψ̄ for (3,R): Φ(3,R) − 0.9·[(2/3)·½(Φ(4,L)+Φ(4,R)) + (1/3)·½(Φ(2,L)+Φ(2,R))]
  double neg = 0.0;
  for (Index k = merged.expansion.offsets[0]; k < merged.expansion.offsets[1]; ++k)
    if (merged.expansion.coef[static_cast<size_t>(k)] < 0) neg += merged.expansion.coef[static_cast<size_t>(k)];
  EXPECT_NEAR(neg, -0.9, 1e-15);
  EXPECT_EQ(merged.expansion.offsets[1] - merged.expansion.offsets[0], 5);
}

TEST(BellmanSamples, BadDataIsRejected) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  const UniformPolicy uniform(2);
  EXPECT_THROW(build_bellman_samples({}, map, uniform, 0.9, Formulation::merged_sa), ConfigError);
  Dataset nan = {{st(std::nan("")), 0, 0.0, st(1), false}};
  EXPECT_THROW(build_bellman_samples(nan, map, uniform, 0.9, Formulation::merged_sa), InputError);
  Dataset ok = {{st(2), 0, 0.0, st(1), false}};
  EXPECT_THROW(build_bellman_samples(ok, map, uniform, 1.0, Formulation::merged_sa), ConfigError);
}

// The first policy evaluation on chain-walk data (greedy on Q̂ ≡ 0, C = 1, ε = 0.01, σ = 1).
struct ChainWalkProblem {
  svr::Problem problem;
  BellmanKernel kernel;
};
ChainWalkProblem first_evaluation(const StateActionMap& map, unsigned seed, int episodes, Formulation f) {
  Rng rng(seed);
  const Dataset d = collect_episodes(ChainWalk(), UniformPolicy(2), episodes, 20, rng);
  const GreedyPolicy greedy(std::make_shared<ZeroQFunction>(2), 2);
  BellmanSamples bs = build_bellman_samples(d, map, greedy, 0.9, f);
  svr::Problem p = bs.problem(1.0, svr::ProblemSettings{0.01, true});
  return {std::move(p), BellmanKernel(StateActionRbf::isotropic(map.dim(), 1.0), std::move(bs.expansion))};
}

TEST(ApiBrm, QReconstructionIsBetaTimesHatKernelPlusBias) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  const ChainWalkProblem cp = first_evaluation(map, 3, 10, Formulation::per_transition);
  const svr::Problem& p = cp.problem;
  const StateActionRbf rbf = StateActionRbf::isotropic(map.dim(), 1.0);
  const BellmanKernel& k = cp.kernel;
  const svr::Solution sol = svr::solve_smo(k, p);
  const KernelQFunction q(map, rbf, k.expansion().points, k.expansion().point_weights(sol.beta), sol.bias);
  for (int s = 1; s <= 8; ++s)
    for (int a = 0; a < 2; ++a)
      EXPECT_NEAR(q.value(st(s), a), sol.beta.dot(k.hat(map(st(s), a))) + sol.bias, 1e-12);  // eq. (3.69)
}

std::string learn(unsigned seed, Formulation f, double* loss = nullptr,
                  PolicyEvaluationSolver solver = PolicyEvaluationSolver::batch) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  Rng rng(seed);
  const Dataset d = collect_episodes(cw, UniformPolicy(2), 50, 20, rng);
  ApiBrmOptions o;
  o.evaluation.formulation = f;
  o.solver = solver;
  const ApiBrmResult r = offline_api_brm(d, map, StateActionRbf::isotropic(map.dim(), 1.0), 0.9, o);
  EXPECT_EQ(r.iterations.size(), 4u);
  const TabularMdp mdp = *cw.tabular();
  Matrix qh(8, 2);
  for (int s = 0; s < 8; ++s) qh.row(s) = r.q->values(st(s + 1)).transpose();
  const DeterministicPolicy pi = TabularMdp::greedy(qh);
  if (loss) {
    const Vector vstar = mdp.policy_iteration().q.rowwise().maxCoeff();
    const Vector vpi = TabularMdp::state_values(mdp.evaluate(pi), TabularMdp::to_stochastic(pi, 2));
    *loss = (vstar - vpi).maxCoeff();
  }
  std::string out;
  for (Action a : pi) out += a ? 'R' : 'L';
  return out;
}

TEST(ApiBrm, ChainWalkThesisSetUpFindsTheOptimalPolicy) {
  int optimal = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    double loss = 0.0;
    const std::string pi = learn(seed, Formulation::merged_sa, &loss);
    optimal += pi == "RRRRLLLL";
    EXPECT_LE(loss, 0.05) << "seed " << seed << " policy " << pi;
  }
  EXPECT_GE(optimal, 4);
}

TEST(Policies, EpsilonGreedyDistributionAndSampling) {
  // Q(s, ·) = (0, 1): greedy picks action 1; ε-greedy puts 1 − ε + ε/2 on it.
  struct Fixed final : QFunction {
    Vector values(const State&) const override { return Vector::LinSpaced(2, 0.0, 1.0); }
  };
  const auto q = std::make_shared<Fixed>();
  const EpsilonGreedyPolicy pi(q, 2, 0.2);
  const Vector p = pi.distribution(st(1));
  EXPECT_NEAR(p(0), 0.1, 1e-15);
  EXPECT_NEAR(p(1), 0.9, 1e-15);
  Rng rng(1);
  int ones = 0;
  for (int k = 0; k < 100000; ++k) ones += pi.sample(st(1), rng);
  EXPECT_NEAR(ones / 100000.0, 0.9, 5 * std::sqrt(0.09 / 100000));
  EXPECT_EQ(GreedyPolicy(q, 2).action(st(1)), 1);
  EXPECT_THROW(EpsilonGreedyPolicy(q, 2, 1.5), ConfigError);
}

TEST(ApiBrm, EpsilonGreedyNextStatePolicyAveragesOverActions) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  Rng rng(2);
  const Dataset d = collect_episodes(cw, UniformPolicy(2), 50, 20, rng);
  ApiBrmOptions o;
  o.evaluation.readings.next_state = NextStatePolicy::epsilon_greedy;
  o.evaluation.readings.next_state_epsilon = 0.1;
  const ApiBrmResult r = offline_api_brm(d, map, StateActionRbf::isotropic(map.dim(), 1.0), 0.9, o);
  // Both next-state actions enter every Bellman feature: all 16 (s, a) points are in the expansion.
  EXPECT_EQ(r.iterations.back().points, 16);
  for (const auto& rec : r.iterations) EXPECT_EQ(rec.svr.status, svr::Status::converged);
}

// The primal solver (Δ = ε + 10⁻³) learns the batch solver's policy, and on a Bellman kernel (merged
// samples: per-sample c_t and C_t, a singular K̃) it equals SMO on K̃ + diag((Δ − ε)/C_t).
TEST(ApiBrm, PrimalSolverLearnsTheBatchPolicy) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    double batch_loss = 0.0, primal_loss = 0.0;
    const std::string batch = learn(seed, Formulation::merged_sa, &batch_loss);
    const std::string primal = learn(seed, Formulation::merged_sa, &primal_loss, PolicyEvaluationSolver::primal);
    EXPECT_EQ(primal, batch) << "seed " << seed;
    EXPECT_NEAR(primal_loss, batch_loss, 1e-9) << "seed " << seed;
  }
}

TEST(ApiBrm, PrimalOnTheBellmanKernelIsSmoOnTheShiftedKernel) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  const ChainWalkProblem cp = first_evaluation(map, 5, 30, Formulation::merged_sa);
  const svr::Problem& p = cp.problem;
  const BellmanKernel& k = cp.kernel;
  svr::PrimalSettings ps;
  ps.delta = 0.01 + 1e-3;
  const svr::Solution primal = svr::solve_primal_newton(k, p, ps);
  ASSERT_EQ(primal.info.status, svr::Status::converged);
  Matrix shifted = k.to_dense();
  for (Index t = 0; t < shifted.rows(); ++t) shifted(t, t) += 1e-3 / p.box(t);
  svr::SmoSettings ss;
  ss.tolerance = 1e-10;
  const svr::Solution dual = svr::solve_smo(DenseKernelMatrix(shifted), p, ss);
  EXPECT_LT((primal.beta - dual.beta).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(primal.bias, dual.bias, 1e-6);
}

// The low-rank solver with every point a landmark (16 (s, a) points, rank 1000, tolerance 10⁻¹²)
// solves the primal's problem: the same Q̂_k at every iteration as the primal from scratch, though it
// keeps its solution across iterations and re-solves only the changed samples.
ApiBrmResult chain_walk_api(unsigned seed, const ApiBrmOptions& o) {
  const ChainWalk cw;
  const StateActionMap map(cw);
  Rng rng(seed);
  const Dataset d = collect_episodes(cw, UniformPolicy(2), 50, 20, rng);
  return offline_api_brm(d, map, StateActionRbf::isotropic(map.dim(), 1.0), 0.9, o);
}

TEST(ApiBrm, LowRankWithEveryPointALandmarkIsThePrimal) {
  ApiBrmOptions primal, low;
  primal.solver = PolicyEvaluationSolver::primal;
  low.solver = PolicyEvaluationSolver::low_rank;
  low.low_rank.pivot_tolerance = 1e-12;
  low.low_rank.primal.tolerance = 1e-12;
  primal.primal.tolerance = 1e-12;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const ApiBrmResult a = chain_walk_api(seed, primal), b = chain_walk_api(seed, low);
    ASSERT_EQ(a.iterations.size(), b.iterations.size());
    for (size_t k = 0; k < a.iterations.size(); ++k) {
      EXPECT_EQ(b.iterations[k].rank, 16) << "seed " << seed << " iteration " << k;
      EXPECT_EQ(b.iterations[k].q->num_points(), 16);
      for (int s = 1; s <= 8; ++s)
        for (int act = 0; act < 2; ++act)
          EXPECT_NEAR(b.iterations[k].q->value(st(s), act), a.iterations[k].q->value(st(s), act), 1e-6)
              << "seed " << seed << " iteration " << k << " s " << s << " a " << act;
    }
  }
}

// With fewer landmarks than points Q̂ lives on the landmarks (at most online.rank of them), and
// the kept solver re-solves only the samples whose next-state action changed.
TEST(ApiBrm, LowRankQLivesOnAtMostRankLandmarks) {
  ApiBrmOptions o;
  o.solver = PolicyEvaluationSolver::low_rank;
  o.low_rank.rank = 5;
  const ApiBrmResult r = chain_walk_api(1, o);
  for (const auto& rec : r.iterations) {
    EXPECT_EQ(rec.rank, 5);
    EXPECT_EQ(rec.q->num_points(), 5);
    EXPECT_EQ(rec.svr.status, svr::Status::converged);
  }
  EXPECT_EQ(r.iterations.front().replaced, r.iterations.front().samples);
  for (size_t k = 1; k < r.iterations.size(); ++k) EXPECT_LE(r.iterations[k].replaced, r.iterations[k].samples);
}

TEST(ApiBrm, OptionsAreValidated) {
  ApiBrmOptions o;
  o.evaluation.C = 0.0;
  EXPECT_THROW(o.validate(), ConfigError);
  o = ApiBrmOptions();
  o.evaluation.problem.epsilon = -1;
  EXPECT_THROW(o.validate(), ConfigError);
  o = ApiBrmOptions();
  o.iterations = 0;
  EXPECT_THROW(o.validate(), ConfigError);
  o = ApiBrmOptions();
  o.solver = PolicyEvaluationSolver::primal;
  o.primal.delta = o.evaluation.problem.epsilon;
  EXPECT_THROW(o.validate(), ConfigError) << "Δ must exceed ε";
  EXPECT_EQ(parse_solver("primal"), PolicyEvaluationSolver::primal);
  EXPECT_EQ(to_string(PolicyEvaluationSolver::primal), "primal");
  o = ApiBrmOptions();
  o.solver = PolicyEvaluationSolver::low_rank;
  o.low_rank.rank = 0;
  EXPECT_THROW(o.validate(), ConfigError) << "online.rank >= 1";
  EXPECT_EQ(parse_solver("low_rank"), PolicyEvaluationSolver::low_rank);
  EXPECT_EQ(to_string(PolicyEvaluationSolver::low_rank), "low_rank");
  EXPECT_THROW(parse_solver("lowrank"), ConfigError);
}

}  // namespace
}  // namespace apibrm
