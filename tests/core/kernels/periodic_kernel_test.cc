// The periodic kernel k_b(t) = 1 + 2 Σ_j j^{−b} cos 2πjt (core/kernels/periodic_kernel.h): the
// closed form equals its series, its Mercer eigenvalues under the uniform law are 1 and j^{−b}
// twice, it is positive semi-definite, and on state-action points it is per action independent.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/kernels/base_kernel.h"
#include "core/kernels/periodic_kernel.h"

namespace apibrm {
namespace {

TEST(PeriodicKernel, ClosedFormEqualsItsSeries) {
  // The truncated series differs from the full one by at most 2 J^{1−b}/(b − 1).
  for (int b : {2, 4, 6, 8, 16}) {
    const PeriodicKernel k(b, 1);
    ASSERT_TRUE(k.closed_form());
    const long terms = b == 2 ? 1000000 : 20000;
    const double tail = 2.0 * std::pow(static_cast<double>(terms), 1.0 - b) / (b - 1.0);
    for (double t : {0.0, 0.01, 0.1, 0.25, 1.0 / 3.0, 0.5, 0.77, 0.999, -0.2, 2.4})
      EXPECT_NEAR(k(t), PeriodicKernel::series(b, terms, t), tail + 1e-12) << "b " << b << " t " << t;
  }
  // k_2(0) = 1 + 2ζ(2) = 1 + π²/3 and k_4(0) = 1 + 2ζ(4) = 1 + π⁴/45, exactly.
  EXPECT_NEAR(PeriodicKernel(2, 1)(0.0), 1.0 + std::numbers::pi * std::numbers::pi / 3.0, 1e-14);
  EXPECT_NEAR(PeriodicKernel(4, 1)(0.0), 1.0 + std::pow(std::numbers::pi, 4) / 45.0, 1e-14);
  // k_2(½) = 1 − 2·(π²/12) = 1 − π²/6 (Σ (−1)^j / j² = −π²/12).
  EXPECT_NEAR(PeriodicKernel(2, 1)(0.5), 1.0 - std::numbers::pi * std::numbers::pi / 6.0, 1e-14);
}

TEST(PeriodicKernel, TruncatedIsItsSeriesWithinItsBound) {
  const PeriodicKernel k(3.0, 500);
  EXPECT_FALSE(k.closed_form());
  EXPECT_NEAR(k.truncation_bound(), 2.0 * std::pow(500.0, -2.0) / 2.0, 1e-18);
  for (double t : {0.0, 0.1, 0.5, 0.9})
    EXPECT_NEAR(k(t), PeriodicKernel::series(3.0, 500, t), 1e-13);
  const double zeta3 = 1.2020569031595942;
  EXPECT_NEAR(k(0.0), 1.0 + 2.0 * zeta3, k.truncation_bound());
  EXPECT_GT(std::abs(k(0.0) - 1.0 - 2.0 * zeta3), 0.1 * k.truncation_bound());  // the bound is not loose by 10×
}

// The tabulated truncated series (cubic Hermite between exact nodes) is the series within its
// stated interpolation bound, between the nodes too, for a rough (b = 1.5) and a smooth (b = 3) kernel.
TEST(PeriodicKernel, TableIsTheSeriesWithinItsInterpolationBound) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> t01(0.0, 1.0);
  for (const auto& [b, terms] : {std::pair{1.5, 1000}, std::pair{3.0, 1000}, std::pair{5.0, 20}}) {
    const PeriodicKernel k(b, terms);
    const double bound = k.interpolation_bound();
    EXPECT_GT(bound, 0.0);
    EXPECT_LT(bound, b == 1.5 ? 1e-8 : 1e-12) << "b " << b;
    double worst = 0.0;
    for (int i = 0; i < 400; ++i) {
      const double t = i < 200 ? t01(rng) : t01(rng) * 1e-4;  // half of them near the cusp at 0
      worst = std::max(worst, std::abs(k(t) - PeriodicKernel::series(b, terms, t)));
    }
    EXPECT_LE(worst, bound + 1e-13) << "b " << b;
  }
  EXPECT_EQ(PeriodicKernel(4.0, 10).interpolation_bound(), 0.0);  // closed form
}

TEST(PeriodicKernel, SymmetricPeriodicAndLargestAtZero) {
  for (double b : {2.0, 2.5, 4.0}) {
    const PeriodicKernel k(b, 2000);
    for (double t : {0.05, 0.3, 0.49}) {
      EXPECT_NEAR(k(t), k(-t), 1e-12);
      EXPECT_NEAR(k(t), k(t + 1.0), 1e-12);
      EXPECT_LT(k(t), k(0.0));
    }
  }
}

// On the grid x_i = i/N the Gram matrix is circulant: the eigenvalues of K/N are the DFT of k on
// the grid, Σ_{k∈Z} |m + kN|^{−b} (|0|^{−b} = 1): the Mercer eigenvalue m^{−b} plus its aliases.
double aliased_eigenvalue(int m, int N, int b) {
  double s = m == 0 ? 1.0 : std::pow(m, -b);
  for (long k = 200000; k >= 1; --k) s += std::pow(k * N + m, -b) + std::pow(k * N - m, -b);
  return s;
}

TEST(PeriodicKernel, MercerEigenvaluesUnderTheUniformLaw) {
  const int N = 64;
  for (int b : {2, 4}) {
    const PeriodicKernel k(b, 1);
    Matrix K(N, N);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) K(i, j) = k(static_cast<double>(i - j) / N) / N;
    const Vector ev = Eigen::SelfAdjointEigenSolver<Matrix>(K).eigenvalues();  // ascending
    std::vector<double> expected;
    for (int m = 0; m < N; ++m) expected.push_back(aliased_eigenvalue(m, N, b));  // m and N − m: the pair
    std::sort(expected.begin(), expected.end());
    const double tol = b == 2 ? 5e-9 : 1e-13;  // the alias sum's tail beyond k = 2·10⁵
    for (int i = 0; i < N; ++i) EXPECT_NEAR(ev(i), expected[static_cast<size_t>(i)], tol) << "b " << b << " i " << i;
    // the largest: 1 (the constant) and 1, ¼, ⅑ … for b = 2 each twice, up to aliases of order N^{−b}
    for (int m = 2; m <= 4; ++m) EXPECT_NEAR(ev(N - 1 - 2 * m), std::pow(m, -b), 2.0 * 1.645 * std::pow(N - m, -b));  // 2ζ(b) (N − m)^{−b} ≥ the aliases
  }
}

