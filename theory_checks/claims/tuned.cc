#include "theory_checks/claims/tuned.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "core/text.h"

namespace apibrm::theory {

namespace {

// The rows of a CSV file as maps from its header; empty when the file is missing.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& path) {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> head = split_csv_line(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != head.size()) continue;
    std::map<std::string, std::string> r;
    for (size_t i = 0; i < head.size(); ++i) r[head[i]] = cells[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace

std::vector<TunedSetup> tuned_setups(const std::string& config) {
  static const std::map<std::string, std::vector<TunedSetup>> table = {
      {"inverted_pendulum_online", {{"pendulum", "tuned"}, {"pendulum_absorbing", "tuned, absorbing bias"}}},
      {"cart_pole_online", {{"cart_pole", "tuned"}, {"cart_pole_absorbing", "tuned, absorbing bias"}}},
      {"car_on_hill_online", {{"car_on_hill", "tuned"}}},
      {"bicycle_balance_online", {{"bicycle_balance", "tuned"}}},
      {"bicycle_ride_online", {{"bicycle_ride", "tuned"}}},
      {"inverted_pendulum_lagoudakis_parr", {{"lagoudakis_parr", "tuned"}}},
  };
  const auto it = table.find(config);
  return it == table.end() ? std::vector<TunedSetup>{} : it->second;
}

std::optional<TunedCell> tuned_cell(const std::string& recorded, const std::string& setup, bool sparse, const std::string& statistic) {
  const std::string folder = recorded + "/sweeps/" + setup;
  std::optional<std::string> cell;
  for (const auto& s : csv_rows(folder + "/selection.csv"))
    if (s.at("role") == "metric" && (s.at("selection").find(',') != std::string::npos) == sparse) cell = s.at("cell");
  if (!cell) return std::nullopt;
  TunedCell t{*cell, {}};
  if (cell->empty()) return t;
  const std::string prefix = "confirm/" + *cell + "/";
  for (const auto& r : csv_rows(folder + "/sweep.csv")) {
    if (r.at("phase") != "confirm" || r.at("status") != "ok" || r.at("folder").rfind(prefix, 0) != 0) continue;
    const auto v = r.find(statistic);
    if (v != r.end() && !v->second.empty()) t.values.push_back(std::stod(v->second));
  }
  return t;
}

std::string cell_text(const std::string& cell) {
  std::string out;
  for (const std::string& part : split(cell, '+')) {
    const size_t eq = part.find('=');
    if (eq == std::string::npos) {
      out += (out.empty() ? "" : ", ") + part;
      continue;
    }
    std::string key = part.substr(0, eq);
    key = key.substr(key.rfind('.') + 1);
    if (key == "sigma") key = "σ";
    if (key == "epsilon") key = "ε";
    out += (out.empty() ? "" : ", ") + key + " " + part.substr(eq + 1);
  }
  return out;
}

}  // namespace apibrm::theory
