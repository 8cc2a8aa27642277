// The estimates and intervals every table and verdict shares, each formula written once: the sweep
// tables, the comparisons, the claims ledger and the coverage study import them from here.
//   quantile          the empirical quantile of every bootstrap interval (Hyndman & Fan type 7);
//   t975              Student's two-sided 95 % quantile t_{0.975, df};
//   clopper_pearson   the exact binomial 95 % interval of k successes in n trials;
//   wilson_interval   the Wilson score interval of k successes in n trials (Wilson 1927);
//   estimate_of       a mean over seeds with its 95 % interval: Student t for a measured quantity,
//                     Clopper-Pearson for a 0/1 outcome per seed.
// The Python scripts read the same t quantiles from paper_figures/figlib/stats.py, which a test
// keeps equal to t975.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace apibrm::theory {

// requires: q in [0, 1]. The values sorted, NaN dropped, and linear interpolation between the
// order statistics at position q (n − 1) (NumPy's default). NaN when no value is left.
double quantile(std::vector<double> v, double q);

// t_{0.975, df} for df = 1..30 (three decimals, the printed tables'); 1.960 above 30 and below 1.
double t975(int df);

// requires: 0 <= k <= n, n >= 1. [low, high] within [0, 1].
std::pair<double, double> clopper_pearson(int k, int n);

// requires: 0 <= k <= n, level in (0, 1). [low, high] within [0, 1]; NaN both when n <= 0.
std::array<double, 2> wilson_interval(long k, long n, double level = 0.95);

struct Estimate {
  int seeds = 0;  // 0: no data
  double mean = 0.0, low = 0.0, high = 0.0;
  bool binary = false;       // a 0/1 outcome per seed: Clopper-Pearson
  std::string text() const;  // "0.31 ± 0.19 (n = 10)" or "3/10 [0.067, 0.65]"
};

// The mean of v with its 95 % interval: Student t (zero width with one value, or when the values
// are equal up to rounding), or Clopper-Pearson when binary (v holds 0/1 outcomes; a value that is
// neither counts as 0).
// ensures: seeds = v.size(); low ≤ mean ≤ high; binary: [low, high] ⊆ [0, 1].
Estimate estimate_of(const std::vector<double>& v, bool binary = false);

}  // namespace apibrm::theory