TEST(StateActionPeriodic, PerActionIndependentAndPositiveSemiDefinite) {
  const BaseKernel kappa = StateActionPeriodic(1, 2, PeriodicKernel(3.0, 300));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Matrix pts(60, 2);
  for (Index i = 0; i < pts.rows(); ++i) pts.row(i) << u(rng), static_cast<double>(1 + i % 3);
  Matrix G(pts.rows(), pts.rows());
  for (Index i = 0; i < pts.rows(); ++i) kappa.row(pts.row(i).transpose(), pts, G.col(i));
  EXPECT_TRUE(G.isApprox(G.transpose(), 1e-14));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(G).eigenvalues().minCoeff(), -1e-10);
  EXPECT_EQ(kappa(pts.row(0).transpose(), pts.row(1).transpose()), 0.0);  // actions 1 and 2
  EXPECT_NEAR(kappa(pts.row(0).transpose(), pts.row(3).transpose()),
              PeriodicKernel(3.0, 300)(pts(0, 0) - pts(3, 0)), 1e-15);
  EXPECT_EQ(kappa.rbf(), nullptr);
  EXPECT_EQ(kappa.type(), "periodic");
}

// E k_b(t + ξ), ξ ~ N(0, v) wrapped, by the trapezoidal rule on N nodes against the density
// p(u) = 1 + 2 Σ_j e^{−2π²vj²} cos 2πju (exact for the periodic integrand up to aliases of order
// N^{−b}, the kink's for b = 2).
double convolved(const std::function<double(double)>& f, double v, double t, int N) {
  double s = 0.0;
  for (int i = 0; i < N; ++i) {
    const double u = static_cast<double>(i) / N;
    double p = 1.0;
    for (int j = 1; j <= 200; ++j) p += 2.0 * std::exp(-2.0 * std::numbers::pi * std::numbers::pi * v * j * j) * std::cos(2.0 * std::numbers::pi * j * u);
    s += f(t + u) * p;
  }
  return s / N;
}

