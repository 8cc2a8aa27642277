// Known answers for the primal finite-Newton solver (core/svr/primal_newton.h):
//   - at finite Δ it equals the dual (3.52) on the kernel K̃ + diag((Δ − ε)/C_t), solved by SMO;
//   - at ε = 0, Δ = ∞ it is kernel ridge regression, (K̃ + diag(1/(2C_t))) β = r solved directly;
//   - as Δ − ε = 10⁻¹ … 10⁻⁴ it approaches the SMO solution of (3.52), objective and predictions,
//     the gaps shrinking monotonically;
//   - it stops at a stationary point, with a zero duality gap, and a warm start at the answer stays.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"
#include "core/kernels/feature_kernel.h"
#include "core/svr/kkt.h"
#include "core/svr/primal_newton.h"
#include "core/svr/smo.h"
#include "tests/support/regression_problem.h"

namespace apibrm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Data {
  Matrix k;
  svr::Problem problem;
};

// The shared noisy regression (tests/support/regression_problem.h) with its RBF Gram matrix.
Data make(int n, unsigned seed, bool per_sample, bool bias, double epsilon = 0.05) {
  const testing::RegressionProblem r = testing::regression_problem(n, seed, per_sample, bias, epsilon);
  return {FeatureKernelMatrix(r.x, FeatureKernelMatrix::Type::rbf, 0.7).to_dense(), r.problem};
}

svr::Solution primal(const Data& d, double delta, const svr::PrimalStart* start = nullptr) {
  svr::PrimalSettings s;
  s.delta = delta;
  s.tolerance = 1e-11;
  const svr::Solution sol = svr::solve_primal_newton(DenseKernelMatrix(d.k), d.problem, s, start);
  EXPECT_EQ(sol.info.status, svr::Status::converged);
  return sol;
}

svr::Solution smo(const Matrix& k, const svr::Problem& p) {
  svr::SmoSettings s;
  s.tolerance = 1e-11;
  const svr::Solution sol = svr::solve_smo(DenseKernelMatrix(k), p, s);
  EXPECT_EQ(sol.info.status, svr::Status::converged);
  return sol;
}

Vector predictions(const Data& d, const svr::Solution& s) {
  return d.k * s.beta + (d.problem.settings.use_bias ? s.bias : 0.0) * d.problem.bias_coef;
}

class PrimalVsShiftedDual : public ::testing::TestWithParam<std::tuple<bool, bool, double>> {};

TEST_P(PrimalVsShiftedDual, EqualsSmoOnTheRidgeShiftedKernel) {
  const auto [per_sample, bias, gap] = GetParam();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Data d = make(80, seed, per_sample, bias);
    const double eps = d.problem.settings.epsilon;
    const svr::Solution p = primal(d, eps + gap);
    Matrix shifted = d.k;
    for (Index t = 0; t < d.k.rows(); ++t) shifted(t, t) += gap / d.problem.box(t);
    const svr::Solution q = smo(shifted, d.problem);
    EXPECT_LT((p.beta - q.beta).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((predictions(d, p) - predictions(d, q)).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT(p.info.kkt_violation, 1e-11);
    EXPECT_NEAR(p.info.dual_gap, 0.0, 1e-9 * (1 + std::abs(p.info.objective)));
    EXPECT_LE(p.beta.cwiseAbs().maxCoeff(), d.problem.box.maxCoeff() * (1 + 1e-12));
    EXPECT_LT(p.info.iterations, 60) << "finite Newton: a few dozen steps at most";
  }
}

INSTANTIATE_TEST_SUITE_P(Gaps, PrimalVsShiftedDual,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool(), ::testing::Values(0.5, 0.05, 0.005)));

// ε = 0, Δ = ∞: ½βᵀKβ + Σ C_t z_t² is kernel ridge regression with ridge 1/(2C_t) (= nλ, eq. 3.16).
TEST(PrimalNewton, QuadraticLossIsKernelRidgeRegression) {
  for (bool bias : {false, true}) {
    SCOPED_TRACE(bias ? "with bias" : "without bias");
    const Data d = make(60, 4, true, bias, 0.0);
    const svr::Solution p = primal(d, kInf);
    const Index n = d.k.rows();
    Matrix a = Matrix::Zero(n + 1, n + 1);  // the saddle system [[K + D⁻¹, c], [cᵀ, 0]]
    a.topLeftCorner(n, n) = d.k;
    for (Index t = 0; t < n; ++t) a(t, t) += 1.0 / (2.0 * d.problem.box(t));
    Vector rhs = Vector::Zero(n + 1);
    rhs.head(n) = d.problem.target;
    if (bias) {
      a.col(n).head(n) = d.problem.bias_coef;
      a.row(n).head(n) = d.problem.bias_coef.transpose();
    } else {
      a(n, n) = 1.0;
    }
    const Vector x = a.fullPivLu().solve(rhs);
    EXPECT_LT((p.beta - x.head(n)).cwiseAbs().maxCoeff(), 1e-8);
    if (bias) {
      EXPECT_NEAR(p.bias, x(n), 1e-8);
    }
    EXPECT_EQ(p.info.n_error, 0) << "no linear part at Δ = ∞";
    EXPECT_LE(p.info.iterations, 2) << "one Newton step solves a quadratic";
  }
}

