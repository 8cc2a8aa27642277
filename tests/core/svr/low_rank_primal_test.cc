// Known answers for the primal Newton solver in an orthonormal basis (core/svr/low_rank_primal.h):
//   - with the full basis (ψ_t the rows of K̃'s Cholesky factor, so ΨΨᵀ = K̃) it is the primal
//     finite-Newton solver on K̃ (primal_newton.h): the same predictions and objective;
//   - samples added in several batches, each re-solved warm, end where one solve of all of them ends
//     (incremental equals batch), and so do coordinates added as basis vectors later;
//   - a solver restored from a checkpoint continues bit for bit as the saved one;
//   - the kept Cholesky factor (rank-one updates and downdates) agrees with a fresh factorisation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "core/kernels/feature_kernel.h"
#include "core/svr/low_rank_primal.h"
#include "core/svr/primal_newton.h"
#include "tests/support/regression_problem.h"

namespace apibrm {
namespace {

struct Data {
  Matrix k, psi;  // K̃ and a square root of it: K̃ = ψψᵀ
  svr::Problem problem;
};

// The shared noisy regression (tests/support/regression_problem.h), per-sample c_t and C_t.
Data make(int n, unsigned seed, double epsilon = 0.05) {
  const testing::RegressionProblem r = testing::regression_problem(n, seed, true, true, epsilon);
  Data d;
  d.k = FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 0.7).to_dense();
  d.k.diagonal().array() += 1e-6;  // well conditioned enough to factor
  d.psi = Eigen::LLT<Matrix>(d.k).matrixL();
  d.problem = r.problem;
  return d;
}

svr::PrimalSettings settings(double delta) {
  svr::PrimalSettings s;
  s.delta = delta;
  s.tolerance = 1e-11;
  s.max_iterations = 500;
  return s;
}

svr::EpsDeltaLoss loss(const Data& d, double delta) { return {d.problem.settings.epsilon, delta}; }

// Adds samples [from, to) with their first m coordinates.
void add(svr::LowRankPrimal& p, const Data& d, Index from, Index to, Index m) {
  for (Index t = from; t < to; ++t)
    p.add(d.psi.row(t).head(m).transpose(), d.problem.target(t), d.problem.bias_coef(t), d.problem.box(t));
}

Vector predictions(const svr::LowRankPrimal& p, const Data& d, Index n) {
  return p.residuals() + d.problem.target.head(n);
}

TEST(LowRankPrimal, WithTheFullBasisIsThePrimalOnTheKernel) {
  for (const double gap : {1e-1, 1e-3}) {
    const Data d = make(40, 3);
    const double delta = 0.05 + gap;
    const svr::Solution ref = svr::solve_primal_newton(DenseKernelMatrix(d.k), d.problem, settings(delta));
    ASSERT_EQ(ref.info.status, svr::Status::converged);
    svr::LowRankPrimal p(true, loss(d, delta), settings(delta));
    add(p, d, 0, 40, 0);
    for (Index j = 0; j < 40; ++j) p.add_basis(d.psi.col(j));
    long it = 0;
    ASSERT_EQ(p.solve(it), svr::Status::converged);
    const Vector f = d.k * ref.beta + ref.bias * d.problem.bias_coef;
    EXPECT_LT((predictions(p, d, 40) - f).cwiseAbs().maxCoeff(), 1e-7) << "gap " << gap;
    EXPECT_NEAR(p.bias(), ref.bias, 1e-7);
    EXPECT_LT((p.betas() - ref.beta).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_NEAR(p.info().objective, ref.info.objective, 1e-6 * (1 + std::abs(ref.info.objective)));
    EXPECT_LT(std::abs(p.info().dual_gap), 1e-6);
  }
}

TEST(LowRankPrimal, SamplesInBatchesEndWhereOneSolveEnds) {
  const Data d = make(60, 5);
  const double delta = 0.06;
  svr::LowRankPrimal batch(true, loss(d, delta), settings(delta)), inc(true, loss(d, delta), settings(delta));
  for (Index j = 0; j < 60; ++j) {
    batch.add_basis(Vector(0));
    inc.add_basis(Vector(0));
  }
  add(batch, d, 0, 60, 60);
  long it = 0;
  ASSERT_EQ(batch.solve(it), svr::Status::converged);
  for (Index from = 0; from < 60; from += 7) {
    add(inc, d, from, std::min<Index>(60, from + 7), 60);
    ASSERT_EQ(inc.solve(it), svr::Status::converged);
  }
  EXPECT_LT((predictions(inc, d, 60) - predictions(batch, d, 60)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(LowRankPrimal, BasisVectorsAddedLaterGiveTheSameSolution) {
  const Data d = make(50, 7);
  const double delta = 0.06;
  svr::LowRankPrimal all(true, loss(d, delta), settings(delta)), grown(true, loss(d, delta), settings(delta));
  add(all, d, 0, 50, 0);
  for (Index j = 0; j < 30; ++j) all.add_basis(d.psi.col(j));
  long it = 0;
  ASSERT_EQ(all.solve(it), svr::Status::converged);
  add(grown, d, 0, 50, 0);
  for (Index j = 0; j < 30; ++j) {
    grown.add_basis(d.psi.col(j));
    if (j % 6 == 5) {
      ASSERT_EQ(grown.solve(it), svr::Status::converged);  // solved on the smaller bases on the way
    }
  }
  ASSERT_EQ(grown.solve(it), svr::Status::converged);
  EXPECT_LT((predictions(grown, d, 50) - predictions(all, d, 50)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(all.rank(), 30);
}

TEST(LowRankPrimal, BoxAndSampleChangesAreSolvedWarm) {
  Data d = make(40, 9);
  const double delta = 0.06;
  svr::LowRankPrimal p(true, loss(d, delta), settings(delta));
  for (Index j = 0; j < 40; ++j) p.add_basis(Vector(0));
  add(p, d, 0, 40, 40);
  long it = 0;
  ASSERT_EQ(p.solve(it), svr::Status::converged);
  for (Index t = 0; t < 40; t += 3) {  // after a solve, so that these samples leave a factor with them in Q
    d.problem.box(t) *= 3.0;
    p.set_box(t, d.problem.box(t));
  }
  d.problem.target(4) += 0.5;
  p.set(4, d.psi.row(4).transpose(), d.problem.target(4), d.problem.bias_coef(4), d.problem.box(4));
  ASSERT_EQ(p.solve(it), svr::Status::converged);
  svr::LowRankPrimal fresh(true, loss(d, delta), settings(delta));
  for (Index j = 0; j < 40; ++j) fresh.add_basis(Vector(0));
  add(fresh, d, 0, 40, 40);
  ASSERT_EQ(fresh.solve(it), svr::Status::converged);
  EXPECT_LT((predictions(p, d, 40) - predictions(fresh, d, 40)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(LowRankPrimal, ARestoredSolverContinuesBitForBit) {
  const Data d = make(50, 11);
  const double delta = 0.06;
  svr::LowRankPrimal a(true, loss(d, delta), settings(delta));
  add(a, d, 0, 20, 0);
  for (Index j = 0; j < 25; ++j) a.add_basis(d.psi.col(j).head(20));
  long it = 0;
  a.solve(it);
  ArchiveWriter w;
  a.save(w);
  svr::LowRankPrimal b(true, loss(d, delta), settings(delta));
  const std::string bytes = w.bytes();
  ArchiveReader r(bytes, "test");
  b.restore(r);
  r.finish();
  for (svr::LowRankPrimal* p : {&a, &b}) {
    add(*p, d, 20, 50, 25);
    p->solve(it);
  }
  const Vector za = a.residuals(), zb = b.residuals();
  ASSERT_EQ(za.size(), zb.size());
  for (Index t = 0; t < za.size(); ++t) EXPECT_EQ(za(t), zb(t)) << t;
  EXPECT_EQ(a.bias(), b.bias());
}

TEST(LowRankPrimal, WithoutBiasOrSamplesItStaysAtZero) {
  const svr::EpsDeltaLoss l{0.1, 0.2};
  svr::LowRankPrimal p(false, l, settings(0.2));
  long it = 0;
  EXPECT_EQ(p.solve(it), svr::Status::converged);
  p.add_basis(Vector(0));
  Vector psi(1);
  psi << 1.0;
  p.add(psi, 0.05, 1.0, 1.0);  // inside the tube: θ = 0 is the minimiser
  EXPECT_EQ(p.solve(it), svr::Status::converged);
  EXPECT_EQ(p.theta()(0), 0.0);
  EXPECT_EQ(p.bias(), 0.0);
}

}  // namespace
}  // namespace apibrm
