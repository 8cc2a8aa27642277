// Invariant tests of the batch SMO on the API-BRMε dual (3.52) with per-sample bias coefficients
// c_t and box bounds C_t: the KKT conditions (3.64) hold, the equality and box constraints hold,
// and the solution does not depend on shrinking, on caching rows or on how samples are ordered.
#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "core/kernels/feature_kernel.h"
#include "core/svr/kkt.h"
#include "core/svr/smo.h"
#include "tests/support/reference_smo.h"
#include "tests/support/regression_problem.h"

namespace apibrm {
namespace {

using Random = testing::RegressionProblem;

Random make(int n, unsigned seed, bool per_sample, bool bias = true) { return testing::regression_problem(n, seed, per_sample, bias); }

class SmoKkt : public ::testing::TestWithParam<std::tuple<int, bool, bool, bool>> {};

TEST_P(SmoKkt, KktConditionsHold) {
  const auto [n, per_sample, shrinking, bias] = GetParam();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Random r = make(n, seed, per_sample, bias);
    const DenseKernelMatrix k(FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 0.7).to_dense());
    svr::SmoSettings opt;
    opt.tolerance = 1e-8;
    opt.shrinking = shrinking;
    const svr::Solution sol = svr::solve_smo(k, r.problem, opt);
    ASSERT_EQ(sol.info.status, svr::Status::converged);
    const svr::KktReport rep = svr::check_kkt(k, r.problem, sol.beta, sol.bias);
    EXPECT_LT(rep.dual_gap, 1e-8 * 1.0001);
    EXPECT_LT(rep.max_violation, 1e-8 * 1.0001) << "with the returned b";
    EXPECT_LT(rep.equality, 1e-10);
    EXPECT_LE(rep.box, 0.0);
    EXPECT_NEAR(rep.objective, sol.info.objective, 1e-9 * std::abs(rep.objective));
    // The sets of (3.64) are a partition consistent with β.
    EXPECT_EQ(sol.info.n_margin + sol.info.n_error + sol.info.n_remaining, n);
    // Margin support vectors sit on the tube: |h_t| = ε (scaled tolerance).
    const Vector h = svr::margin(k, r.problem, sol.beta, sol.bias);
    for (int t = 0; t < n; ++t) {
      const svr::SvSet set = sol.sets[static_cast<size_t>(t)];
      if (set == svr::SvSet::margin) {
        EXPECT_NEAR(std::abs(h(t)), r.problem.settings.epsilon, 1e-7 * r.problem.bias_coef(t) + 1e-12);
      } else if (set == svr::SvSet::remaining) {
        EXPECT_LE(std::abs(h(t)), r.problem.settings.epsilon + 1e-7);
      } else {
        EXPECT_GE(std::abs(h(t)), r.problem.settings.epsilon - 1e-7);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Grid, SmoKkt,
                         ::testing::Combine(::testing::Values(1, 2, 30, 300), ::testing::Bool(), ::testing::Bool(),
                                            ::testing::Bool()));

TEST(Smo, ShrinkingCachingAndOrderDoNotChangeTheSolution) {
  const Random r = make(400, 11, true);
  const FeatureKernelMatrix rows(r.x, FeatureKernelMatrix::Type::rbf, 0.7);
  const DenseKernelMatrix dense(rows.to_dense());
  svr::SmoSettings a, b;
  a.tolerance = b.tolerance = 1e-9;
  b.shrinking = false;
  b.cache_bytes = 8 * 400 * 3;  // 3 rows: constant eviction
  const svr::Solution s1 = svr::solve_smo(dense, r.problem, a);
  const svr::Solution s2 = svr::solve_smo(rows, r.problem, b);
  EXPECT_NEAR(s1.info.objective, s2.info.objective, 1e-9 * std::abs(s1.info.objective));
  const Vector f1 = dense.matrix() * s1.beta, f2 = dense.matrix() * s2.beta;
  EXPECT_LT((f1 - f2).cwiseAbs().maxCoeff(), 1e-6);
  // Reversed sample order gives the same objective.
  const Index n = r.problem.size();
  Eigen::PermutationMatrix<Eigen::Dynamic> rev(n);
  for (Index i = 0; i < n; ++i) rev.indices()(i) = static_cast<int>(n - 1 - i);
  svr::Problem pr = r.problem;
  pr.target = rev * r.problem.target;
  pr.bias_coef = rev * r.problem.bias_coef;
  pr.box = rev * r.problem.box;
  const DenseKernelMatrix dr(rev * dense.matrix() * rev.transpose());
  const svr::Solution s3 = svr::solve_smo(dr, pr, a);
  EXPECT_NEAR(s1.info.objective, s3.info.objective, 1e-9 * std::abs(s1.info.objective));
}

// Float rows (LIBSVM's Qfloat, `apibrm svr`): the same problem solved on rows rounded to float
// reaches the double solution's objective to float accuracy, with its KKT conditions at tolerance;
// a stored matrix ignores the switch (bit-identical to double rows).
TEST(Smo, FloatRowsAgreeWithDoubleRows) {
  const Random r = make(400, 11, true);
  const FeatureKernelMatrix rows(r.x, FeatureKernelMatrix::Type::rbf, 0.7);
  svr::SmoSettings d, f;
  d.tolerance = f.tolerance = 1e-6;
  f.float_rows = true;
  f.cache_bytes = 4 * 400 * 5;  // 5 float rows: constant eviction
  const svr::Solution sd = svr::solve_smo(rows, r.problem, d);
  const svr::Solution sf = svr::solve_smo(rows, r.problem, f);
  EXPECT_EQ(sf.info.status, svr::Status::converged);
  EXPECT_NEAR(sd.info.objective, sf.info.objective, 1e-5 * std::abs(sd.info.objective));
  EXPECT_NE(sd.info.objective, sf.info.objective);  // the rows really were rounded
  EXPECT_LT(sf.info.kkt_violation, 1e-5);
  const DenseKernelMatrix dense(rows.to_dense());
  const svr::Solution stored = svr::solve_smo(dense, r.problem, f);
  const svr::Solution stored_d = svr::solve_smo(dense, r.problem, d);
  EXPECT_EQ(stored.info.objective, stored_d.info.objective);
  EXPECT_EQ(stored.beta, stored_d.beta);
}

TEST(Smo, PlantedInterpolationWithTinyTube) {
  // Large C, ε = 0, bias off: the SVR interpolates, β solves Kβ = y.
  const Random r = make(40, 5, false, false);
  const Matrix k = FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 3.0).to_dense();
  const Vector beta_true = Vector::LinSpaced(40, -1.0, 1.0);
  svr::Problem p = svr::Problem::uniform(k * beta_true, 1e6, 0.0, false);
  svr::SmoSettings opt;
  opt.tolerance = 1e-10;
  const svr::Solution sol = svr::solve_smo(DenseKernelMatrix(k), p, opt);
  ASSERT_EQ(sol.info.status, svr::Status::converged);
  EXPECT_LT((sol.beta - beta_true).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Smo, EpsilonWiderThanTargetsGivesZero) {
  const Random r = make(50, 9, true);
  svr::Problem p = r.problem;
  p.settings.epsilon = 1.0 + p.target.cwiseAbs().maxCoeff();
  const svr::Solution sol = svr::solve_smo(DenseKernelMatrix(FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 1.0).to_dense()), p);
  EXPECT_EQ(sol.beta.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(sol.info.n_remaining, 50);
}

TEST(Smo, MaxIterationIsAStatusNotAnException) {
  const Random r = make(200, 3, false);
  svr::SmoSettings opt;
  opt.tolerance = 1e-12;
  opt.max_iterations = 5;
  const svr::Solution sol = svr::solve_smo(DenseKernelMatrix(FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 1.0).to_dense()), r.problem, opt);
  EXPECT_EQ(sol.info.status, svr::Status::max_iter);
  EXPECT_EQ(sol.info.iterations, 5);
}

// A hard Bellman problem of the §5.6 kind: K̃ = A G Aᵀ over points z_t and next points z'_t close
// to them (A = [I, −γ D], D = 1 − d_t), rewards −1 at the terminal transitions, the absorbing bias
// form c_t = 1 − γ(1 − d_t), C = 10, ε = 0.01, γ = 0.95: K̃ is ill-conditioned and SMO converges
// slowly on its free variables.
struct Bellman {
  Matrix k;
  svr::Problem problem;
};

Bellman hard_bellman(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double gamma = 0.95;
  Matrix z(2 * n, 2);
  Vector reward(n), alive(n);
  for (int t = 0; t < n; ++t) {
    z(t, 0) = 0.3 * normal(rng);
    z(t, 1) = 0.3 * normal(rng);
    z(n + t, 0) = z(t, 0) + 0.05 * normal(rng);
    z(n + t, 1) = z(t, 1) + 0.05 * normal(rng);
    alive(t) = std::abs(z(n + t, 0)) > 0.45 ? 0.0 : 1.0;
    reward(t) = alive(t) > 0.0 ? 0.0 : -1.0;
  }
  const Matrix g = FeatureKernelMatrix(z, FeatureKernelMatrix::Type::rbf, 1.0 / (2 * 0.5 * 0.5)).to_dense();
  Matrix a = Matrix::Zero(n, 2 * n);
  for (int t = 0; t < n; ++t) {
    a(t, t) = 1.0;
    a(t, n + t) = -gamma * alive(t);
  }
  Bellman b{a * g * a.transpose(), svr::Problem::uniform(reward, 10.0, 0.01)};
  b.k = 0.5 * (b.k + b.k.transpose());
  for (int t = 0; t < n; ++t) b.problem.bias_coef(t) = 1.0 - gamma * alive(t);
  return b;
}

// The reference SMO (tests/support/reference_smo.h) and the batch solver reach the same optimum
// of a mixed-c problem, each with its KKT conditions at the tolerance.
TEST(Smo, AgreesWithTheReferenceSecondOrderSmo) {
  const Random r = make(300, 4, true);
  const Matrix k = FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 0.7).to_dense();
  svr::SmoSettings opt;
  opt.tolerance = 1e-9;
  const svr::Solution sol = svr::solve_smo(DenseKernelMatrix(k), r.problem, opt);
  const testing::ReferenceSmoResult ref = testing::reference_smo(k, r.problem, 1e-9, 10000000);
  ASSERT_EQ(sol.info.status, svr::Status::converged);
  ASSERT_TRUE(ref.converged);
  EXPECT_NEAR(sol.info.objective, ref.objective, 1e-9 * std::abs(ref.objective));
  EXPECT_LT((k * (sol.beta - ref.beta)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(svr::check_kkt(DenseKernelMatrix(k), r.problem, ref.beta, ref.bias).dual_gap, 1e-9 * 1.0001);
}

// On the hard Bellman problem the active-set polish reaches tolerance 1e-9 in fewer pair steps than
// the reference SMO without shrinking, at the same optimum; without the polish the batch solver
// does not reach it within the same number of steps.
TEST(Smo, PolishConvergesOnAHardBellmanProblem) {
  const Bellman b = hard_bellman(400, 7);
  const DenseKernelMatrix k(b.k);
  const testing::ReferenceSmoResult ref = testing::reference_smo(b.k, b.problem, 1e-9, 10000000);
  ASSERT_TRUE(ref.converged);
  svr::SmoSettings opt;
  opt.tolerance = 1e-9;
  opt.polish_after = 2000;  // the problem is small: the reference needs about 36 000 steps
  const svr::Solution sol = svr::solve_smo(k, b.problem, opt);
  ASSERT_EQ(sol.info.status, svr::Status::converged);
  EXPECT_LT(sol.info.iterations, ref.iterations);
  EXPECT_NEAR(sol.info.objective, ref.objective, 1e-9 * std::abs(ref.objective));
  const svr::KktReport rep = svr::check_kkt(k, b.problem, sol.beta, sol.bias);
  EXPECT_LT(rep.dual_gap, 1e-9 * 1.0001);
  EXPECT_LT(rep.equality, 1e-10);
  EXPECT_LE(rep.box, 0.0);
  opt.polish_after = 0;
  opt.max_iterations = sol.info.iterations;
  EXPECT_EQ(svr::solve_smo(k, b.problem, opt).info.status, svr::Status::max_iter);
}

// From a warm start whose Σ c_t β_t is not zero (a decomposition subproblem's), the polished solve
// keeps that sum, as SMO's pair steps do, and reaches the unpolished solve's optimum.
TEST(Smo, PolishKeepsAWarmStartsEqualitySum) {
  const Bellman b = hard_bellman(300, 9);
  const DenseKernelMatrix k(b.k);
  svr::WarmStart start{Vector::Zero(300), Vector::Zero(300)};
  start.beta(0) = 0.5 * b.problem.box(0);
  start.beta(1) = -0.25 * b.problem.box(1);
  start.f = b.k * start.beta;
  const double sum = b.problem.bias_coef.dot(start.beta);
  svr::SmoSettings opt;
  opt.tolerance = 1e-9;
  opt.polish_after = opt.polish_every = 500;
  const svr::Solution polished = svr::solve_smo(k, b.problem, opt, &start);
  opt.polish_after = 0;
  const svr::Solution plain = svr::solve_smo(k, b.problem, opt, &start);
  ASSERT_EQ(polished.info.status, svr::Status::converged);
  ASSERT_EQ(plain.info.status, svr::Status::converged);
  EXPECT_NEAR(b.problem.bias_coef.dot(polished.beta), sum, 1e-10);
  EXPECT_NEAR(polished.info.objective, plain.info.objective, 1e-8 * std::abs(plain.info.objective));
}

// A solve that converges before its first polish is the plain SMO, bit for bit.
TEST(Smo, ShortSolvesAreUntouchedByThePolish) {
  const Random r = make(300, 8, true);
  const DenseKernelMatrix k(FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 0.7).to_dense());
  svr::SmoSettings with, without;
  without.polish_after = 0;
  const svr::Solution a = svr::solve_smo(k, r.problem, with), b = svr::solve_smo(k, r.problem, without);
  ASSERT_LT(a.info.iterations, with.polish_after);
  EXPECT_EQ(a.beta, b.beta);
  EXPECT_EQ(a.bias, b.bias);
}

TEST(Smo, BadProblemsAreConfigErrors) {
  Random r = make(10, 1, false);
  const DenseKernelMatrix k(Matrix::Identity(10, 10));
  svr::Problem p = r.problem;
  p.box(3) = 0.0;
  EXPECT_THROW(svr::solve_smo(k, p), ConfigError);
  p = r.problem;
  p.settings.epsilon = -0.1;
  EXPECT_THROW(svr::solve_smo(k, p), ConfigError);
  p = r.problem;
  p.target(2) = std::nan("");
  EXPECT_THROW(svr::solve_smo(k, p), ConfigError);
  EXPECT_THROW(svr::Problem::uniform(Vector::Zero(3), -1.0, 0.1), ConfigError);
  EXPECT_THROW(svr::solve_smo(DenseKernelMatrix(Matrix::Identity(3, 3)), r.problem), std::logic_error);  // size mismatch
  svr::Problem empty = svr::Problem::uniform(Vector(), 1.0, 0.1);
  EXPECT_THROW(svr::solve_smo(DenseKernelMatrix(Matrix(0, 0)), empty), ConfigError);
}

}  // namespace
}  // namespace apibrm
