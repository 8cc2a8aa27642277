// Reading a recorded study: a CSV with a header row as one map per row (empty when the file is
// missing, so a ledger row can say "no recorded study"); the sequential plan a study's seeds ran
// under, from its JSON record.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "theory_checks/sequential_confirmation.h"

namespace apibrm::theory {

std::vector<std::map<std::string, std::string>> read_table(const std::filesystem::path& file);

// The plan of a JSON record whose `looks_key` lists the looks (sweep.json's confirm_looks, a
// reading's sequential.json's looks), with its error_rate, correction (default `correction`) and
// metric_range; none when the file is missing or its looks are absent or empty.
//   ensures: the plan meets require_plan (ConfigError naming the file otherwise).
std::optional<SequentialPlan> recorded_plan_file(const std::filesystem::path& file, const std::string& looks_key,
                                                 LookCorrection correction);

}  // namespace apibrm::theory
