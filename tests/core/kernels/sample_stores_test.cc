// The sample stores (core/kernels/sample_stores.h) against the batch representation: a
// BellmanSampleStore serves the same K̃ entries and columns as BellmanKernel on the same samples,
// its c_t is the sum of the coefficients, and erased samples are gone; PointSampleStore is the RBF
// exp(−γ‖x − x′‖²).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/kernels/bellman_kernel.h"
#include "core/kernels/sample_stores.h"

namespace apibrm {
namespace {

TEST(BellmanSampleStore, SameKernelAsTheBatchRepresentation) {
  const StateActionRbf base = StateActionRbf::isotropic(2, 0.8);
  Rng rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  BellmanSampleStore store(base);
  BellmanExpansionBuilder builder(2);
  std::vector<svr::SampleId> ids;
  for (int t = 0; t < 12; ++t) {
    Vector z(2), z2(2);
    z << u(rng), u(rng);
    z2 << u(rng), u(rng);
    const double c2 = t % 3 == 0 ? 0.0 : -0.9;  // every third sample is terminal
    ids.push_back(c2 == 0.0 ? store.insert({{z, 1.0}}) : store.insert({{z, 1.0}, {z2, c2}}));
    std::vector<std::pair<Index, double>> terms = {{builder.point(z), 1.0}};
    if (c2 != 0.0) terms.emplace_back(builder.point(z2), c2);
    builder.add_sample(terms);
  }
  const BellmanKernel batch(base, std::move(builder).build());
  Vector col(12);
  for (int p = 0; p < 12; ++p) {
    store.column(ids[static_cast<size_t>(p)], ids, col.data());
    for (int t = 0; t < 12; ++t) {
      EXPECT_NEAR(col(t), batch.entry(t, p), 1e-14);
      EXPECT_NEAR(store.entry(ids[static_cast<size_t>(t)], ids[static_cast<size_t>(p)]), batch.entry(t, p), 1e-14);
    }
    EXPECT_NEAR(store.bias_coefficient(ids[static_cast<size_t>(p)]), p % 3 == 0 ? 1.0 : 0.1, 1e-15);
  }
  EXPECT_EQ(store.size(), 12u);
  store.erase(ids[0]);
  EXPECT_EQ(store.size(), 11u);
}

TEST(BellmanSampleStore, SharesPoints) {
  BellmanSampleStore store(StateActionRbf::isotropic(1, 1.0));
  const Vector a = Vector::Constant(1, 0.5), b = Vector::Constant(1, -0.5);
  store.insert({{a, 1.0}, {b, -0.9}});
  store.insert({{b, 1.0}, {a, -0.9}});
  EXPECT_EQ(store.num_points(), 2);
}

TEST(PointSampleStore, RbfOfLibsvm) {
  PointSampleStore store(0.5);
  Vector x(2), y(2);
  x << 0.0, 1.0;
  y << 2.0, 0.0;
  const svr::SampleId a = store.insert(x), b = store.insert(y);
  EXPECT_NEAR(store.entry(a, b), std::exp(-0.5 * 5.0), 1e-15);
  EXPECT_EQ(store.entry(a, a), 1.0);
}

}  // namespace
}  // namespace apibrm
