// core/rl/baselines/linear_basis.h with known answers: the polynomial's powers, the pendulum grid
// of Lagoudakis & Parr (centres, a value by hand), the action blocks of φ(s, a), Q = φᵀw, and the
// clear errors of a bad grid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/rl/baselines/linear_basis.h"

namespace apibrm {
namespace {

Vector Vector1(double a) { return Vector::Constant(1, a); }
Vector Vector2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

TEST(LinearBasis, PolynomialIsOneSAndSSquared) {
  const PolynomialBasis p({0}, 2);
  EXPECT_EQ(p.size(), 3);
  const Vector v = p.values(State::Constant(1, 3.0));
  EXPECT_EQ(v(0), 1.0);
  EXPECT_EQ(v(1), 3.0);
  EXPECT_EQ(v(2), 9.0);
}

TEST(LinearBasis, PendulumGridOfLagoudakisAndParr) {
  const double q = std::numbers::pi / 4;
  const RbfGridBasis g({0, 1}, Vector2(-q, -1), Vector2(q, 1), {3, 3}, Vector2(1, 1));
  ASSERT_EQ(g.size(), 10);
  EXPECT_NEAR(g.centres()(0, 0), -q, 1e-15);
  EXPECT_NEAR(g.centres()(1, 1), 0.0, 1e-15);  // the second variable runs fastest
  EXPECT_NEAR(g.centres()(8, 0), q, 1e-15);
  const Vector v = g.values(Vector2(0.1, -0.5));
  EXPECT_EQ(v(0), 1.0);
  // centre (0, 0) is the fifth: exp(−½ (0.1² + 0.5²))
  EXPECT_NEAR(v(5), std::exp(-0.5 * (0.01 + 0.25)), 1e-15);
}

TEST(LinearBasis, ActionBlocksAndLinearQ) {
  const auto p = std::make_shared<PolynomialBasis>(std::vector<int>{0}, 2);
  const LinearBasis b(p, 2);
  EXPECT_EQ(b.size(), 6);
  const Vector f = b.features(State::Constant(1, 2.0), 1);
  EXPECT_EQ(f.head(3).norm(), 0.0);
  EXPECT_EQ(f(5), 4.0);
  Vector w(6);
  w << 1, 0, 0, 0, 1, 1;  // Q(s, L) = 1, Q(s, R) = s + s²
  const LinearQFunction q(b, w);
  EXPECT_EQ(q.values(State::Constant(1, 2.0))(1), 6.0);
  EXPECT_EQ(q.greedy_action(State::Constant(1, 0.0)), 0);  // 1 > 0
  EXPECT_THROW(LinearQFunction(b, Vector::Zero(5)), InputError);
}

// Multilinear interpolation: the functions sum to 1, a node's function is 1 there, and weights
// equal to a bilinear function's node values reproduce it anywhere in the box.
TEST(LinearBasis, BilinearGridInterpolatesExactly) {
  const MultilinearGridBasis g({0, 1}, Vector2(-1, -3), Vector2(1, 3), {13, 13});
  ASSERT_EQ(g.size(), 169);
  auto f = [](double p, double v) { return 2.0 + 0.5 * p - 0.25 * v + 0.75 * p * v; };
  Vector w(169);
  for (int i = 0; i < 13; ++i)
    for (int j = 0; j < 13; ++j) w(i * 13 + j) = f(-1 + 2.0 * i / 12, -3 + 6.0 * j / 12);
  for (const auto& [p, v] : std::vector<std::pair<double, double>>{{0.1, 0.2}, {-0.97, 2.9}, {1.0, -3.0}, {0.33, 1.7}}) {
    const Vector phi = g.values(Vector2(p, v));
    EXPECT_NEAR(phi.sum(), 1.0, 1e-12);
    EXPECT_NEAR(phi.dot(w), f(p, v), 1e-12) << p << ", " << v;
  }
  EXPECT_NEAR(g.values(Vector2(-1 + 2.0 * 3 / 12, -3 + 6.0 * 5 / 12))(3 * 13 + 5), 1.0, 1e-12);
  EXPECT_NEAR(g.values(Vector2(5.0, 0.0)).dot(w), f(1.0, 0.0), 1e-12);  // clamped to the box
  EXPECT_THROW(MultilinearGridBasis({0}, Vector1(0), Vector1(1), {1}), ConfigError);
}

TEST(LinearBasis, BadGridsAreRefusedNamingTheKey) {
  try {
    RbfGridBasis({0}, Vector1(1.0), Vector1(0.0), {3}, Vector1(1.0));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lspi.rbf_high"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RbfGridBasis({0, 1}, Vector1(0.0), Vector1(1.0), {3}, Vector1(1.0)), ConfigError);
  EXPECT_THROW(RbfGridBasis({0}, Vector1(0.0), Vector1(1.0), {3}, Vector1(0.0)), ConfigError);
  EXPECT_THROW(PolynomialBasis({}, 2), ConfigError);
  EXPECT_THROW(PolynomialBasis({0}, 0), ConfigError);
  EXPECT_THROW(PolynomialBasis({3}, 2).values(State::Constant(1, 1.0)), InputError);
}

}  // namespace
}  // namespace apibrm
