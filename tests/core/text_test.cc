// core/text.h: CSV numbers with 12 significant digits, printed ones with 5, NaN as an empty cell, comma lists.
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

TEST(Text, PrintedNumbersHaveFiveDigits) {
  EXPECT_EQ(fmt_printed(0.748576003484), "0.74858");
  EXPECT_EQ(fmt_printed(-0.0927347304373), "-0.092735");
  EXPECT_EQ(fmt_printed(3.0), "3");
  EXPECT_EQ(fmt_printed(std::nan("")), "nan");
  EXPECT_EQ(fmt_printed(-INFINITY), "-inf");
}

TEST(Text, Split) {
  EXPECT_EQ(split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(split("a,", ','), (std::vector<std::string>{"a", ""}));
  EXPECT_TRUE(split("", ',').empty());
  EXPECT_EQ(split("-1:1", ':'), (std::vector<std::string>{"-1", "1"}));
}

}  // namespace
}  // namespace apibrm
