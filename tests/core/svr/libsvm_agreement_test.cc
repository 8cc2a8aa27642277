// Cross-check of the batch SMO against Debian's LIBSVM (svm_train, ε-SVR) on random problems:
// n = 50, 500, 2000; RBF and precomputed kernels; C from 0.01 to 1000; ε from 0 to large.
// Both solvers run at tolerance 1e-6; LIBSVM's β is evaluated in double precision (its printed
// objective uses its float kernel cache). Objectives agree to 1e-6 relative, predictions to 1e-4.
#include <gtest/gtest.h>

#include <random>

#include "core/kernels/feature_kernel.h"
#include "core/svr/kkt.h"
#include "core/svr/smo.h"
#include "tests/support/libsvm_peer.h"

namespace apibrm {
namespace {

struct Case {
  int n;
  int kernel_type;  // 2 RBF, 4 precomputed
  double C, p, gamma;
  unsigned seed;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << "n=" << c.n << " t=" << c.kernel_type << " C=" << c.C << " p=" << c.p << " g=" << c.gamma << " seed=" << c.seed;
}

class LibsvmAgreement : public ::testing::TestWithParam<Case> {};

TEST_P(LibsvmAgreement, ObjectiveAndPredictionsAgree) {
  const Case c = GetParam();
  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int d = 3;
  Matrix x(c.n, d);
  Vector y(c.n);
  for (int i = 0; i < c.n; ++i) {
    for (int j = 0; j < d; ++j) x(i, j) = normal(rng);
    y(i) = std::sin(x(i, 0)) + 0.5 * x(i, 1) + 0.1 * normal(rng);
  }
  FeatureKernelMatrix rbf(x, FeatureKernelMatrix::Type::rbf, c.gamma);
  const Matrix k = rbf.to_dense();
  const svr::Problem problem = svr::Problem::uniform(y, c.C, c.p);
  svr::SmoSettings opt;
  opt.tolerance = 1e-6;

  svr::Solution ours;
  testing::LibsvmResult theirs;
  if (c.kernel_type == 4) {
    const DenseKernelMatrix dense(k);
    ours = svr::solve_smo(dense, problem, opt);
    theirs = testing::run_libsvm(k, y, 4, c.gamma, c.C, c.p, 1e-6);
  } else {
    ours = svr::solve_smo(rbf, problem, opt);  // rows computed on demand through the row cache
    theirs = testing::run_libsvm(x, y, 2, c.gamma, c.C, c.p, 1e-6);
  }
  ASSERT_EQ(ours.info.status, svr::Status::converged);
  const DenseKernelMatrix dense(k);
  const double obj_theirs = svr::objective(dense, problem, theirs.beta);
  EXPECT_NEAR(ours.info.objective, obj_theirs, 1e-6 * std::max(1.0, std::abs(obj_theirs)));
  // Ours must not be worse than LIBSVM's by more than the tolerance allows.
  EXPECT_LE(ours.info.objective, obj_theirs + 1e-6 * std::max(1.0, std::abs(obj_theirs)));
  const Vector pred_ours = k * ours.beta + Vector::Constant(c.n, ours.bias);
  const Vector pred_theirs = k * theirs.beta + Vector::Constant(c.n, theirs.bias);
  EXPECT_LT((pred_ours - pred_theirs).cwiseAbs().maxCoeff(), 1e-4);
  // Our reported KKT quantities are honest: an independent recomputation agrees.
  const svr::KktReport rep = svr::check_kkt(dense, problem, ours.beta, ours.bias);
  EXPECT_LT(rep.dual_gap, 1e-6 * 1.0001);
  EXPECT_LT(rep.equality, 1e-9 * std::max(1.0, c.C * c.n));
  EXPECT_LE(rep.box, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    RandomProblems, LibsvmAgreement,
    ::testing::Values(
        Case{50, 2, 0.01, 0.0, 0.5, 1}, Case{50, 4, 1.0, 0.1, 0.5, 2}, Case{50, 2, 1000.0, 0.0, 0.5, 3},
        Case{50, 4, 10.0, 3.0, 0.5, 4},  // ε larger than every |y|: β = 0
        Case{500, 2, 0.01, 0.1, 0.5, 5}, Case{500, 4, 1.0, 0.1, 0.5, 6}, Case{500, 2, 100.0, 0.2, 1.0, 7},
        Case{500, 4, 1000.0, 0.5, 2.0, 8}, Case{500, 2, 1.0, 1.0, 0.5, 9},
        Case{2000, 4, 0.01, 0.0, 0.5, 10}, Case{2000, 2, 1.0, 0.1, 0.5, 11}, Case{2000, 4, 1000.0, 0.5, 2.0, 12},
        Case{2000, 2, 10.0, 1.0, 0.5, 13}));

}  // namespace
}  // namespace apibrm
