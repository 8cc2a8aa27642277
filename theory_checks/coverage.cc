#include "theory_checks/coverage.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <tuple>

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
                                          const std::function<void(long done)>& progress, std::vector<CoverageReplication>* each, long first) {
  require_option(reps >= 1, "reps", static_cast<double>(reps), ">= 1");
  require_option(first >= 0, "first_replication", static_cast<double>(first), ">= 0");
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
    Rng rng = replication_stream(seed, case_index, n, first + r);
    draws[static_cast<size_t>(r)] = c.replicate(n, nominal, rng);
    if (draws[static_cast<size_t>(r)].size() != P) throw std::logic_error("coverage: a replication of " + c.name + " returned the wrong count");
    if (progress) {
      const std::lock_guard<std::mutex> lock(reporting);
      progress(++done);
    }
  });
  std::vector<CoverageReplication> all;
  for (long r = 0; r < reps; ++r)
    for (size_t p = 0; p < P; ++p) {
      CoverageRow id{c.estimator, c.name, c.parameters[p], n, 0, 0, 0, nominal, truth[p]};
      all.push_back({id, first + r, draws[static_cast<size_t>(r)][p], false});
    }
  const std::vector<CoverageRow> rows = coverage_rows(all, nominal);
  if (each)
    for (CoverageReplication& d : all) {
      d.row = rows[static_cast<size_t>(&d - all.data()) % P];
      d.covered = has_interval(d.draw) && d.draw.low <= d.row.truth && d.row.truth <= d.draw.high;
      each->push_back(d);
    }
  return rows;
}

namespace {

using RowKey = std::tuple<std::string, std::string, std::string, long>;

RowKey key_of(const CoverageRow& r) { return {r.estimator, r.case_name, r.parameter, r.n}; }

// One row's counts over its draws, in the order given.
CoverageRow counted(CoverageRow row, const std::vector<const CoverageReplication*>& draws, double nominal) {
  row.reps = static_cast<long>(draws.size());
  row.covered = row.failed = 0;
  row.nominal = nominal;
  double width = 0, bias = 0;
  for (const CoverageReplication* d : draws) {
    const IntervalDraw& x = d->draw;
    if (!has_interval(x)) {
      ++row.failed;
      continue;
    }
    if (x.low <= row.truth && row.truth <= x.high) ++row.covered;
    width += x.high - x.low;
    bias += x.estimate - row.truth;
  }
  const long ok = row.reps - row.failed;
  row.coverage = static_cast<double>(row.covered) / static_cast<double>(row.reps);
  const auto w = wilson_interval(row.covered, row.reps);
  row.wilson_low = w[0];
  row.wilson_high = w[1];
  row.mean_width = ok > 0 ? width / static_cast<double>(ok) : std::nan("");
  row.mean_bias = ok > 0 ? bias / static_cast<double>(ok) : std::nan("");
  return row;
}

}  // namespace

std::vector<CoverageRow> coverage_rows(std::vector<CoverageReplication> draws, double nominal) {
  std::stable_sort(draws.begin(), draws.end(), [](const CoverageReplication& a, const CoverageReplication& b) { return a.replication < b.replication; });
  std::vector<RowKey> order;
  std::map<RowKey, std::vector<const CoverageReplication*>> groups;
  for (const CoverageReplication& d : draws) {
    const RowKey k = key_of(d.row);
    auto& g = groups[k];
    if (g.empty()) order.push_back(k);
    const std::string what = d.row.estimator + " '" + d.row.case_name + "' " + d.row.parameter + " at n = " + std::to_string(d.row.n);
    if (!g.empty() && g.back()->replication == d.replication)
      throw InputError("replications: replication " + std::to_string(d.replication) + " of " + what + " appears twice");
    if (!g.empty() && g.front()->row.truth != d.row.truth) throw InputError("replications: " + what + " has two different true values");
    g.push_back(&d);
  }
  std::vector<CoverageRow> rows;
  for (const RowKey& k : order) rows.push_back(counted(groups[k].front()->row, groups[k], nominal));
  return rows;
}

}  // namespace apibrm::theory
