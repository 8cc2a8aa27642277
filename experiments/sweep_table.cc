#include "experiments/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/durable_io.h"
#include "experiments/run_folder.h"
#include "experiments/run_results.h"
#include "experiments/sweep_columns.h"
#include "theory_checks/statistics.h"

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {

nlohmann::json scalars(const nlohmann::json& results) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, v] : results.items()) {
    if (v.is_boolean()) out[key] = v.get<bool>() ? 1.0 : 0.0;
    else if (v.is_number() || v.is_string()) out[key] = v;
  }
  return out;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json();  // a damaged record counts as no record: the run is made again
  }
}

double number_or_nan(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// Every result key of the finished runs, sorted; numeric_only drops the text results.
std::vector<std::string> result_keys(const SweepTables& t, bool numeric_only) {
  std::set<std::string> keys;
  for (const RunRecord& r : t.records)
    for (const auto& [key, v] : r.results.items())
      if (!numeric_only || v.is_number()) keys.insert(key);
  return {keys.begin(), keys.end()};
}

}  // namespace

std::optional<RunRecord> record_of_manifest(const std::string& manifest, const std::string& config_hash) {
  const nlohmann::json m = nlohmann::json::parse(manifest, nullptr, false);
  if (!m.is_object() || m.value(sweep_docs().config_hash.name, "") != config_hash) return std::nullopt;
  RunRecord r;
  r.status = RunStatus::ok;
  r.results = scalars(m.value("results", nlohmann::json::object()));
  r.wall_s = m.contains("timings") ? number_or_nan(m["timings"], timing_fields().wall_s.name.c_str()) : std::nan("");
  r.peak_memory_kb = number_or_nan(m, timing_fields().peak_memory_kb.name.c_str());
  return r;
}

std::optional<RunRecord> read_record(const fs::path& out, const RunSpec& run) {
  const fs::path folder = out / run.folder;
  if (fs::exists(folder / "manifest.json"))
    if (auto r = record_of_manifest(read_file(folder / "manifest.json"), run.config_hash)) return r;
  const fs::path failed = folder.string() + ".failed.json";
  if (fs::exists(failed)) {
    const nlohmann::json f = read_json(failed);
    if (f.is_object() && f.value(sweep_docs().config_hash.name, "") == run.config_hash) {
      RunRecord r;
      r.status = parse_run_status(f.value(sweep_docs().status.name, "failed"), failed.string());
      r.error = f.value(sweep_docs().error.name, "");
      r.wall_s = number_or_nan(f, timing_fields().wall_s.name.c_str());
      return r;
    }
  }
  return std::nullopt;
}

void write_failure(const fs::path& out, const RunSpec& run, const RunRecord& record) {
  const fs::path failed = (out / run.folder).string() + ".failed.json";
  if (record.status == RunStatus::ok) {
    std::error_code ec;
    fs::remove(failed, ec);
    return;
  }
  io::make_folder(failed.parent_path(), true);
  const SweepDocs& d = sweep_docs();
  const nlohmann::json j = {{d.config_hash.name, run.config_hash}, {d.status.name, to_string(record.status)}, {d.error.name, record.error},
                            {timing_fields().wall_s.name, record.wall_s}, {"sets", run.sets}, {result_docs().seed.name, run.seed}};
  write_file_atomic(failed, j.dump(2) + "\n");
}

std::map<std::string, std::pair<std::string, RunRecord>> recorded_rows(const fs::path& sweep_csv) {
  std::map<std::string, std::pair<std::string, RunRecord>> rows;
  std::ifstream in(sweep_csv);
  std::string line;
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> head = split_csv_line(line);
  const auto col = [&](const std::string& name) { return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin()); };
  const SweepDocs& d = sweep_docs();
  const size_t status = col(d.status.name), error = col(d.error.name), folder = col(d.folder.name), hash = col(d.config_hash.name),
               wall = col(timing_fields().wall_s.name), peak = col(timing_fields().peak_memory_kb.name);
  if (std::max({status, error, folder, hash, wall, peak}) >= head.size() || hash > wall) return rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != head.size() || (cells[status] != "ok" && cells[status] != "failed" && cells[status] != "timeout")) continue;
    RunRecord r;
    r.status = parse_run_status(cells[status], sweep_csv.string());
    r.error = cells[error];
    for (size_t c = hash + 1; c < wall; ++c) {
      if (cells[c].empty()) continue;
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (end && *end == '\0') r.results[head[c]] = v;
      else r.results[head[c]] = cells[c];
    }
    r.wall_s = cells[wall].empty() ? std::nan("") : std::strtod(cells[wall].c_str(), nullptr);
    r.peak_memory_kb = cells[peak].empty() ? std::nan("") : std::strtod(cells[peak].c_str(), nullptr);
    rows[cells[folder]] = {cells[hash], r};
  }
  return rows;
}

std::string SweepTables::sweep_csv() const {
  const Table<SweepCsvRow> table = sweep_csv_table(axis_keys, result_keys(*this, false));
  std::string out = table.header();
  for (size_t i = 0; i < runs.size(); ++i) out += table.row({runs[i], records[i], request->cells[runs[i].cell]});
  return out;
}

int unsuccessful_runs(const SweepTables& t) {
  int n = 0;
  for (const RunRecord& r : t.records) n += did_not_finish(r.status) || r.status == RunStatus::skipped;
  return n;
}

std::vector<double> cell_values(const SweepTables& t, Phase phase, size_t cell, const std::string& metric) {
  std::vector<double> v;
  for (size_t i = 0; i < t.runs.size(); ++i) {
    const RunRecord& r = t.records[i];
    if (t.runs[i].phase != phase || t.runs[i].cell != cell || r.status != RunStatus::ok) continue;
    if (r.results.contains(metric) && r.results[metric].is_number()) v.push_back(r.results[metric].get<double>());
  }
  return v;
}

std::string SweepTables::summary_csv() const {
  const std::vector<std::string> keys = result_keys(*this, true);
  const Table<SummaryRow> table = summary_table(axis_keys, keys);
  std::string out = table.header();
  for (const Phase phase : {Phase::screen, Phase::confirm})
    for (size_t c = 0; c < request->cells.size(); ++c) {
      SummaryRow row{phase, request->cells[c], 0, 0, 0, {}};
      for (size_t i = 0; i < runs.size(); ++i)
        if (runs[i].phase == phase && runs[i].cell == c) {
          ++row.runs;
          row.ok += records[i].status == RunStatus::ok;
          row.failed += did_not_finish(records[i].status);
        }
      if (row.runs == 0) continue;
      for (const std::string& k : keys) row.estimates.push_back(theory::estimate_of(cell_values(*this, phase, c, k)));
      out += table.row(row);
    }
  return out;
}

}  // namespace apibrm::experiments