// Δ → ε: the primal optimum rises to the dual's (P_Δ ≤ P, ℓ̃ increasing as Δ falls) and the
// predictions approach the dual's, both monotonically.
TEST(PrimalNewton, ApproachesTheDualAsDeltaTendsToEpsilon) {
  for (bool per_sample : {false, true}) {
    SCOPED_TRACE(per_sample ? "per-sample c_t, C_t" : "uniform");
    const Data d = make(100, 7, per_sample, true);
    const svr::Solution dual = smo(d.k, d.problem);
    const double p_star = -dual.info.objective;  // strong duality
    double last_obj = kInf, last_pred = kInf;
    for (double gap : {1e-1, 1e-2, 1e-3, 1e-4}) {
      SCOPED_TRACE("Δ − ε = " + std::to_string(gap));
      const svr::Solution p = primal(d, d.problem.settings.epsilon + gap);
      const svr::EpsDeltaLoss loss{d.problem.settings.epsilon, d.problem.settings.epsilon + gap};
      const double obj_gap = p_star - svr::primal_objective(DenseKernelMatrix(d.k), d.problem, loss, p.beta, p.bias);
      const double pred_gap = (predictions(d, p) - predictions(d, dual)).cwiseAbs().maxCoeff();
      EXPECT_GE(obj_gap, -1e-9) << "P_Δ ≤ P";
      EXPECT_LE(obj_gap, 0.5 * gap * d.problem.box.sum() + 1e-9) << "ℓ_ε − (Δ − ε)/2 ≤ ℓ̃";
      EXPECT_LT(obj_gap, last_obj);
      EXPECT_LT(pred_gap, last_pred);
      last_obj = obj_gap;
      last_pred = pred_gap;
    }
    EXPECT_LT(last_pred, 1e-2);
  }
}

TEST(PrimalNewton, WarmStartAtTheAnswerStays) {
  const Data d = make(80, 2, true, true);
  const svr::Solution p = primal(d, d.problem.settings.epsilon + 0.01);
  const svr::PrimalStart start{p.beta, p.bias};
  const svr::Solution again = primal(d, d.problem.settings.epsilon + 0.01, &start);
  EXPECT_LE(again.info.iterations, 1);
  EXPECT_LT((again.beta - p.beta).cwiseAbs().maxCoeff(), 1e-12);
}

// A singular K̃ (sample 0 repeated) leaves P flat along β_0 − β_n: a start there that is not the
// representer of its own f has the optimal f, but the Newton step toward the representer changes
// neither f nor P, so the step cannot be taken. The solver then replaces β by the representer
// −C_t ℓ̃'(z_t) at the current z and stops at the answer (the 1000-episode pendulum of §5.6 stalled
// that way, at a stationarity of 2ε).
TEST(PrimalNewton, ASingularKernelStallsNotTheSolver) {
  Data d = make(80, 4, true, true);
  const Index n = d.k.rows();
  Matrix k(n + 1, n + 1);
  k.topLeftCorner(n, n) = d.k;
  k.row(n).head(n) = d.k.row(0);
  k.col(n).head(n) = d.k.col(0);
  k(n, n) = d.k(0, 0);
  d.k = k;
  for (Vector* v : {&d.problem.target, &d.problem.bias_coef, &d.problem.box}) {
    v->conservativeResize(n + 1);
    (*v)(n) = (*v)(0);
  }
  const double delta = d.problem.settings.epsilon + 0.01;
  const svr::Solution p = primal(d, delta);
  EXPECT_NEAR(p.beta(0), p.beta(n), 1e-9);
  svr::PrimalStart start{p.beta, p.bias};
  start.beta(0) += 0.5 * d.problem.box(0);
  start.beta(n) -= 0.5 * d.problem.box(0);
  const svr::Solution again = primal(d, delta, &start);
  EXPECT_LE(again.info.kkt_violation, 1e-11);
  EXPECT_LT((again.beta - p.beta).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PrimalNewton, WithoutContinuationTheSameAnswer) {
  const Data d = make(80, 3, true, true);
  svr::PrimalSettings s;
  s.delta = d.problem.settings.epsilon + 1e-3;
  s.tolerance = 1e-11;
  const svr::Solution with = svr::solve_primal_newton(DenseKernelMatrix(d.k), d.problem, s);
  s.continuation = false;
  const svr::Solution without = svr::solve_primal_newton(DenseKernelMatrix(d.k), d.problem, s);
  ASSERT_EQ(without.info.status, svr::Status::converged);
  EXPECT_LT((with.beta - without.beta).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(PrimalNewton, BadSettingsNameTheirKey) {
  const Data d = make(10, 1, false, true);
  svr::PrimalSettings s;
  s.delta = d.problem.settings.epsilon;
  try {
    svr::solve_primal_newton(DenseKernelMatrix(d.k), d.problem, s);
    FAIL() << "Δ = ε accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("svr.delta"), std::string::npos) << e.what();
  }
  s.delta.reset();
  const svr::PrimalStart wrong{Vector::Zero(3), 0.0};
  EXPECT_THROW(svr::solve_primal_newton(DenseKernelMatrix(d.k), d.problem, s, &wrong), std::logic_error);
}

}  // namespace
}  // namespace apibrm
