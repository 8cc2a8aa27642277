// PointSet (core/kernels/point_set.h): the same point twice is one point, distinct points keep
// their order of arrival, storage grows past its first capacity, a wrong dimension is refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/kernels/point_set.h"

namespace apibrm {
namespace {

TEST(PointSet, DeduplicatesAndKeepsOrder) {
  PointSet s(2);
  Vector a(2), b(2);
  a << 1.0, 2.0;
  b << 1.0, 2.5;
  EXPECT_EQ(s.index(a), 0);
  EXPECT_EQ(s.index(b), 1);
  EXPECT_EQ(s.index(a), 0);
  EXPECT_EQ(s.size(), 2);
  EXPECT_TRUE(s.storage().row(1).transpose().isApprox(b));
  EXPECT_THROW(s.index(Vector::Zero(3)), std::invalid_argument);
}

TEST(PointSet, GrowsPastItsFirstCapacity) {
  PointSet s(1);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(s.index(Vector::Constant(1, i)), i);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(s.index(Vector::Constant(1, i)), i);
  EXPECT_EQ(s.size(), 500);
  EXPECT_EQ(s.storage()(437, 0), 437.0);
}

}  // namespace
}  // namespace apibrm
