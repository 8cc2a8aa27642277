// The claims ledger (theory_checks/claims/): one row per table entry with distinct names, every
// verdict one of the four, thesis lines on every row, the sparsity rows not checkable without
// recorded studies and judged from a planted study.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "theory_checks/claims/ledger.h"

namespace apibrm::theory {
namespace {

TEST(Claims, TableAndVerdicts) {
  std::set<std::string> names;
  for (const ClaimRow& r : claim_rows()) EXPECT_TRUE(names.insert(r.name).second) << r.name;
  EXPECT_EQ(claim_rows().size(), 14u);
  const LedgerContext context(Config::defaults(), "/nonexistent");
  const std::vector<Claim> claims = run_ledger(context);
  ASSERT_EQ(claims.size(), 14u);
  const std::set<std::string> verdicts = {"holds", "fails", "not checkable", "holds for |S| only"};
  for (const Claim& c : claims) {
    EXPECT_TRUE(verdicts.count(c.verdict)) << c.id << ": " << c.verdict;
    EXPECT_FALSE(c.where.empty()) << c.id;
    EXPECT_FALSE(c.numbers.empty()) << c.id;
  }
  EXPECT_EQ(claims[0].id, "Thm 2.1");
  EXPECT_EQ(claims[0].verdict, "holds");
  EXPECT_EQ(claims[3].verdict, "fails");  // eq. 3.39 (DEVIATIONS T6)
  for (size_t i = 9; i < 14; ++i) EXPECT_EQ(claims[i].verdict, "not checkable") << claims[i].statement;
  EXPECT_NE(ledger_markdown(claims, "/nonexistent", "x").find("| Thm 2.1 |"), std::string::npos);
  const std::string csv = ledger_csv(claims);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 15);
}

TEST(Claims, SparsityFromAPlantedStudy) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("claims_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "inverted_pendulum_online.seeds.csv")
      << "seed,support_fraction_last,margin_fraction_last\n1,0.03,0.01\n2,0.05,0.02\n";
  std::ofstream(dir / "car_on_hill_online.seeds.csv") << "seed,support_fraction_last,margin_fraction_last\n1,0.4,0.04\n";
  const LedgerContext context(Config::defaults(), dir.string());
  EXPECT_EQ(claim_sparsity_pendulum(context).verdict, "holds");       // mean 4 % < 5 %
  EXPECT_EQ(claim_sparsity_car(context).verdict, "holds for |S| only");  // 40 % > 10 % > 4 %
  EXPECT_EQ(claim_sparsity_cart_pole(context).verdict, "not checkable");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace apibrm::theory
