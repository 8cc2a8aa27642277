// The Bellman kernel (eqs. 3.40-3.42): entries equal the expansion ⟨Ψ̂_t, Ψ̂_p⟩ computed directly,
// the identity (3.42) K̃_tp = κ̂(z_t; p) − γ Σ π κ̂(s'_t, a'; p) holds, rows equal entries with and
// without a stored base Gram matrix, and Theorem 3.2 (non-degenerate base ⇒ non-degenerate Bellman
// Gram) holds on random data.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/kernels/bellman_kernel.h"
#include "core/error.h"
#include "core/kernels/kernel_matrix.h"

namespace apibrm {
namespace {

// n random transitions in a 2-D state space, 2 actions (index encoding), a stochastic next-state
// policy π(·|s') = (p, 1 − p) with p drawn per transition, a fraction of terminal transitions.
struct RandomBellman {
  BellmanExpansion expansion;
  Matrix z, z_next0, z_next1;
  Vector pi0;
  std::vector<bool> terminal;
  double gamma = 0.9;
};

RandomBellman make(int n, unsigned seed, double terminal_fraction) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomBellman r;
  r.z.resize(n, 3);
  r.z_next0.resize(n, 3);
  r.z_next1.resize(n, 3);
  r.pi0.resize(n);
  BellmanExpansionBuilder b(3);
  for (int t = 0; t < n; ++t) {
    const Vector s = Vector::NullaryExpr(2, [&](Index) { return normal(rng); });
    const Vector s2 = Vector::NullaryExpr(2, [&](Index) { return normal(rng); });
    r.z.row(t) << s(0), s(1), 1.0 + (u(rng) < 0.5);
    r.z_next0.row(t) << s2(0), s2(1), 1.0;
    r.z_next1.row(t) << s2(0), s2(1), 2.0;
    r.pi0(t) = u(rng);
    r.terminal.push_back(u(rng) < terminal_fraction);
    std::vector<std::pair<Index, double>> terms{{b.point(r.z.row(t).transpose()), 1.0}};
    if (!r.terminal.back()) {
      terms.emplace_back(b.point(r.z_next0.row(t).transpose()), -r.gamma * r.pi0(t));
      terms.emplace_back(b.point(r.z_next1.row(t).transpose()), -r.gamma * (1.0 - r.pi0(t)));
    }
    b.add_sample(terms);
  }
  r.expansion = std::move(b).build();
  return r;
}

TEST(BellmanKernel, EntriesFollowEquation340) {
  const RandomBellman r = make(25, 1, 0.2);
  const StateActionRbf rbf(Vector::Constant(3, 0.8));
  const BellmanKernel k(rbf, r.expansion);
  for (int t = 0; t < 25; ++t) {
    for (int p = 0; p < 25; ++p) {
      const double g = r.gamma;
      auto kk = [&](const Matrix& a, int i, const Matrix& b, int j) { return rbf(a.row(i).transpose(), b.row(j).transpose()); };
      const double wt0 = r.terminal[t] ? 0 : r.pi0(t), wt1 = r.terminal[t] ? 0 : 1 - r.pi0(t);
      const double wp0 = r.terminal[p] ? 0 : r.pi0(p), wp1 = r.terminal[p] ? 0 : 1 - r.pi0(p);
      // (3.40): κ(z_t,z_p) − γ Σ π_t κ(s'_t a', z_p) − γ Σ π_p κ(s'_p a', z_t) + γ² Σ Σ π π κ(s'_t a', s'_p b').
      const double expected =
          kk(r.z, t, r.z, p) - g * (wt0 * kk(r.z_next0, t, r.z, p) + wt1 * kk(r.z_next1, t, r.z, p)) -
          g * (wp0 * kk(r.z_next0, p, r.z, t) + wp1 * kk(r.z_next1, p, r.z, t)) +
          g * g * (wt0 * wp0 * kk(r.z_next0, t, r.z_next0, p) + wt0 * wp1 * kk(r.z_next0, t, r.z_next1, p) +
                   wt1 * wp0 * kk(r.z_next1, t, r.z_next0, p) + wt1 * wp1 * kk(r.z_next1, t, r.z_next1, p));
      EXPECT_NEAR(k.entry(t, p), expected, 1e-12);
    }
  }
}

TEST(BellmanKernel, HatKernelIdentity342) {
  const RandomBellman r = make(20, 2, 0.3);
  const StateActionRbf rbf(Vector::Constant(3, 1.3));
  const BellmanKernel k(rbf, r.expansion);
  for (int t = 0; t < 20; ++t) {
    Vector expected = k.hat(r.z.row(t).transpose());
    if (!r.terminal[t])
      expected -= r.gamma * (r.pi0(t) * k.hat(r.z_next0.row(t).transpose()) + (1 - r.pi0(t)) * k.hat(r.z_next1.row(t).transpose()));
    std::vector<double> row(20);
    k.compute_row(t, row.data());
    for (int p = 0; p < 20; ++p) EXPECT_NEAR(row[static_cast<size_t>(p)], expected(p), 1e-12);
  }
}

TEST(BellmanKernel, BiasCoefficientIsOneMinusGammaUnlessTerminal) {
  const RandomBellman r = make(30, 3, 0.4);
  const Vector c = r.expansion.bias_coefficients();
  for (int t = 0; t < 30; ++t) EXPECT_NEAR(c(t), r.terminal[t] ? 1.0 : 1.0 - r.gamma, 1e-15);
}

TEST(BellmanKernel, RowsWithAndWithoutStoredBaseGram) {
  const RandomBellman r = make(40, 4, 0.1);
  const StateActionRbf rbf(Vector::Constant(3, 0.5));
  const BellmanKernel stored(rbf, r.expansion), on_demand(rbf, r.expansion, 0);
  const Matrix a = stored.to_dense(), b = on_demand.to_dense();
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((a - a.transpose()).cwiseAbs().maxCoeff(), 1e-13);
  for (int t = 0; t < 40; ++t) EXPECT_NEAR(stored.diagonal(t), a(t, t), 1e-15);
}

// Theorem 3.2: if the base Gram matrix over all points of the expansion is positive definite, the
// Bellman Gram matrix is positive definite (Ψ̂ = A Φ with A of full row rank).
TEST(BellmanKernel, Theorem32PositiveDefiniteness) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RandomBellman r = make(30, seed, 0.2);
    const StateActionRbf rbf(Vector::Constant(3, 2.0));  // narrow enough for a well-conditioned base Gram
    Matrix g(r.expansion.num_points(), r.expansion.num_points());
    for (Index u = 0; u < g.rows(); ++u)
      for (Index v = 0; v < g.cols(); ++v) g(u, v) = rbf(r.expansion.points.row(u).transpose(), r.expansion.points.row(v).transpose());
    const double base_min = Eigen::SelfAdjointEigenSolver<Matrix>(g).eigenvalues().minCoeff();
    ASSERT_GT(base_min, 1e-10);
    const Matrix kb = BellmanKernel(rbf, r.expansion).to_dense();
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(kb).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(KernelRowCache, RowsAreExactAndTheLastTwoSurvive) {
  const RandomBellman r = make(30, 5, 0.2);
  const BellmanKernel k(StateActionRbf(Vector::Constant(3, 1.0)), r.expansion);
  const Matrix dense = k.to_dense();
  KernelRowCache cache(k, 8 * 30 * 2);  // two rows
  EXPECT_EQ(cache.capacity_rows(), 2u);
  const double* a = cache.row(3);
  const double* b = cache.row(7);
  for (int p = 0; p < 30; ++p) {
    EXPECT_EQ(a[p], dense(p, 3));  // to_dense stores row i as column i
    EXPECT_EQ(b[p], dense(p, 7));
  }
  cache.row(3);  // hit
  cache.row(9);  // evicts 7, keeps 3
  EXPECT_EQ(cache.hits(), 1u);
  const double* again = cache.row(3);
  EXPECT_EQ(again[5], dense(5, 3));
  EXPECT_EQ(cache.hits(), 2u);
}

// The float cache holds each entry of the double row rounded once, in half the bytes per row.
TEST(KernelRowCache, FloatRowsAreTheDoubleRowsRounded) {
  const RandomBellman r = make(30, 5, 0.2);
  const BellmanKernel k(StateActionRbf(Vector::Constant(3, 1.0)), r.expansion);
  const Matrix dense = k.to_dense();
  FloatKernelRowCache cache(k, 4 * 30 * 3);  // three rows
  EXPECT_EQ(cache.capacity_rows(), 3u);
  for (int i : {2, 11, 29, 2}) {
    const float* row = cache.row(i);
    for (int p = 0; p < 30; ++p) ASSERT_EQ(row[p], static_cast<float>(dense(p, i)));
  }
  EXPECT_EQ(cache.hits(), 1u);
}

TEST(StateActionRbf, WeightedGaussian) {
  const StateActionRbf k(Vector::Constant(2, 2.0));
  Vector a(2), b(2);
  a << 0.0, 1.0;
  b << 1.0, 1.0;
  EXPECT_NEAR(k(a, b), std::exp(-0.5 * 4.0), 1e-15);  // −½ w² Δ², w = 2, Δ = 1
  EXPECT_DOUBLE_EQ(k(a, a), 1.0);
  EXPECT_THROW(StateActionRbf(Vector::Constant(2, -1.0)), ConfigError);
}

}  // namespace
}  // namespace apibrm
