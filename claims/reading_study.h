// The recorded readings matrix of Chapter 5 (experiments/scripts/readings_study.py): for a config,
// the per-seed table of every reading (RECORDED/readings/READING/CONFIG.seeds.csv), in the order of
// RECORDED/readings/readings.csv, and of the reference controllers (RECORDED/readings/reference/).
// A statistic of a reading is its mean over the seeds with a 95 % interval: Student t for a
// measured quantity, Clopper-Pearson (exact binomial) for a 0/1 outcome per seed such as "the
// trajectory reached the goal". A verdict against a threshold is decided only when the interval
// lies on one side of it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "claims/ledger.h"
#include "theory_checks/sequential_confirmation.h"
#include "theory_checks/statistics.h"

namespace apibrm::theory {


// The readings in the study's order (readings.csv), empty when the matrix was not recorded.
std::vector<std::string> study_readings(const std::string& recorded);
// The same with each reading's switches ("svr.bias_coefficient=thesis api.terminal=absorbing ..."),
// for the readings run on every config: one whose `configs` column names some configs only (the
// bicycle's low-rank reading at 500 s) is left out.
std::vector<std::pair<std::string, std::string>> study_reading_switches(const std::string& recorded);
// The column `statistic` of READING/CONFIG.seeds.csv ("reference" for the reference controllers);
// binary: the column is a 0/1 outcome per seed (InputError if a value is neither).
Estimate recorded_estimate(const std::string& recorded, const std::string& reading, const std::string& config,
                           const std::string& statistic, bool binary = false);
// Its values, one per seed in the file's order.
std::vector<double> recorded_values(const std::string& recorded, const std::string& reading, const std::string& config,
                                    const std::string& statistic, bool binary = false);

// A reading continued sequentially (readings_study.py --sequential): the plan its seeds were run
// under, from READING/CONFIG.sequential.json (looks, error_rate, correction, metric_range); none
// when its seeds were run at once. The seeds.csv rows are in the order they were run.
std::optional<SequentialPlan> recorded_plan(const std::string& recorded, const std::string& reading, const std::string& config);

// "holds" when the interval lies at or above (at_least) / below (!at_least) the threshold, "fails"
// when it lies on the other side, "undecided" when it straddles it, "not run" without data.
Verdict threshold_verdict(const Estimate& e, double threshold, bool at_least);

// Fills claim.by_reading (one cell per reading) with verdict(reading), and claim.verdict with the
// defaults' verdict; claim.numbers names the readings whose verdict differs from the defaults'.
void judge_by_reading(Claim& claim, const std::string& recorded,
                      const std::function<ReadingVerdict(const std::string& reading)>& verdict);

// A claim judged under another reading than the defaults: the bicycle at its full 500 s, which
// only the low-rank reading runs. When that reading is recorded (claim.by_reading, after
// judge_by_reading) its verdict becomes the claim's and claim.numbers leads with it, `what` saying
// how it was judged; otherwise the claim keeps the defaults' verdict.
void judge_at_reading(Claim& claim, const std::string& reading, const std::string& what);

}  // namespace apibrm::theory
