// The sample stores (core/kernels/sample_stores.h) against the batch representation: a
// BellmanSampleStore serves the same K̃ entries and columns as BellmanKernel on the same samples,
// its c_t is the sum of the coefficients, and erased samples are gone; its combine, block and
// point_values (the fast exponential, every core) equal the column-by-column products to 1e-13 and do
// not depend on the thread count; PointSampleStore is the RBF exp(−γ‖x − x′‖²).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/kernels/bellman_kernel.h"
#include "core/kernels/sample_stores.h"
#include "core/parallel.h"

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

TEST(BellmanSampleStore, CombineBlockAndPointValuesAreTheColumnProducts) {
  const StateActionRbf base = StateActionRbf::isotropic(3, 1.5);
  Rng rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  BellmanSampleStore store(base);
  std::vector<svr::SampleId> ids;
  for (int t = 0; t < 300; ++t) {
    Vector z(3), z2(3);
    z << u(rng), u(rng), 1 + t % 3;
    z2 << u(rng), u(rng), 1 + (t / 3) % 3;
    ids.push_back(t % 7 == 0 ? store.insert({{z, 1.0}}) : store.insert({{z, 1.0}, {z2, -0.95}}));
  }
  const std::vector<svr::SampleId> cs(ids.begin() + 10, ids.begin() + 150);
  Vector w(static_cast<Index>(cs.size()));
  for (Index j = 0; j < w.size(); ++j) w(j) = u(rng);
  Vector fast(300), slow(300);
  store.combine(cs, w, ids, fast.data());
  store.svr::SampleKernel::combine(cs, w, ids, slow.data());
  EXPECT_LT((fast - slow).cwiseAbs().maxCoeff(), 1e-13 * slow.cwiseAbs().maxCoeff());
  Matrix bfast(300, static_cast<Index>(cs.size())), bslow(300, static_cast<Index>(cs.size()));
  store.block(ids, cs, bfast.data());
  store.svr::SampleKernel::block(ids, cs, bslow.data());
  EXPECT_LT((bfast - bslow).cwiseAbs().maxCoeff(), 1e-13);
  // Q̂ at the points (eq. 3.70) from the weights of the same combination.
  const Vector alpha = store.point_weights(cs, w);
  const Vector at_points = store.point_values(alpha);
  for (Index v = 0; v < store.num_points(); v += 17) {
    double s = 0.0;
    for (Index q = 0; q < store.num_points(); ++q) s += alpha(q) * base(store.points().row(v).transpose(), store.points().row(q).transpose());
    EXPECT_NEAR(at_points(v), s, 1e-12);
  }
  set_threads(1);
  Vector one(300);
  store.combine(cs, w, ids, one.data());
  set_threads(0);
  EXPECT_EQ(one, fast);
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
