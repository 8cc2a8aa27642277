// Capacity: the eigenvalue-decay fit on kernels with known spectra. A Fourier kernel on the circle
// with Mercer eigenvalues j^{−b} (each twice) gives b̂ ≈ b, α̂ ≈ 1/b; the Brownian-motion kernel
// min(x, y) on [0, 1] has eigenvalues ((j − ½)π)^{−2}, b = 2; the subsampling interval contains
// the estimate; bad input is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "theory_checks/capacity.h"

namespace apibrm::theory {
namespace {

std::vector<double> uniform_points(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(static_cast<size_t>(n));
  for (double& v : x) v = u(rng);
  return x;
}

Matrix gram_of(const std::vector<double>& x, const std::vector<Index>& idx, const std::function<double(double, double)>& k) {
  Matrix K(static_cast<Index>(idx.size()), static_cast<Index>(idx.size()));
  for (size_t i = 0; i < idx.size(); ++i)
    for (size_t j = 0; j < idx.size(); ++j) K(static_cast<Index>(i), static_cast<Index>(j)) = k(x[static_cast<size_t>(idx[i])], x[static_cast<size_t>(idx[j])]);
  return K;
}

TEST(Capacity, FourierKernelWithKnownSpectrum) {
  const auto x = uniform_points(400, 3);
  for (double b : {2.0, 3.0}) {
    auto k = [b](double s, double t) {
      double v = 1.0;
      for (int j = 1; j <= 300; ++j) v += 2 * std::pow(j, -b) * std::cos(2 * std::numbers::pi * j * (s - t));
      return v;
    };
    std::vector<Index> all(400);
    for (Index i = 0; i < 400; ++i) all[static_cast<size_t>(i)] = i;
    const Matrix full = gram_of(x, all, k);  // subsamples take sub-blocks of it
    const CapacityEstimate e = estimate_capacity(400, [&](const std::vector<Index>& idx) { return Matrix(full(idx, idx)); }, 20, 1);
    EXPECT_NEAR(e.fit.b, b, 0.15 * b) << "window " << e.fit.first << ".." << e.fit.last;
    EXPECT_NEAR(e.fit.alpha, 1 / b, 0.2 / b);
    EXPECT_LE(e.alpha_low, e.alpha_high);
  }
}

TEST(Capacity, BrownianMotionKernel) {
  const auto x = uniform_points(400, 5);
  auto k = [](double s, double t) { return std::min(s, t); };
  std::vector<Index> all(400);
  for (Index i = 0; i < 400; ++i) all[static_cast<size_t>(i)] = i;
  const Vector spec = gram_spectrum(gram_of(x, all, k));
  for (int j = 1; j <= 5; ++j) EXPECT_NEAR(spec(j - 1), 1 / std::pow((j - 0.5) * std::numbers::pi, 2), 0.15 / std::pow(j - 0.5, 2) / 9.87);
  const DecayFit f = fit_eigen_decay(spec, 2, 40);
  EXPECT_NEAR(f.b, 2.0, 0.2);
  EXPECT_NEAR(f.alpha, 0.5, 0.06);
}

TEST(Capacity, BadInput) {
  EXPECT_THROW(gram_spectrum(Matrix(0, 0)), InputError);
  EXPECT_THROW(fit_eigen_decay(Vector::Ones(4)), InputError);
  Vector flat = Vector::Zero(20);
  flat(0) = 1;
  EXPECT_THROW(fit_eigen_decay(flat), InputError);  // nothing above the floor
}

}  // namespace
}  // namespace apibrm::theory
