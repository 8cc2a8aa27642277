#include "claims/recorded.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/text.h"

namespace apibrm::theory {

std::vector<std::map<std::string, std::string>> read_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  if (!in || !std::getline(in, line)) return rows;
  const std::vector<std::string> header = split_csv_line(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv_line(line);  // quoted cells (a sweep's selection) stay whole
    std::map<std::string, std::string> row;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::optional<SequentialPlan> recorded_plan_file(const std::filesystem::path& file, const std::string& looks_key,
                                                 LookCorrection correction) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(file.string() + ": not JSON");
  if (!j.contains(looks_key) || j[looks_key].empty()) return std::nullopt;
  SequentialPlan plan;
  plan.looks = j[looks_key].get<std::vector<int>>();
  plan.alpha = j.value("error_rate", plan.alpha);
  plan.correction = j.contains("correction") ? parse_look_correction(j["correction"].get<std::string>()) : correction;
  if (j.contains("metric_range")) {
    plan.lower = j["metric_range"][0].get<double>();
    plan.upper = j["metric_range"][1].get<double>();
  }
  try {
    require_plan(plan);
  } catch (const ConfigError& e) {
    throw ConfigError(file.string() + ": " + e.what());
  }
  return plan;
}

}  // namespace apibrm::theory
