// The pair Gram matrix and the interpolant norm (theory_checks/interpolant.h) on chain walk: the
// Gram matrix is the base kernel on every (s, a), and for q = Kα the norm qᵀK⁻¹q is αᵀKα.
#include <gtest/gtest.h>

#include "theory_checks/interpolant.h"

namespace apibrm::theory {
namespace {

TEST(Interpolant, GramAndNormOnChainWalk) {
  const apibrm::Setup setup = make_setup(Config::defaults());
  const Matrix K = pair_gram(setup, 8, 2);
  ASSERT_EQ(K.rows(), 16);
  EXPECT_TRUE(K.isApprox(K.transpose()));
  EXPECT_NEAR(K(0, 0), 1.0, 1e-15);
  const Vector z0 = (*setup.map)(setup.domain->state_of_index(0), 0), z5 = (*setup.map)(setup.domain->state_of_index(2), 1);
  EXPECT_NEAR(K(0, 5), (*setup.kernel)(z0, z5), 1e-15);  // index s·|A| + a
  Vector alpha(16);
  for (Index i = 0; i < 16; ++i) alpha(i) = 0.1 * static_cast<double>(i % 5) - 0.2;
  const Vector qv = K * alpha;
  Matrix q(8, 2);
  for (Index s = 0; s < 8; ++s)
    for (Index a = 0; a < 2; ++a) q(s, a) = qv(s * 2 + a);
  EXPECT_NEAR(interpolant_norm2(setup, q), alpha.dot(K * alpha), 1e-8);
}

}  // namespace
}  // namespace apibrm::theory
