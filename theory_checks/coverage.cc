#include "theory_checks/coverage.h"

#include <mutex>

#include <cmath>
#include <random>

#include <boost/math/distributions/normal.hpp>

#include "core/names.h"
#include "core/error.h"
#include "core/parallel.h"
#include "theory_checks/coverage_cases.h"

namespace apibrm::theory {

std::vector<std::string> coverage_estimators() { return {"mixing", "residual", "concentrability", "capacity", "rate"}; }

namespace {
constexpr NameTable<CoverageIntervals, 2> kCoverageIntervals{{{CoverageIntervals::shipped, "shipped"}, {CoverageIntervals::percentile, "percentile"}}};
}  // namespace

CoverageIntervals parse_coverage_intervals(const std::string& s) { return parse_name(kCoverageIntervals, s, "--intervals"); }

std::vector<CoverageCase> coverage_cases(const std::string& estimator, CoverageIntervals intervals) {
  const bool percentile = intervals == CoverageIntervals::percentile;
  if (estimator == "mixing") return mixing_coverage_cases(percentile);
  if (estimator == "residual") return residual_coverage_cases();
  if (estimator == "concentrability") return concentrability_coverage_cases(percentile);
  if (estimator == "capacity") return capacity_coverage_cases();
  if (estimator == "rate") return rate_coverage_cases(percentile);
  throw ConfigError("--estimator " + estimator + ": unknown (mixing, residual, concentrability, capacity or rate)");
}


namespace {

// Replication r's stream: a seed sequence of (seed, case, n, r), independent of the thread count.
Rng replication_stream(std::uint64_t seed, int case_index, long n, long r) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(case_index),
                    static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n >> 32), static_cast<std::uint32_t>(r)};
  return Rng(seq);
}

bool has_interval(const IntervalDraw& d) { return std::isfinite(d.low) && std::isfinite(d.high); }

}  // namespace

std::vector<CoverageRow> measure_coverage(const CoverageCase& c, int case_index, long n, long reps, std::uint64_t seed, double nominal,
                                          const std::function<void(long done)>& progress, std::vector<CoverageReplication>* each) {
  require_option(reps >= 1, "reps", static_cast<double>(reps), ">= 1");
  if (n < c.min_n || n > c.max_n)
    throw InputError("--n " + std::to_string(n) + ": the case '" + c.name + "' of " + c.estimator + " is defined for n in [" +
                     std::to_string(c.min_n) + ", " + std::to_string(c.max_n) + "]");
  const size_t P = c.parameters.size();
  const std::vector<double> truth = c.truth_at ? c.truth_at(n) : c.truth;
  if (truth.size() != P) throw std::logic_error("coverage: the case " + c.name + " has the wrong number of true values");
  std::vector<std::vector<IntervalDraw>> draws(static_cast<size_t>(reps));
  std::mutex reporting;
  long done = 0;
  parallel_for(reps, [&](long r) {
    Rng rng = replication_stream(seed, case_index, n, r);
    draws[static_cast<size_t>(r)] = c.replicate(n, nominal, rng);
    if (draws[static_cast<size_t>(r)].size() != P) throw std::logic_error("coverage: a replication of " + c.name + " returned the wrong count");
    if (progress) {
      const std::lock_guard<std::mutex> lock(reporting);
      progress(++done);
    }
  });
  std::vector<CoverageRow> rows(P);
  for (size_t p = 0; p < P; ++p) {
    CoverageRow& row = rows[p];
    row = {c.estimator, c.name, c.parameters[p], n, reps, 0, 0, nominal, truth[p]};
    double width = 0, bias = 0;
    for (const std::vector<IntervalDraw>& d : draws) {
      const IntervalDraw& x = d[p];
      if (!has_interval(x)) {
        ++row.failed;
        continue;
      }
      if (x.low <= truth[p] && truth[p] <= x.high) ++row.covered;
      width += x.high - x.low;
      bias += x.estimate - truth[p];
    }
    const long ok = reps - row.failed;
    row.coverage = static_cast<double>(row.covered) / static_cast<double>(reps);
    const auto w = wilson_interval(row.covered, reps);
    row.wilson_low = w[0];
    row.wilson_high = w[1];
    row.mean_width = ok > 0 ? width / static_cast<double>(ok) : std::nan("");
    row.mean_bias = ok > 0 ? bias / static_cast<double>(ok) : std::nan("");
  }
  if (each)
    for (long r = 0; r < reps; ++r)
      for (size_t p = 0; p < P; ++p) {
        const IntervalDraw& x = draws[static_cast<size_t>(r)][p];
        each->push_back({rows[p], r, x, has_interval(x) && x.low <= truth[p] && truth[p] <= x.high});
      }
  return rows;
}

}  // namespace apibrm::theory
