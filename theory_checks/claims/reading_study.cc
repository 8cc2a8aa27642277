#include "theory_checks/claims/reading_study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include <boost/math/distributions/beta.hpp>

#include "core/error.h"
#include "theory_checks/claims/recorded.h"

namespace apibrm::theory {

namespace {

// Two-sided 95 % quantiles t_{0.975, df} of Student's t, df = 1..30 (as continuous_seeds.py).
double t975(int df) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return df >= 1 && df <= 30 ? t[df - 1] : 1.960;
}

std::filesystem::path study_file(const std::string& recorded, const std::string& reading, const std::string& config) {
  return std::filesystem::path(recorded) / "readings" / reading / (config + ".seeds.csv");
}

}  // namespace

namespace {
// The exact binomial 95 % interval of k successes in n trials.
std::pair<double, double> clopper_pearson(int k, int n) {
  using boost::math::beta_distribution;
  const double lo = k == 0 ? 0.0 : boost::math::quantile(beta_distribution<>(k, n - k + 1), 0.025);
  const double hi = k == n ? 1.0 : boost::math::quantile(beta_distribution<>(k + 1, n - k), 0.975);
  return {lo, hi};
}
}  // namespace

std::string Estimate::text() const {
  if (seeds == 0) return "not run";
  if (binary)
    return std::to_string(static_cast<int>(std::lround(mean * seeds))) + "/" + std::to_string(seeds) + " [" + num(low, 2) + ", " +
           num(high, 2) + "]";
  return num(mean, 3) + " ± " + num(high - mean, 2) + " (n = " + std::to_string(seeds) + ")";
}

std::vector<std::string> study_readings(const std::string& recorded) {
  std::vector<std::string> out;
  for (const auto& row : read_table(std::filesystem::path(recorded) / "readings" / "readings.csv")) out.push_back(row.at("reading"));
  return out;
}

std::vector<std::pair<std::string, std::string>> study_reading_switches(const std::string& recorded) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& row : read_table(std::filesystem::path(recorded) / "readings" / "readings.csv")) {
    const auto configs = row.find("configs");
    if (configs != row.end() && !configs->second.empty()) continue;  // run on some configs only
    out.emplace_back(row.at("reading"), row.count("switches") ? row.at("switches") : "");
  }
  return out;
}

Estimate recorded_estimate(const std::string& recorded, const std::string& reading, const std::string& config,
                           const std::string& statistic, bool binary) {
  std::vector<double> v;
  for (const auto& row : read_table(study_file(recorded, reading, config))) {
    const auto it = row.find(statistic);
    if (it != row.end() && !it->second.empty()) v.push_back(std::stod(it->second));
  }
  if (binary)
    for (double x : v)
      if (x != 0.0 && x != 1.0)
        throw InputError(study_file(recorded, reading, config).string() + ": " + statistic + " = " + num(x) + " is not 0 or 1");
  return estimate_of(v, binary);
}

Estimate estimate_of(const std::vector<double>& v, bool binary) {
  Estimate e;
  e.seeds = static_cast<int>(v.size());
  if (v.empty()) return e;
  int ones = 0;
  e.binary = binary;
  for (double x : v) {
    e.mean += x / static_cast<double>(v.size());
    ones += x == 1.0;
  }
  if (e.binary) {
    std::tie(e.low, e.high) = clopper_pearson(ones, e.seeds);
    return e;
  }
  double half = 0.0;
  if (v.size() >= 2) {
    double ss = 0;
    for (double x : v) ss += (x - e.mean) * (x - e.mean);
    half = t975(e.seeds - 1) * std::sqrt(ss / (e.seeds - 1) / e.seeds);
    if (half < 1e-12 * std::max(1.0, std::abs(e.mean))) half = 0.0;  // equal seeds: rounding only
  }
  e.low = e.mean - half;
  e.high = e.mean + half;
  return e;
}

std::string threshold_verdict(const Estimate& e, double threshold, bool at_least) {
  if (e.seeds == 0) return "not run";
  const double lo = e.low, hi = e.high;
  if (at_least) return lo >= threshold ? "holds" : hi < threshold ? "fails" : "undecided";
  return hi < threshold ? "holds" : lo >= threshold ? "fails" : "undecided";
}

void judge_by_reading(Claim& claim, const std::string& recorded,
                      const std::function<ReadingVerdict(const std::string& reading)>& verdict) {
  const std::vector<std::string> readings = study_readings(recorded);
  if (readings.empty()) {
    claim.verdict = "not checkable";
    claim.numbers = "no recorded readings matrix at " + recorded + "/readings (experiments/scripts/readings_study.py)";
    return;
  }
  for (const std::string& r : readings) claim.by_reading.push_back(verdict(r));
  const ReadingVerdict& d = claim.by_reading.front();  // the defaults come first
  claim.verdict = d.verdict;
  std::string differ;
  size_t others_run = 0;
  for (const ReadingVerdict& r : claim.by_reading) {
    if (&r == &d || r.verdict == "not run") continue;
    ++others_run;
    if (r.verdict != d.verdict) differ += (differ.empty() ? "" : ", ") + r.reading + " " + r.verdict;
  }
  const std::string others = others_run == 0 ? "no other reading was run"
                             : differ.empty() ? "no other reading changes the verdict"
                                              : "other verdicts: " + differ;
  claim.numbers = d.reading + ": " + d.numbers + "; reference controller: " + claim.reference + "; " + others;
}

void judge_at_reading(Claim& claim, const std::string& reading, const std::string& what) {
  for (const ReadingVerdict& r : claim.by_reading) {
    if (r.reading != reading || r.verdict == "not run") continue;
    claim.verdict = r.verdict;
    claim.numbers = "judged " + what + " (" + r.reading + "): " + r.numbers + "; " + claim.numbers;
    return;
  }
}

}  // namespace apibrm::theory
