#include "claims/reading_study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "core/error.h"
#include "claims/recorded.h"

namespace apibrm::theory {

namespace {

std::filesystem::path study_file(const std::string& recorded, const std::string& reading, const std::string& config) {
  return std::filesystem::path(recorded) / "readings" / reading / (config + ".seeds.csv");
}

}  // namespace



std::vector<std::string> study_readings(const std::string& recorded) {
  std::vector<std::string> out;
  for (const auto& row : read_table(std::filesystem::path(recorded) / "readings" / "readings.csv")) out.push_back(row.at(ledger_docs().reading.name));
  return out;
}

std::vector<std::pair<std::string, std::string>> study_reading_switches(const std::string& recorded) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& row : read_table(std::filesystem::path(recorded) / "readings" / "readings.csv")) {
    const auto configs = row.find("configs");
    if (configs != row.end() && !configs->second.empty()) continue;  // run on some configs only
    out.emplace_back(row.at(ledger_docs().reading.name), row.count("switches") ? row.at("switches") : "");
  }
  return out;
}

Estimate recorded_estimate(const std::string& recorded, const std::string& reading, const std::string& config,
                           const std::string& statistic, bool binary) {
  return estimate_of(recorded_values(recorded, reading, config, statistic, binary), binary);
}

std::vector<double> recorded_values(const std::string& recorded, const std::string& reading, const std::string& config,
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
  return v;
}

std::optional<SequentialPlan> recorded_plan(const std::string& recorded, const std::string& reading, const std::string& config) {
  return recorded_plan_file(std::filesystem::path(recorded) / "readings" / reading / (config + ".sequential.json"), "looks",
                            LookCorrection::betting);
}

Verdict threshold_verdict(const Estimate& e, double threshold, bool at_least) {
  if (e.seeds == 0) return Verdict::not_run;
  const double lo = e.low, hi = e.high;
  if (at_least) return lo >= threshold ? Verdict::holds : hi < threshold ? Verdict::fails : Verdict::undecided;
  return hi < threshold ? Verdict::holds : lo >= threshold ? Verdict::fails : Verdict::undecided;
}

void judge_by_reading(Claim& claim, const std::string& recorded,
                      const std::function<ReadingVerdict(const std::string& reading)>& verdict) {
  const std::vector<std::string> readings = study_readings(recorded);
  if (readings.empty()) {
    claim.verdict = Verdict::not_checkable;
    claim.numbers = "no recorded readings matrix at " + recorded + "/readings (experiments/scripts/readings_study.py)";
    return;
  }
  for (const std::string& r : readings) claim.by_reading.push_back(verdict(r));
  const ReadingVerdict& d = claim.by_reading.front();  // the defaults come first
  claim.verdict = d.verdict;
  std::string differ;
  size_t others_run = 0;
  for (const ReadingVerdict& r : claim.by_reading) {
    if (&r == &d || r.verdict == Verdict::not_run) continue;
    ++others_run;
    if (r.verdict != d.verdict) differ += (differ.empty() ? "" : ", ") + r.reading + " " + to_string(r.verdict);
  }
  const std::string others = others_run == 0 ? "no other reading was run"
                             : differ.empty() ? "no other reading changes the verdict"
                                              : "other verdicts: " + differ;
  claim.numbers = d.reading + ": " + d.numbers + "; reference controller: " + claim.reference + "; " + others;
}

void judge_at_reading(Claim& claim, const std::string& reading, const std::string& what) {
  for (const ReadingVerdict& r : claim.by_reading) {
    if (r.reading != reading || r.verdict == Verdict::not_run) continue;
    claim.verdict = r.verdict;
    claim.numbers = "judged " + what + " (" + r.reading + "): " + r.numbers + "; " + claim.numbers;
    return;
  }
}

}  // namespace apibrm::theory
