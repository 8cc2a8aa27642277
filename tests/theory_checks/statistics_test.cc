// theory_checks/statistics: each formula on known values, and the one Python copy of the t
// quantiles (paper_figures/figlib/stats.py) equal to t975.
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "theory_checks/statistics.h"

namespace apibrm::theory {
namespace {

TEST(Statistics, QuantileIsNumpysLinearRuleWithoutNaN) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2, std::nan("")}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.9), 7.0);
  EXPECT_TRUE(std::isnan(quantile({std::nan("")}, 0.5)));
}

TEST(Statistics, StudentTQuantilesOfThePrintedTables) {
  EXPECT_DOUBLE_EQ(t975(1), 12.706);
  EXPECT_DOUBLE_EQ(t975(9), 2.262);
  EXPECT_DOUBLE_EQ(t975(30), 2.042);
  EXPECT_DOUBLE_EQ(t975(31), 1.960);
}

TEST(Statistics, ThePythonCopyOfTheTQuantilesIsThisOne) {
  std::ifstream in(std::string(APIBRM_SOURCE_DIR) + "/paper_figures/figlib/stats.py");
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  ASSERT_TRUE(std::regex_search(s, m, std::regex(R"(T975 = \[([^\]]*)\])")));
  std::stringstream list(m[1].str());
  std::string item;
  int df = 0;
  while (std::getline(list, item, ',')) EXPECT_DOUBLE_EQ(std::stod(item), t975(++df)) << "df " << df;
  EXPECT_EQ(df, 30);
}

TEST(Statistics, ClopperPearsonAndWilsonOnKnownCounts) {
  const auto [lo, hi] = clopper_pearson(3, 10);
  EXPECT_NEAR(lo, 0.0667, 1e-4);
  EXPECT_NEAR(hi, 0.6525, 1e-4);
  EXPECT_EQ(clopper_pearson(0, 10).first, 0.0);
  EXPECT_EQ(clopper_pearson(10, 10).second, 1.0);
  const auto w = wilson_interval(5, 10);
  EXPECT_NEAR(w[0], 0.2366, 1e-4);
  EXPECT_NEAR(w[1], 0.7634, 1e-4);
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0)[0]));
}

TEST(Statistics, EstimateOfSeeds) {
  const Estimate e = estimate_of({0.7, 0.9});
  EXPECT_DOUBLE_EQ(e.mean, 0.8);
  EXPECT_NEAR(e.high - e.mean, 12.706 * 0.1, 1e-12);
  EXPECT_EQ(estimate_of({0.5, 0.5, 0.5}).high, 0.5);  // equal seeds: no width from rounding
  const Estimate b = estimate_of({1, 0, 1, 1}, true);
  EXPECT_TRUE(b.binary);
  EXPECT_EQ(b.text().substr(0, 4), "3/4 ");
  EXPECT_EQ(estimate_of({}).text(), "not run");
}

}  // namespace
}  // namespace apibrm::theory