TEST(StateActionPeriodic, LawPointsAreTheStepNoisesMeanEmbeddings) {
  const double v = 0.05 * 0.05;
  for (const auto& [b, terms, tol] : {std::tuple{4.0, 1, 1e-12}, {2.0, 1, 2e-7}, {3.0, 400, 1e-9}}) {
    const PeriodicKernel k(b, terms);
    const StateActionPeriodic kappa(1, 3, k, v);  // z = (x, a, m)
    const auto k1 = [&](double t) { return kappa.smoothed(t, 1); };
    for (double t : {0.0, 0.03, 0.31, 0.77}) {
      const double once = convolved([&](double y) { return k(y); }, v, t, 1 << 14);
      EXPECT_NEAR(kappa.smoothed(t, 1), once, tol) << "b " << b << " t " << t;
      EXPECT_NEAR(kappa.smoothed(t, 2), convolved(k1, v, t, 1 << 12), 1e-12) << "b " << b << " t " << t;
      Vector z1(3), z2(3);
      z1 << 0.2, 1.0, 0.0;
      z2 << 0.2 - t, 1.0, 1.0;
      EXPECT_EQ(kappa(z1, z2), kappa.smoothed(t, 1));
      z1(2) = 1.0;
      EXPECT_EQ(kappa(z1, z2), kappa.smoothed(t, 2));
      z1(2) = 0.0;
      z2(2) = 0.0;
      EXPECT_EQ(kappa(z1, z2), k(t));  // observed points: the kernel itself
      z2(1) = 2.0;
      EXPECT_EQ(kappa(z1, z2), 0.0);  // another action
    }
  }
  // the Gram matrix of observed and law points is positive semi-definite
  const StateActionPeriodic kappa(1, 3, PeriodicKernel(2.0, 1), v);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Matrix pts(60, 3);
  for (Index i = 0; i < pts.rows(); ++i) pts.row(i) << u(rng), static_cast<double>(i % 2), static_cast<double>((i / 2) % 2);
  Matrix G(pts.rows(), pts.rows());
  for (Index i = 0; i < pts.rows(); ++i) kappa.row(pts.row(i).transpose(), pts, G.col(i));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix>(G).eigenvalues().minCoeff(), -1e-10);
}

TEST(PeriodicKernel, RefusesBadParametersNamingThem) {
  auto names = [](auto make, const std::string& key) {
    try {
      make();
    } catch (const ConfigError& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(names([] { PeriodicKernel(1.0, 10); }, "kernel.b"));
  EXPECT_TRUE(names([] { PeriodicKernel(16.5, 10); }, "kernel.b"));
  EXPECT_TRUE(names([] { PeriodicKernel(std::nan(""), 10); }, "kernel.b"));
  EXPECT_TRUE(names([] { PeriodicKernel(3.0, 0); }, "kernel.terms"));
  EXPECT_TRUE(names([] { StateActionPeriodic(1, 1, PeriodicKernel(2.0, 1)); }, "kernel.type"));
  EXPECT_TRUE(names([] { StateActionPeriodic(1, 2, PeriodicKernel(2.0, 1), 0.01); }, "kernel.type"));  // no room for the law component
  EXPECT_TRUE(names([] { StateActionPeriodic(1, 3, PeriodicKernel(2.0, 1), -1.0); }, "sampling.next_state"));
}

}  // namespace
}  // namespace apibrm
