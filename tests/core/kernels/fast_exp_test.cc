// core/kernels/fast_exp.h: exp(−d) within 1 ulp of std::exp over [0, 700] (2·10⁶ points), exact at
// 0, 0 beyond 700; the array form gives the scalar form's bits, also in place.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/kernels/fast_exp.h"

namespace apibrm {
namespace {

TEST(FastExp, WithinOneUlpOfStdExp) {
  double worst = 0.0;
  for (long k = 0; k <= 2000000; ++k) {
    const double d = 700.0 * static_cast<double>(k) / 2000000.0;
    const double ref = std::exp(-d);
    worst = std::max(worst, std::abs(exp_neg(d) - ref) / (ref * std::numeric_limits<double>::epsilon()));
  }
  EXPECT_LE(worst, 1.0);  // the certified greedy bound allows 8 for both exponentials together
  EXPECT_EQ(exp_neg(0.0), 1.0);
  EXPECT_EQ(exp_neg(700.5), 0.0);
  EXPECT_EQ(exp_neg(1e300), 0.0);
}

TEST(FastExp, ArrayEqualsScalar) {
  std::vector<double> d(1001), out(1001);
  for (size_t k = 0; k < d.size(); ++k) d[k] = 0.37 * static_cast<double>(k);
  exp_neg_array(d.data(), out.data(), static_cast<long>(d.size()));
  for (size_t k = 0; k < d.size(); ++k) ASSERT_EQ(out[k], exp_neg(d[k])) << d[k];
  exp_neg_array(d.data(), d.data(), static_cast<long>(d.size()));
  EXPECT_EQ(d, out);
}

}  // namespace
}  // namespace apibrm
