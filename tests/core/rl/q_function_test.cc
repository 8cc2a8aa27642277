// KernelQFunction::values factorises the RBF into state and action parts (one exponential per
// point); it must equal the direct sum Σ_u α_u κ(z(s,a), z_u) + b of value(s, a) for every action,
// with index and one-hot action encodings, per-component weights, and 2, 4 and 5-D states, also
// when a third of the points carry α_u = 0 (which the factorised form leaves out).
#include <gtest/gtest.h>

#include <random>

#include "core/domains/registry.h"
#include "core/rl/q_function.h"

namespace apibrm {
namespace {

void check_factorised(const std::string& domain_name, ActionEncoding enc, bool anisotropic) {
  const auto domain = make_domain(domain_name, {});
  const StateActionMap map(*domain, enc);
  Rng rng(11);
  std::normal_distribution<double> g(0.0, 0.3);
  Vector w(map.dim());
  for (Index i = 0; i < w.size(); ++i) w(i) = anisotropic ? 0.5 + 0.3 * static_cast<double>(i) : 1.2;
  const int m = 40;
  Matrix pts(m, map.dim());
  Vector alpha(m);
  for (int u = 0; u < m; ++u) {
    State s = domain->initial_state(rng);
    for (Index i = 0; i < s.size(); ++i) s(i) += g(rng);
    pts.row(u) = map(s, u % domain->num_actions()).transpose();
    alpha(u) = u % 3 == 0 ? 0.0 : g(rng);  // zero weights: left out of the factorised form
  }
  const KernelQFunction q(map, StateActionRbf(w), pts, alpha, 0.37);
  for (int trial = 0; trial < 20; ++trial) {
    State s = domain->initial_state(rng);
    for (Index i = 0; i < s.size(); ++i) s(i) += g(rng);
    const Vector v = q.values(s);
    ASSERT_EQ(v.size(), domain->num_actions());
    for (int a = 0; a < domain->num_actions(); ++a) EXPECT_NEAR(v(a), q.value(s, a), 1e-12 * (1 + std::abs(v(a)))) << domain_name;
  }
}

TEST(KernelQFunction, FactorisedValuesEqualTheDirectSum) {
  for (const char* d : {"inverted_pendulum", "cart_pole", "car_on_hill", "bicycle_ride"})
    for (ActionEncoding enc : {ActionEncoding::index, ActionEncoding::one_hot})
      for (bool aniso : {false, true}) check_factorised(d, enc, aniso);
}

TEST(KernelQFunction, PointsOffTheActionLatticeUseTheDirectSum) {
  const auto domain = make_domain("car_on_hill", {});
  const StateActionMap map(*domain);
  Matrix pts(2, 3);
  pts << 0.1, 0.2, 1.5,  // action part 1.5 is no ψ(a): not factorisable
      -0.3, 0.4, 2.0;
  const KernelQFunction q(map, StateActionRbf::isotropic(3, 1.0), pts, Vector::Constant(2, 0.5), 0.0);
  State s(2);
  s << 0.05, -0.1;
  const Vector v = q.values(s);
  for (int a = 0; a < 2; ++a) EXPECT_DOUBLE_EQ(v(a), q.value(s, a));
}

// ‖Q̂ − b‖²_H = αᵀ K α with the full Gram matrix (zero α entries included), and ‖2 k(z, ·)‖² = 4.
TEST(KernelQFunction, RkhsNormIsTheQuadraticFormOfTheGramMatrix) {
  const auto domain = make_domain("inverted_pendulum", {});
  const StateActionMap map(*domain);
  const StateActionRbf kernel = StateActionRbf::isotropic(3, 0.7);
  Rng rng(5);
  std::normal_distribution<double> g(0.0, 0.4);
  const int m = 30;
  Matrix pts(m, 3);
  Vector alpha(m);
  for (int u = 0; u < m; ++u) {
    pts.row(u) << g(rng), g(rng), static_cast<double>(u % 3);
    alpha(u) = u % 4 == 0 ? 0.0 : g(rng);
  }
  Matrix K(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) K(i, j) = kernel(pts.row(i).transpose(), pts.row(j).transpose());
  const KernelQFunction q(map, kernel, pts, alpha, 1.5);
  EXPECT_NEAR(q.rkhs_norm2(), alpha.dot(K * alpha), 1e-12);
  const KernelQFunction single(map, kernel, pts.topRows(1), Vector::Constant(1, 2.0), -3.0);
  EXPECT_DOUBLE_EQ(single.rkhs_norm2(), 4.0);
}

}  // namespace
}  // namespace apibrm
