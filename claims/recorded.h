// Reading a recorded study: a CSV with a header row as one map per row (empty when the file is
// missing, so a ledger row can say "no recorded study").
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace apibrm::theory {

std::vector<std::map<std::string, std::string>> read_table(const std::filesystem::path& file);

}  // namespace apibrm::theory
