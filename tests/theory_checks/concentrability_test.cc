// Concentrability (4.14, 4.16): c_PI1 against closed forms (ρ = ν uniform on a doubly stochastic
// MDP: c = 1 before any step and under the uniform-action policy, √|A| after one step of a
// deterministic policy), ∞ without absolute
// continuity, c ≥ 1; C_PI by dynamic programming equals brute force over all policy sequences; the
// thesis' reading (π* twice) does not depend on π.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "theory_checks/concentrability.h"

namespace apibrm::theory {
namespace {

// 3 states, 2 actions, doubly stochastic transitions.
TabularMdp doubly_stochastic() {
  Matrix p0(3, 3), p1(3, 3);
  p0 << 0.5, 0.3, 0.2, 0.2, 0.5, 0.3, 0.3, 0.2, 0.5;
  p1 << 0.1, 0.1, 0.8, 0.8, 0.1, 0.1, 0.1, 0.8, 0.1;
  Matrix r(3, 2);
  r << 0, 1, 1, 0, 0.5, 0.5;
  return TabularMdp({p0, p1}, r, 0.9);
}

TEST(Concentrability, ClosedFormsOnADoublyStochasticMdp) {
  const TabularMdp mdp = doubly_stochastic();
  const Vector uniform = Vector::Constant(6, 1.0 / 6);
  const TabularPolicy star = TabularMdp::to_stochastic({0, 1, 0}, 2), pi = TabularMdp::to_stochastic({1, 1, 0}, 2);
  EXPECT_NEAR(concentrability_c1(mdp, uniform, uniform, star, pi, 0, 0), 1.0, 1e-12);
  // One step of a deterministic π from the uniform pair distribution: 1/3 on each (s', π(s')).
  EXPECT_NEAR(concentrability_c1(mdp, uniform, uniform, star, pi, 0, 1), std::sqrt(2.0), 1e-12);
  // The uniform-action policy keeps the uniform distribution (the columns of each P_a sum to 1): c = 1,
  // and one step of π after m1 steps of it gives √2 again.
  const TabularPolicy half = Matrix::Constant(3, 2, 0.5);
  EXPECT_NEAR(concentrability_c1(mdp, uniform, uniform, half, pi, 3, 1), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(concentrability_c1(mdp, uniform, uniform, half, half, 3, 4), 1.0, 1e-12);
  // ν missing a pair that μ charges: ∞.
  Vector nu = uniform;
  nu(1) = 0;
  nu /= nu.sum();
  EXPECT_EQ(concentrability_c1(mdp, uniform, nu, star, pi, 0, 1), std::numeric_limits<double>::infinity());
  // c ≥ 1 (Cauchy-Schwarz) for any ρ, ν.
  Vector rho(6), nu2(6);
  rho << 0.5, 0.1, 0.1, 0.1, 0.1, 0.1;
  nu2 << 0.1, 0.2, 0.3, 0.1, 0.2, 0.1;
  for (int m = 0; m < 4; ++m) EXPECT_GE(concentrability_c1(mdp, rho, nu2, star, pi, m, 3 - m), 1.0 - 1e-12);
  EXPECT_THROW(concentrability_c1(mdp, Vector::Constant(6, 0.5), uniform, star, pi, 0, 0), InputError);
}

TEST(Concentrability, DynamicProgrammeEqualsBruteForce) {
  // 2 states, 2 actions: 4 deterministic policies, 4^(K+1) sequences.
  Matrix p0(2, 2), p1(2, 2);
  p0 << 0.9, 0.1, 0.3, 0.7;
  p1 << 0.2, 0.8, 0.6, 0.4;
  const TabularMdp mdp({p0, p1}, Matrix::Zero(2, 2), 0.8);
  Vector rho(4), nu(4);
  rho << 0.7, 0.1, 0.1, 0.1;
  nu << 0.25, 0.25, 0.3, 0.2;
  const TabularPolicy star = TabularMdp::to_stochastic({1, 0}, 2);
  const int K = 2;
  const double r = 0.3, g = mdp.gamma();
  const CpiResult dp = concentrability_cpi(mdp, rho, nu, star, K, r);
  std::vector<DeterministicPolicy> pols{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  auto series = [&](int m1, int shift, const DeterministicPolicy& p) {
    double s = 0, gm = 1;
    for (int m = 0; m < dp.series_terms; ++m, gm *= g)
      s += gm * concentrability_c1(mdp, rho, nu, star, TabularMdp::to_stochastic(p, 2), m1, m + shift);
    return s;
  };
  double best = 0;
  for (const auto& q0 : pols)
    for (const auto& q1 : pols)
      for (const auto& q2 : pols) {
        const std::vector<DeterministicPolicy> seq{q0, q1, q2};
        double total = 0;
        for (int k = 0; k < K; ++k) {
          const double w = std::pow(error_propagation_weight(g, K, k), 2 * (1 - r));
          total += w * std::pow(series(K - k - 1, 1, seq[static_cast<size_t>(k) + 1]) + series(K - k, 0, seq[static_cast<size_t>(k)]), 2);
        }
        best = std::max(best, total);
      }
  EXPECT_NEAR(dp.value, std::pow((1 - g) / 2, 2) * best, 1e-9 * best);
  EXPECT_EQ(dp.maximiser.size(), 3u);
  // The thesis' reading uses π* in both factors: no dependence on π, at most the FMS sup.
  const CpiResult thesis = concentrability_cpi(mdp, rho, nu, star, K, r, ConcentrabilityForm::thesis);
  EXPECT_LE(thesis.value, dp.value + 1e-12);
  EXPECT_NEAR(concentrability_c1(mdp, rho, nu, star, TabularMdp::to_stochastic({0, 0}, 2), 1, 2, ConcentrabilityForm::thesis),
              concentrability_c1(mdp, rho, nu, star, TabularMdp::to_stochastic({1, 1}, 2), 1, 2, ConcentrabilityForm::thesis), 1e-15);
  EXPECT_NEAR(error_propagation_weight(0.5, 3, 0), 0.5 * 0.25 / (1 - 0.0625), 1e-15);
}

}  // namespace
}  // namespace apibrm::theory
