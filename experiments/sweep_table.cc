#include "experiments/sweep_table.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/text.h"
#include "experiments/durable_io.h"
#include "experiments/run_folder.h"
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

std::string cell_text(const nlohmann::json& v) {
  if (v.is_string()) return csv_text(v.get<std::string>());
  if (v.is_number()) return exact_number(v.get<double>());  // read back exactly by recorded_rows
  return "";
}

// A value of the grid as shown in the tables: a TOML string without its quotes.
std::string shown(const std::string& toml) {
  if (toml.size() >= 2 && (toml.front() == '"' || toml.front() == '\'') && toml.back() == toml.front())
    return toml.substr(1, toml.size() - 2);
  return toml;
}

// Every result key of the finished runs, sorted; numeric_only drops the text results.
std::vector<std::string> result_keys(const SweepTables& t, bool numeric_only) {
  std::set<std::string> keys;
  for (const RunRecord& r : t.records)
    for (const auto& [key, v] : r.results.items())
      if (!numeric_only || v.is_number()) keys.insert(key);
  return {keys.begin(), keys.end()};
}

std::string cell_columns(const SweepTables& t, size_t cell) {
  std::string out;
  for (const auto& kv : t.request->cells[cell].assignment) out.append(",").append(csv_text(shown(kv.second)));
  return out;
}

}  // namespace

std::optional<RunRecord> record_of_manifest(const std::string& manifest, const std::string& config_hash) {
  const nlohmann::json m = nlohmann::json::parse(manifest, nullptr, false);
  if (!m.is_object() || m.value("config_hash", "") != config_hash) return std::nullopt;
  RunRecord r;
  r.status = RunStatus::ok;
  r.results = scalars(m.value("results", nlohmann::json::object()));
  r.wall_s = m.contains("timings") ? number_or_nan(m["timings"], "wall_s") : std::nan("");
  r.peak_memory_kb = number_or_nan(m, "peak_memory_kb");
  return r;
}

std::optional<RunRecord> read_record(const fs::path& out, const RunSpec& run) {
  const fs::path folder = out / run.folder;
  if (fs::exists(folder / "manifest.json"))
    if (auto r = record_of_manifest(read_file(folder / "manifest.json"), run.config_hash)) return r;
  const fs::path failed = folder.string() + ".failed.json";
  if (fs::exists(failed)) {
    const nlohmann::json f = read_json(failed);
    if (f.is_object() && f.value("config_hash", "") == run.config_hash) {
      RunRecord r;
      r.status = parse_run_status(f.value("status", "failed"), failed.string());
      r.error = f.value("error", "");
      r.wall_s = number_or_nan(f, "wall_s");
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
  const nlohmann::json j = {{"config_hash", run.config_hash}, {"status", to_string(record.status)}, {"error", record.error},
                            {"wall_s", record.wall_s}, {"sets", run.sets}, {"seed", run.seed}};
  write_file_atomic(failed, j.dump(2) + "\n");
}

std::map<std::string, std::pair<std::string, RunRecord>> recorded_rows(const fs::path& sweep_csv) {
  std::map<std::string, std::pair<std::string, RunRecord>> rows;
  std::ifstream in(sweep_csv);
  std::string line;
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> head = split_csv_line(line);
  const auto col = [&](const std::string& name) { return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin()); };
  const size_t status = col("status"), error = col("error"), folder = col("folder"), hash = col("config_hash"), wall = col("wall_s"),
               peak = col("peak_memory_kb");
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
  const std::vector<std::string> keys = result_keys(*this, false);
  std::ostringstream out;
  out << "phase";
  for (const std::string& k : axis_keys) out << "," << csv_text(k);
  out << ",seed,status,error,folder,config_hash";
  for (const std::string& k : keys) out << "," << csv_text(k);
  out << ",wall_s,peak_memory_kb\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& s = runs[i];
    const RunRecord& r = records[i];
    out << to_string(s.phase) << cell_columns(*this, s.cell) << "," << s.seed << "," << to_string(r.status) << "," << csv_text(r.error) << ","
        << csv_text(s.folder) << "," << s.config_hash;
    for (const std::string& k : keys) out << "," << (r.results.contains(k) ? cell_text(r.results[k]) : "");
    out << "," << csv_number(r.wall_s) << "," << csv_number(r.peak_memory_kb) << "\n";
  }
  return out.str();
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
  std::ostringstream out;
  out << "phase";
  for (const std::string& k : axis_keys) out << "," << csv_text(k);
  out << ",runs,ok,failed";
  for (const std::string& k : keys) out << "," << csv_text(k + "_mean") << "," << csv_text(k + "_low") << "," << csv_text(k + "_high");
  out << "\n";
  for (const Phase phase : {Phase::screen, Phase::confirm})
    for (size_t c = 0; c < request->cells.size(); ++c) {
      int planned = 0, ok = 0, failed = 0;
      for (size_t i = 0; i < runs.size(); ++i)
        if (runs[i].phase == phase && runs[i].cell == c) {
          ++planned;
          ok += records[i].status == RunStatus::ok;
          failed += did_not_finish(records[i].status);
        }
      if (planned == 0) continue;
      out << to_string(phase) << cell_columns(*this, c) << "," << planned << "," << ok << "," << failed;
      for (const std::string& k : keys) {
        const theory::Estimate e = theory::estimate_of(cell_values(*this, phase, c, k));
        if (e.seeds == 0) out << ",,,";
        else out << "," << fmt(e.mean) << "," << (e.seeds > 1 ? fmt(e.low) : "") << "," << (e.seeds > 1 ? fmt(e.high) : "");
      }
      out << "\n";
    }
  return out.str();
}

}  // namespace apibrm::experiments
