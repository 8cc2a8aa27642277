// Known answers for the Nyström basis (core/kernels/nystrom_basis.h):
//   - the coordinates of landmarks reproduce the kernel: ⟨ψ(z), ψ(z')⟩ = κ(z, z');
//   - pivoted Cholesky takes the candidate with the largest residual first, stops at the rank or
//     when every residual left is below the tolerance, and then every candidate is that close;
//   - coordinates on landmarks added later extend the earlier ones (forward substitution);
//   - α = L⁻ᵀθ gives Σ_j α_j κ(z, l_j) = ψ(z)ᵀθ at any z;
//   - a restored basis is the saved one.
#include <gtest/gtest.h>

#include <random>

#include "core/kernels/nystrom_basis.h"

namespace apibrm {
namespace {

Matrix points(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  Matrix x(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) x(i, j) = u(rng);
  return x;
}

Vector coords(const NystromBasis& b, const Matrix& x, Index u) {
  Vector c;
  b.extend_coordinates(x, {{u, 1.0}}, 0, c);
  return c;
}

// The squared distance of Φ(x_u) from the span: κ(x, x) − ‖ψ(x)‖².
double residual(const NystromBasis& b, const Matrix& x, Index u) {
  return b.kernel()(x.row(u).transpose(), x.row(u).transpose()) - coords(b, x, u).squaredNorm();
}

TEST(NystromBasis, LandmarkCoordinatesReproduceTheKernel) {
  const Matrix x = points(30, 1);
  NystromBasis b(StateActionRbf::isotropic(3, 0.8), 1000, 1e-10);
  const auto taken = b.select(x);
  ASSERT_EQ(taken.size(), 30u);
  for (Index i = 0; i < 30; ++i)
    for (Index j = 0; j < 30; ++j)
      EXPECT_NEAR(coords(b, x, i).dot(coords(b, x, j)), b.kernel()(x.row(i).transpose(), x.row(j).transpose()), 1e-9);
}

TEST(NystromBasis, PivotsOnTheLargestResidualUntilTheToleranceOrTheRank) {
  const Matrix x = points(200, 2);
  const double tol = 1e-2;
  NystromBasis b(StateActionRbf::isotropic(3, 0.8), 1000, tol);
  const auto taken = b.select(x);
  ASSERT_GT(taken.size(), 5u);
  ASSERT_LT(taken.size(), 200u);
  for (Index u = 0; u < 200; ++u) EXPECT_LE(residual(b, x, u), tol + 1e-12) << u;
  // The pivot order: each landmark had the largest residual on the landmarks before it.
  for (size_t k = 1; k < taken.size(); ++k) {
    NystromBasis before(StateActionRbf::isotropic(3, 0.8), static_cast<Index>(k), tol);
    before.select(x);
    double best = -1;
    for (Index u = 0; u < 200; ++u) best = std::max(best, residual(before, x, u));
    EXPECT_NEAR(residual(before, x, taken[k]), best, 1e-12) << k;
    if (k > 6) break;
  }
  NystromBasis capped(StateActionRbf::isotropic(3, 0.8), 4, tol);
  EXPECT_EQ(capped.select(x).size(), 4u);
  EXPECT_EQ(capped.select(points(20, 3)).size(), 0u);  // full: nothing more is taken
}

TEST(NystromBasis, LaterLandmarksExtendTheCoordinates) {
  const Matrix x = points(60, 4);
  NystromBasis b(StateActionRbf::isotropic(3, 0.8), 1000, 1e-3);
  b.select(x.topRows(20));
  const Index m0 = b.rank();
  const std::vector<std::pair<Index, double>> terms = {{40, 1.0}, {41, -0.9}};  // a Bellman expansion
  Vector early;
  b.extend_coordinates(x, terms, 0, early);
  b.select(x.bottomRows(40));
  ASSERT_GT(b.rank(), m0);
  Vector extended = early, direct;
  b.extend_coordinates(x, terms, m0, extended);
  b.extend_coordinates(x, terms, 0, direct);
  EXPECT_LT((extended - direct).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((extended.head(m0) - early).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(NystromBasis, PointWeightsGiveTheSameFunction) {
  const Matrix x = points(80, 5);
  NystromBasis b(StateActionRbf::isotropic(3, 0.8), 25, 1e-6);
  b.select(x);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01;
  Vector theta(b.rank());
  for (Index i = 0; i < theta.size(); ++i) theta(i) = n01(rng);
  const Vector alpha = b.point_weights(theta);
  Vector k(b.rank());
  for (Index u = 0; u < 80; ++u) {
    b.kernel().row(x.row(u).transpose(), b.landmarks(), k);
    EXPECT_NEAR(alpha.dot(k), coords(b, x, u).dot(theta), 1e-9);
  }
}

TEST(NystromBasis, RestoredIsTheSaved) {
  const Matrix x = points(50, 6);
  NystromBasis a(StateActionRbf::isotropic(3, 0.8), 100, 1e-3);
  a.select(x);
  ArchiveWriter w;
  a.save(w);
  NystromBasis b(StateActionRbf::isotropic(3, 0.8), 100, 1e-3);
  const std::string bytes = w.bytes();
  ArchiveReader r(bytes, "test");
  b.restore(r);
  r.finish();
  ASSERT_EQ(a.rank(), b.rank());
  for (Index u = 0; u < 50; ++u) EXPECT_EQ(coords(a, x, u), coords(b, x, u));
  const Matrix more = points(30, 7);
  EXPECT_EQ(a.select(more), b.select(more));
}

}  // namespace
}  // namespace apibrm
