// core/text.h: CSV numbers with 12 significant digits, NaN as an empty cell, comma lists.
#include <gtest/gtest.h>

#include <cmath>

#include "core/text.h"

namespace apibrm {
namespace {

TEST(Text, Numbers) {
  EXPECT_EQ(fmt(0.1), "0.1");
  EXPECT_EQ(fmt(1.0 / 3.0), "0.333333333333");
  EXPECT_EQ(fmt(-2.5e-12), "-2.5e-12");
  EXPECT_EQ(csv_number(std::nan("")), "");
  EXPECT_EQ(csv_number(3.0), "3");
}

TEST(Text, Split) {
  EXPECT_EQ(split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(split("a,", ','), (std::vector<std::string>{"a", ""}));
  EXPECT_TRUE(split("", ',').empty());
  EXPECT_EQ(split("-1:1", ':'), (std::vector<std::string>{"-1", "1"}));
}

}  // namespace
}  // namespace apibrm
