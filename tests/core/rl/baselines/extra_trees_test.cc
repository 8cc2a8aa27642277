// core/rl/baselines/extra_trees.h with known answers: a node of fewer than n_min samples is a leaf
// (so n_min > n gives the mean), fully grown trees interpolate distinct inputs exactly, a smooth
// function is recovered, the same seed gives the same ensemble on 1 and 2 threads, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rl/baselines/extra_trees.h"

namespace apibrm {
namespace {

struct Data {
  Matrix X;
  Vector y;
};

Data sine(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 2 * M_PI);
  Data d{Matrix(n, 2), Vector(n)};
  for (int i = 0; i < n; ++i) {
    d.X(i, 0) = u(rng);
    d.X(i, 1) = u(rng);  // an input the output ignores
    d.y(i) = std::sin(d.X(i, 0));
  }
  return d;
}

TEST(ExtraTrees, NodesBelowNMinAreLeaves) {
  const Data d = sine(50, 1);
  ExtraTreesSettings s;
  s.n_min = 51;
  const ExtraTrees e = ExtraTrees::fit(d.X, d.y, s, 3);
  EXPECT_EQ(e.num_nodes(), s.trees);
  EXPECT_NEAR(e.predict(d.X.row(0).transpose()), d.y.mean(), 1e-12);
}

TEST(ExtraTrees, FullyGrownTreesInterpolateDistinctInputs) {
  const Data d = sine(300, 2);
  const ExtraTrees e = ExtraTrees::fit(d.X, d.y, {}, 5);
  for (Index i = 0; i < d.X.rows(); ++i) ASSERT_NEAR(e.predict(d.X.row(i).transpose()), d.y(i), 1e-12) << i;
}

TEST(ExtraTrees, RecoversASmoothFunction) {
  const Data train = sine(2000, 3), test = sine(500, 4);
  const ExtraTrees e = ExtraTrees::fit(train.X, train.y, {}, 7);
  double sq = 0;
  for (Index i = 0; i < test.X.rows(); ++i) sq += std::pow(e.predict(test.X.row(i).transpose()) - test.y(i), 2);
  EXPECT_LT(std::sqrt(sq / static_cast<double>(test.X.rows())), 0.1);
}

TEST(ExtraTrees, SameSeedSameEnsembleForEveryThreadCount) {
  const Data d = sine(400, 5);
  set_threads(1);
  const ExtraTrees a = ExtraTrees::fit(d.X, d.y, {}, 11);
  set_threads(2);
  const ExtraTrees b = ExtraTrees::fit(d.X, d.y, {}, 11);
  set_threads(0);
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  for (size_t i = 0; i < a.nodes().size(); ++i) {
    ASSERT_EQ(a.nodes()[i].input, b.nodes()[i].input);
    ASSERT_EQ(a.nodes()[i].cut, b.nodes()[i].cut);
    ASSERT_EQ(a.nodes()[i].value, b.nodes()[i].value);
  }
  const ExtraTrees c = ExtraTrees::fit(d.X, d.y, {}, 12);
  EXPECT_FALSE(a.num_nodes() == c.num_nodes() && a.nodes()[0].cut == c.nodes()[0].cut);  // another seed, other trees
}

TEST(ExtraTrees, BadInputIsRefused) {
  const Data d = sine(10, 6);
  EXPECT_THROW(ExtraTrees::fit(Matrix(0, 2), Vector(0), {}, 1), InputError);
  EXPECT_THROW(ExtraTrees::fit(d.X, d.y.head(5), {}, 1), InputError);
  Matrix bad = d.X;
  bad(3, 1) = std::nan("");
  EXPECT_THROW(ExtraTrees::fit(bad, d.y, {}, 1), InputError);
  ExtraTreesSettings s;
  s.k = 3;
  EXPECT_THROW(ExtraTrees::fit(d.X, d.y, s, 1), ConfigError);
  s.k = 0;
  s.n_min = 1;
  EXPECT_THROW(ExtraTrees::fit(d.X, d.y, s, 1), ConfigError);
  EXPECT_THROW(ExtraTrees::fit(d.X, d.y, {}, 1).predict(Vector::Zero(3)), InputError);
}

}  // namespace
}  // namespace apibrm
