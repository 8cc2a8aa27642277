// The fast coverage check: 200 replications at n = 10⁴ of the cheapest ground-truth case
// of every estimator whose interval is documented to cover (README "Coverage of the intervals"); a
// coverage below 0.90 fails. Fixed seeds, so the numbers are the same on every machine. The
// capacity window fit's interval is documented not to cover (its window bias exceeds its width):
// the test pins that, so a change that fixes it also updates the README.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "theory_checks/coverage.h"

namespace apibrm::theory {
namespace {

void expect_covers(const std::string& estimator, const std::string& name, long n) {
  const std::vector<CoverageCase> cases = coverage_cases(estimator);
  for (size_t k = 0; k < cases.size(); ++k) {
    if (cases[k].name != name) continue;
    for (const CoverageRow& r : measure_coverage(cases[k], static_cast<int>(k), n, 200, 1))
      EXPECT_GE(r.coverage, 0.90) << estimator << " " << name << " " << r.parameter << ": " << r.covered << " of 200";
    return;
  }
  FAIL() << "no case " << name << " of " << estimator;
}

// The first row of the capacity case of that name at n, reps replications, seed 1.
CoverageRow capacity_row(const std::string& name, long n, long reps) {
  const std::vector<CoverageCase> cases = coverage_cases("capacity");
  const auto k = std::find_if(cases.begin(), cases.end(), [&](const CoverageCase& c) { return c.name == name; });
  if (k == cases.end()) throw std::logic_error("no capacity case " + name);
  return measure_coverage(*k, static_cast<int>(k - cases.begin()), n, reps, 1)[0];
}

TEST(CoverageFast, MixingOnFiniteChains) {
  expect_covers("mixing", "2-state chain", 10000);
  expect_covers("mixing", "3-state chain", 10000);
}

TEST(CoverageFast, BellmanResidual) { expect_covers("residual", "chain walk Q1", 10000); }

TEST(CoverageFast, Concentrability) { expect_covers("concentrability", "chain walk optimal pi", 10000); }

TEST(CoverageFast, RateSlope) { expect_covers("rate", "mean of n normals", 10000); }

// The effective dimension's jackknife interval is near nominal but not yet at it (DEVIATIONS T21: 179 of
// 200 on this seed, 0.930 on seed 3), so check capacity labels it a spread: pinned in [0.85, 0.99].
TEST(CoverageFast, CapacityEffectiveDimensionIsNearNominal) {
  const CoverageRow r = capacity_row("Gaussian kernel on normal inputs", 10000, 200);
  EXPECT_GE(r.coverage, 0.85);
  EXPECT_LE(r.coverage, 0.99);
  EXPECT_LT(std::abs(r.mean_bias), 0.25 * r.mean_width);  // the jackknife removes the bias; the width is what is short
}

TEST(CoverageFast, CapacityWindowIsDocumentedNotToCover) {
  const CoverageRow r = capacity_row("Fourier kernel b = 2 (window)", 400, 20);
  EXPECT_LT(r.coverage, 0.5);
  EXPECT_GT(-r.mean_bias, r.mean_width);  // the bias, not the width, decides
}

// The progress callback of measure_coverage (check coverage's bar) sees every replication once, one
// call at a time, and leaves the measurement as it is.
TEST(CoverageFast, ProgressSeesEveryReplication) {
  const CoverageCase c = coverage_cases("rate")[0];
  std::vector<long> seen;
  const CoverageRow with = measure_coverage(c, 0, 1000, 30, 1, 0.95, [&](long done) { seen.push_back(done); })[0];
  const CoverageRow without = measure_coverage(c, 0, 1000, 30, 1)[0];
  ASSERT_EQ(seen.size(), 30u);
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], static_cast<long>(i + 1));
  EXPECT_EQ(with.covered, without.covered);
  EXPECT_EQ(with.mean_width, without.mean_width);
}

}  // namespace
}  // namespace apibrm::theory
