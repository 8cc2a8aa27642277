// The calibration processes (theory_checks/mixing_calibration.h): the two-state chain's exact β(a)
// is the closed form 2π₀π₁|1 − p − q|^a, simulated paths start stationary and visit states in the
// stationary proportions, and AR(1) paths have the stationary variance 1 and lag-1 correlation φ.
#include <gtest/gtest.h>

#include <cmath>

#include "theory_checks/mixing_calibration.h"

namespace apibrm::theory {
namespace {

TEST(MixingCalibration, TwoStateChainClosedForm) {
  const CalibrationProcess p = calibration_processes().front();
  ASSERT_EQ(p.name, "2-state chain");
  const double a = p.P(0, 1), b = p.P(1, 0);  // p = 0.2, q = 0.35
  const double pi0 = b / (a + b), pi1 = a / (a + b);
  const Vector exact = exact_beta(p, 5);
  for (int l = 1; l <= 5; ++l) EXPECT_NEAR(exact(l - 1), 2 * pi0 * pi1 * std::pow(std::abs(1 - a - b), l), 1e-12);
}

TEST(MixingCalibration, PathsAreStationary) {
  const auto procs = calibration_processes();
  ASSERT_EQ(procs.size(), 5u);
  Rng rng(2);
  const Matrix chain = simulate_path(procs[0], 200000, rng);
  EXPECT_NEAR((chain.array() == 0.0).cast<double>().mean(), 0.35 / 0.55, 0.01);
  const Matrix ar = simulate_path(procs[4], 200000, rng);  // φ = 0.8
  const Vector x = ar.col(0);
  EXPECT_NEAR(x.squaredNorm() / static_cast<double>(x.size()), 1.0, 0.03);
  EXPECT_NEAR(x.head(x.size() - 1).dot(x.tail(x.size() - 1)) / static_cast<double>(x.size()), 0.8, 0.03);
}

}  // namespace
}  // namespace apibrm::theory
