// Table 3.1 (thesis lines 5541-5558) as tests: each limit of (ε, Δ) of ℓ_{ε,Δ} (line 5505), rescaled
// as DEVIATIONS T7 says, reproduces the loss the table names; and ℓ̃'s derivative and curvature are
// those of ℓ̃ (finite differences), as the Newton solver needs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/svr/eps_delta_loss.h"

namespace apibrm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sup_gap(const std::function<double(double)>& f, const std::function<double(double)>& g) {
  double m = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double z = -5.0 + 10.0 * i / 20000.0;
    m = std::max(m, std::abs(f(z) - g(z)));
  }
  return m;
}

double linear_insensitive(double z, double eps) { return std::max(0.0, std::abs(z) - eps); }

TEST(Table31, DeltaInfiniteEpsilonZeroIsQuadratic) {
  const svr::EpsDeltaLoss loss{0.0, kInf};
  EXPECT_EQ(sup_gap([&](double z) { return loss.value(z); }, [](double z) { return z * z; }), 0.0);
}

TEST(Table31, FiniteDeltaEpsilonZeroIsHuber) {
  for (double delta : {0.3, 1.0, 2.5}) {
    // The Huber loss H_Δ(z) = ½z² for |z| ≤ Δ, Δ(|z| − Δ/2) beyond: ℓ_{0,Δ} = 2 H_Δ, ℓ̃ = H_Δ/Δ.
    auto huber = [delta](double z) { return std::abs(z) <= delta ? 0.5 * z * z : delta * (std::abs(z) - 0.5 * delta); };
    EXPECT_LT(sup_gap([&](double z) { return svr::eps_delta_loss(z, 0.0, delta); }, [&](double z) { return 2 * huber(z); }),
              1e-12);
    const svr::EpsDeltaLoss loss{0.0, delta};
    EXPECT_LT(sup_gap([&](double z) { return loss.value(z); }, [&](double z) { return huber(z) / delta; }), 1e-12);
  }
}

TEST(Table31, DeltaInfiniteIsQuadraticInsensitive) {
  for (double eps : {0.05, 0.5}) {
    const svr::EpsDeltaLoss loss{eps, kInf};
    EXPECT_EQ(sup_gap([&](double z) { return loss.value(z); },
                      [&](double z) { return std::pow(linear_insensitive(z, eps), 2); }),
              0.0);
  }
}

// Δ → ε: the rescaled loss tends to the linear (ε = 0) and linear-insensitive losses, from below,
// within (Δ − ε)/2; the printed ℓ_{ε,Δ} itself tends to 0 (T7: the table's rows hold rescaled only).
TEST(Table31, DeltaToEpsilonIsLinearInsensitiveWhenRescaled) {
  for (double eps : {0.0, 0.1}) {
    double last = kInf;
    for (double gap : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6}) {
      const svr::EpsDeltaLoss loss{eps, eps + gap};
      const double g = sup_gap([&](double z) { return loss.value(z); }, [&](double z) { return linear_insensitive(z, eps); });
      EXPECT_LE(g, 0.5 * gap + 1e-12);
      EXPECT_GE(g, 0.4 * gap) << "the bound is attained beyond Δ";
      EXPECT_LT(g, last);
      last = g;
      for (double z : {-3.0, -0.2, 0.0, 0.07, 1.5})
        EXPECT_LE(loss.value(z), linear_insensitive(z, eps) + 1e-15) << "from below";
      EXPECT_LT(sup_gap([&](double z) { return svr::eps_delta_loss(z, eps, eps + gap); }, [](double) { return 0.0; }),
                2.0 * gap * 5.0 + 1e-12)
          << "the printed loss vanishes as Δ → ε";
    }
  }
}

TEST(EpsDeltaLoss, DerivativeAndCurvatureMatchFiniteDifferences) {
  for (const svr::EpsDeltaLoss loss : {svr::EpsDeltaLoss{0.1, 0.6}, svr::EpsDeltaLoss{0.0, 1.0}, svr::EpsDeltaLoss{0.2, kInf}}) {
    for (double z = -2.0; z <= 2.0; z += 0.0137) {
      const double h = 1e-6;
      const double fd = (loss.value(z + h) - loss.value(z - h)) / (2 * h);
      EXPECT_NEAR(loss.derivative(z), fd, 1e-6) << "z = " << z;
      const double fd2 = (loss.derivative(z + h) - loss.derivative(z - h)) / (2 * h);
      if (loss.part(z - h) == loss.part(z + h)) {
        EXPECT_NEAR(loss.curvature(z), fd2, 1e-5) << "z = " << z;
      }
    }
    if (!loss.quadratic_only()) {
      EXPECT_DOUBLE_EQ(loss.derivative(10.0), 1.0) << "slope ±1 beyond Δ: the dual's box C";
    }
  }
}

TEST(EpsDeltaLoss, PartsAreTheSupportSets) {
  const svr::EpsDeltaLoss loss{0.1, 0.5};
  EXPECT_EQ(loss.part(0.1), svr::LossPart::tube);
  EXPECT_EQ(loss.part(-0.3), svr::LossPart::quadratic);
  EXPECT_EQ(loss.part(0.5), svr::LossPart::linear);
  EXPECT_EQ(svr::EpsDeltaLoss({0.1, kInf}).part(1e300), svr::LossPart::quadratic);
}

}  // namespace
}  // namespace apibrm
