// Coverage of the intervals the theory checks print (`apibrm check coverage`): R independent
// replications of an estimator on a ground-truth case, each giving an interval at the nominal level
// for every parameter of the case; the coverage is the fraction of replications whose interval holds
// the exact value, with its Wilson score interval (Wilson 1927):
//   p̃ = (k + z²/2) / (R + z²),  half-width z √(k (R − k)/R + z²/4) / (R + z²),  z = Φ⁻¹(0.975).
// A replication that fails (the estimator has no interval, e.g. a decay fit with too few
// eigenvalues) counts as not covering and is reported in `failed`.
// Replication r draws from its own stream Rng(seed ⊕ case ⊕ n ⊕ r), so the table does not depend
// on --threads.
//   requires: reps ≥ 1, n in [c.min_n, c.max_n], nominal in (0, 1); an estimator name of
//             coverage_estimators().
//   ensures:  one row per parameter; covered + failed ≤ reps; coverage = covered/reps with its
//             Wilson interval ⊆ [0, 1]; the same rows whatever the thread count; `each` gets
//             reps × parameters draws whose covered flags sum to each row's covered.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "theory_checks/statistics.h"

namespace apibrm::theory {

// One replication's interval of one parameter (NaN bounds: no interval). An estimator whose interval
// is estimate ± t·se, widened by a bound, also gives se, the widening and the interval's kind (as its
// check prints it), so that replications.csv can set the replications' own spread against them.
struct IntervalDraw {
  IntervalDraw() = default;
  IntervalDraw(double estimate_, double low_, double high_, double se = std::numeric_limits<double>::quiet_NaN(), double widened = 0.0,
               std::string kind_ = "")
      : estimate(estimate_), low(low_), high(high_), standard_error(se), widened_by(widened), kind(std::move(kind_)) {}
  double estimate = 0.0, low = 0.0, high = 0.0;
  double standard_error = std::numeric_limits<double>::quiet_NaN();  // NaN: the interval has none
  double widened_by = 0.0;                                            // added to each end beyond t·se
  std::string kind;                                                   // e.g. jackknife, conservative; "" unstated
};

struct CoverageCase {
  std::string estimator;                // mixing, residual, concentrability, capacity, rate
  std::string name;                     // the ground-truth case, e.g. "2-state chain"
  std::vector<std::string> parameters;  // e.g. "beta(1)"
  std::vector<double> truth;            // the exact value of each parameter
  // One independent sample of size n and its intervals at `level`, one per parameter.
  std::function<std::vector<IntervalDraw>(long n, double level, Rng& rng)> replicate;
  long min_n = 100, max_n = 100000000;  // the sizes the case is defined for
  // When set, the true values at size n in place of `truth` (computed once per n, before the
  // replications): a case whose parameter depends on n, e.g. a slope over the range n/32..n.
  std::function<std::vector<double>(long n)> truth_at;
  std::string size_meaning;             // what n counts (steps of the path, points, ...)
};

struct CoverageRow {
  std::string estimator, case_name, parameter;
  long n = 0, reps = 0, covered = 0, failed = 0;
  double nominal = 0.95, truth = 0.0, coverage = 0.0, wilson_low = 0.0, wilson_high = 0.0;
  double mean_width = 0.0, mean_bias = 0.0;  // over the replications with an interval
};

// One replication's draw of one parameter, with its row's identity (replications.csv).
struct CoverageReplication {
  CoverageRow row;  // the estimator, case, parameter, n and truth it counts toward
  long replication = 0;
  IntervalDraw draw;
  bool covered = false;
};

// The estimators `check coverage` knows, in order.
std::vector<std::string> coverage_estimators();
// The intervals the cases use: the checks' own (`shipped`), or the percentile bootstrap in place of
// each bootstrap interval with an alternative (check mixing, check concentrability, the rate slope;
// the residual's and the capacity's are unchanged): the earlier intervals, to compare with
// (docs/DEVIATIONS.md T9-T11).
enum class CoverageIntervals { shipped, percentile };
CoverageIntervals parse_coverage_intervals(const std::string& s);  // ConfigError naming --intervals
// The ground-truth cases of one estimator (ConfigError naming --estimator for an unknown one).
std::vector<CoverageCase> coverage_cases(const std::string& estimator, CoverageIntervals intervals = CoverageIntervals::shipped);

// `reps` replications of `c` at size n (InputError outside [c.min_n, c.max_n]); `case_index`
// enters the streams so that two cases never share one.
// progress, when set, is called after each replication with the number done so far (one call at
// a time, from whichever thread finished it; for a progress bar). each, when set, receives every
// replication's draw of every parameter (replication-major; NaN bounds for a failed one).
// first: the replications are first .. first + reps − 1, each its own stream, so that a cell split
// into chunks of replications (coverage_study.py) draws what one run of them all would.
std::vector<CoverageRow> measure_coverage(const CoverageCase& c, int case_index, long n, long reps, std::uint64_t seed,
                                          double nominal = 0.95, const std::function<void(long done)>& progress = {},
                                          std::vector<CoverageReplication>* each = nullptr, long first = 0);

// The rows of a set of replications' draws (`check coverage --merge-replications`: the chunks of a
// cell), one per (estimator, case, parameter, n) in their first appearance's order, each counted
// over its draws in ascending replication order: the rows measure_coverage gives for the same
// replications, to the last bit. Each draw's row gives the identity and the truth.
//   requires: no (estimator, case, parameter, n, replication) twice, one truth per row (InputError).
std::vector<CoverageRow> coverage_rows(std::vector<CoverageReplication> draws, double nominal = 0.95);


}  // namespace apibrm::theory
