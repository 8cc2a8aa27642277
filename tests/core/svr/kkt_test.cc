// The KKT check (core/svr/kkt.h) on problems with known answers: a solution found by SMO at a tight
// tolerance passes, a perturbed one fails by the amount of the perturbation, the objective is the
// formula of (3.52) written out, and the sets follow |β_t| against C_t.
#include <gtest/gtest.h>

#include <random>

#include "core/kernels/kernel_matrix.h"
#include "core/svr/kkt.h"
#include "core/svr/smo.h"

namespace apibrm::svr {
namespace {

DenseKernelMatrix random_gram(Index n, Rng& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Matrix x(n, 3);
  for (Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  Matrix k(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) k(i, j) = std::exp(-0.5 * (x.row(i) - x.row(j)).squaredNorm());
  return DenseKernelMatrix(k);
}

TEST(Kkt, ObjectiveIsTheDualWrittenOut) {
  Matrix k(2, 2);
  k << 2.0, 0.5, 0.5, 1.0;
  const DenseKernelMatrix K(k);
  Vector r(2), beta(2);
  r << 1.0, -2.0;
  beta << 0.3, -0.3;
  const Problem p = Problem::uniform(r, 1.0, 0.1);
  // by hand: βᵀKβ = 0.09·2 − 2·0.09·0.5 + 0.09·1 = 0.18, εΣ|β| = 0.06, rᵀβ = 0.3 + 0.6
  EXPECT_NEAR(objective(K, p, beta), 0.5 * 0.18 + 0.1 * 0.6 - (0.3 + 0.6), 1e-15);
}

TEST(Kkt, TightSolutionPassesAndPerturbedFails) {
  Rng rng(3);
  const Index n = 30;
  const DenseKernelMatrix K = random_gram(n, rng);
  std::normal_distribution<double> g(0.0, 1.0);
  Vector r(n);
  for (Index t = 0; t < n; ++t) r(t) = g(rng);
  Problem p = Problem::uniform(r, 1.0, 0.1);
  for (Index t = 0; t < n; ++t) p.bias_coef(t) = 0.5 + 0.02 * static_cast<double>(t);  // per-sample c_t
  SmoSettings s;
  s.tolerance = 1e-10;
  const Solution sol = solve_smo(K, p, s);
  const KktReport ok = check_kkt(K, p, sol.beta, sol.bias);
  EXPECT_LE(ok.max_violation, 1e-8);
  EXPECT_LE(ok.equality, 1e-10);
  EXPECT_EQ(ok.box, 0.0);
  EXPECT_NEAR(ok.objective, sol.info.objective, 1e-10);
  const KktReport shifted = check_kkt(K, p, sol.beta, sol.bias + 0.3);  // b off by 0.3: margins move by c_t·0.3
  EXPECT_GT(shifted.max_violation, 0.1);
  EXPECT_LE(shifted.dual_gap, 1e-8);  // the best b for this β is still optimal
  Vector over = sol.beta;
  over(0) = 1.5;  // out of the box
  EXPECT_NEAR(check_kkt(K, p, over, sol.bias).box, 0.5, 1e-15);
}

TEST(Kkt, SetsFollowTheBoxBounds) {
  Vector r = Vector::Zero(3), beta(3);
  beta << 0.0, 0.4, -1.0;
  const Problem p = Problem::uniform(r, 1.0, 0.1);
  const std::vector<SvSet> sets = classify(p, beta);
  EXPECT_EQ(sets, (std::vector<SvSet>{SvSet::remaining, SvSet::margin, SvSet::error}));
}

}  // namespace
}  // namespace apibrm::svr
