// The base kernel κ(z, z′) = exp(−½ Σ_i w_i² (z_i − z′_i)²) (core/kernels/state_action_rbf.h) and
// the input map z = (φ(s), ψ(a)) with index and one-hot action encodings.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/kernels/state_action_rbf.h"

namespace apibrm {
namespace {

TEST(StateActionRbf, ValueByHand) {
  Vector w(2), a(2), b(2);
  w << 1.0, 2.0;
  a << 0.0, 1.0;
  b << 1.0, 0.5;
  const StateActionRbf k(w);
  EXPECT_NEAR(k(a, b), std::exp(-0.5 * (1.0 * 1.0 + 4.0 * 0.25)), 1e-15);
  EXPECT_EQ(k(a, a), 1.0);
  EXPECT_NEAR(StateActionRbf::isotropic(2, 0.5)(a, b), std::exp(-0.5 * 0.25 * 1.25), 1e-15);
}

TEST(StateActionRbf, RowEqualsPointwise) {
  const StateActionRbf k = StateActionRbf::isotropic(3, 0.7);
  Matrix pts(4, 3);
  pts << 0, 0, 0, 1, 2, 3, -1, 0.5, 2, 0.1, 0.1, 0.1;
  const Vector z = pts.row(1).transpose();
  Vector out(4);
  k.row(z, pts, out);
  for (Index u = 0; u < 4; ++u) EXPECT_NEAR(out(u), k(z, pts.row(u).transpose()), 1e-15);
}

TEST(StateActionEncoder, IndexAndOneHot) {
  Vector phi(2);
  phi << 0.3, -0.2;
  const StateActionEncoder index(2, 3), hot(2, 3, ActionEncoding::one_hot);
  EXPECT_EQ(index.dim(), 3);
  EXPECT_EQ(hot.dim(), 5);
  EXPECT_TRUE(index.encode(phi, 2).isApprox((Vector(3) << 0.3, -0.2, 3.0).finished()));  // ψ(a) = a + 1
  EXPECT_TRUE(hot.encode(phi, 1).isApprox((Vector(5) << 0.3, -0.2, 0, 1, 0).finished()));
  EXPECT_EQ(parse_action_encoding("one_hot"), ActionEncoding::one_hot);
  EXPECT_THROW(parse_action_encoding("thermometer"), ConfigError);
}

}  // namespace
}  // namespace apibrm
