#include "claims/tuned.h"

#include <algorithm>
#include <map>

#include "claims/recorded.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/sweep_columns.h"
#include "theory_checks/check_columns.h"

namespace apibrm::theory {


namespace {
std::string field(const std::map<std::string, std::string>& row, const std::string& key) {
  const auto it = row.find(key);
  return it == row.end() ? "" : it->second;
}
}  // namespace

std::vector<TunedSetup> tuned_setups(const std::string& config) {
  static const std::map<std::string, std::vector<TunedSetup>> table = {
      {"inverted_pendulum_online", {{"pendulum", "tuned, defaults"}, {"pendulum_absorbing", "tuned, absorbing bias"}}},
      {"cart_pole_online", {{"cart_pole", "tuned, defaults"}, {"cart_pole_absorbing", "tuned, absorbing bias"}}},
      {"car_on_hill_online", {{"car_on_hill", "tuned, defaults"}}},
      {"bicycle_balance_online", {{"bicycle_balance", "tuned, defaults"}}},
      {"bicycle_ride_online", {{"bicycle_ride", "tuned, defaults"}}},
      {"inverted_pendulum_lagoudakis_parr", {{"lagoudakis_parr", "tuned, defaults"}}},
  };
  const auto it = table.find(config);
  return it == table.end() ? std::vector<TunedSetup>{} : it->second;
}

namespace {

double number_or_zero(const std::map<std::string, std::string>& row, const std::string& key) {
  const std::string v = field(row, key);
  return v.empty() ? 0.0 : std::stod(v);
}

// The sequential columns of a selection.csv metric row (empty without --confirm-looks).
void read_sequential(const std::map<std::string, std::string>& row, TunedCell& t) {
  const experiments::SweepDocs& d = experiments::sweep_docs();
  t.decision = field(row, d.decision.name);
  if (t.decision.empty()) return;
  t.decided_at = static_cast<int>(number_or_zero(row, d.decided_at.name));
  t.look_n = static_cast<int>(number_or_zero(row, d.look_n.name));
  t.look_low = number_or_zero(row, d.look_low.name);
  t.look_high = number_or_zero(row, d.look_high.name);
  t.cap_half_width = number_or_zero(row, d.cap_half_width.name);
  t.seeds_needed = number_or_zero(row, d.seeds_needed.name);
}

}  // namespace

std::optional<TunedCell> tuned_cell(const std::string& recorded, const std::string& setup, bool sparse, const std::string& statistic) {
  const std::string folder = recorded + "/sweeps/" + setup;
  std::optional<std::string> cell;
  std::string metric;
  const experiments::SweepDocs& d = experiments::sweep_docs();
  std::map<std::string, std::string> row;
  for (const auto& s : read_table(folder + "/selection.csv"))
    if (field(s, d.role.name) == "metric" && (field(s, d.selection.name).find(',') != std::string::npos) == sparse) {
      cell = field(s, d.cell.name);
      metric = field(s, check_docs().quantity.name);
      row = s;
    }
  if (!cell) return std::nullopt;
  TunedCell t;
  t.cell = *cell;
  t.metric = metric;
  read_sequential(row, t);
  if (cell->empty()) return t;
  const std::string prefix = "confirm/" + *cell + "/";
  for (const auto& r : read_table(folder + "/sweep.csv")) {
    const experiments::SweepDocs& d = experiments::sweep_docs();
    if (field(r, d.phase.name) != "confirm" || field(r, d.status.name) != "ok" || field(r, d.folder.name).rfind(prefix, 0) != 0) continue;
    const auto v = r.find(statistic);
    if (v == r.end() || v->second.empty()) continue;
    t.values.push_back(std::stod(v->second));
    t.seeds.push_back(std::stol(field(r, result_docs().seed.name)));
  }
  return t;
}

std::optional<SequentialPlan> tuned_plan(const std::string& recorded, const std::string& setup) {
  return recorded_plan_file(recorded + "/sweeps/" + setup + "/sweep.json", "confirm_looks", LookCorrection::bonferroni);
}

std::string tuned_baselines_file(const std::string& recorded, const std::string& setup) {
  const std::string suffix = "_absorbing";
  std::string base = setup;
  if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0)
    base.resize(base.size() - suffix.size());
  return recorded + "/sweeps/" + base + "/baselines.comparison.csv";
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
