// The records and tables of `apibrm sweep` (docs/REFERENCE.md, "apibrm sweep").
//   A run's record is its folder's manifest.json (finished) or FOLDER.failed.json (failed, with
//   the error); a run counts as done when its record's config_hash is the one its plan resolves
//   to. A row of an earlier sweep.csv with status ok and the same config_hash counts as done too,
//   so a study continues from its recorded table on a machine that does not have the run folders.
//   sweep.csv    one row per planned run: phase, the grid's keys, seed, status, error, folder,
//                config_hash, every scalar of the manifest's results (sorted by name), then the
//                timing columns wall_s and peak_memory_kb (the only columns that change between
//                identical sweeps).
//   summary.csv  one row per (phase, cell): runs, ok, failed, and for each numeric result its
//                mean with a 95 % Student-t interval over the finished runs.
//   selection.csv  per selection, the chosen cell, its screening mean, and its confirmation mean
//                and interval, for the metric and each constraint; with --confirm-looks, the
//                metric's sequential verdict against --threshold (the look that decided it, or
//                the cap's half-width and the seeds a decision would need).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/run_status.h"
#include "experiments/sweep_plan.h"
#include "theory_checks/sequential_confirmation.h"

namespace apibrm::experiments {

struct RunRecord {
  RunStatus status = RunStatus::pending;
  std::string error;
  nlohmann::json results = nlohmann::json::object();  // scalars of the manifest's results
  double wall_s = std::nan("");
  double peak_memory_kb = std::nan("");
};

// The record of a finished run from its manifest.json text, if it is the planned config's.
std::optional<RunRecord> record_of_manifest(const std::string& manifest, const std::string& config_hash);
// The run's record under out (its manifest or failure file), if it is the planned config's.
std::optional<RunRecord> read_record(const std::filesystem::path& out, const RunSpec& run);
// Writes FOLDER.failed.json (atomically) or removes it when the run finished.
void write_failure(const std::filesystem::path& out, const RunSpec& run, const RunRecord& record);
// The finished rows (ok, failed, timeout) of an earlier OUT/sweep.csv, by folder, with their config_hash checked by the
// caller: a recorded timeout is kept on another machine, as it is on this one, unless --retry-failed.
std::map<std::string, std::pair<std::string, RunRecord>> recorded_rows(const std::filesystem::path& sweep_csv);

struct SweepTables {
  const SweepRequest* request = nullptr;
  std::vector<std::string> axis_keys;
  std::vector<RunSpec> runs;        // screening, then confirmation
  std::vector<RunRecord> records;   // one per run
  std::string sweep_csv() const;
  std::string summary_csv() const;
};

// The runs whose record is failed, timeout or skipped (a sweep with any exits 3).
int unsuccessful_runs(const SweepTables& t);

// The numeric results of a cell's finished runs in a phase.
std::vector<double> cell_values(const SweepTables& t, Phase phase, size_t cell, const std::string& metric);

struct Chosen {
  const Selection* selection = nullptr;
  std::optional<size_t> cell;   // none when no cell is eligible
  size_t eligible = 0;
  std::string why;              // why none is eligible
  // --confirm-looks: the sequential verdict on the selection's metric against --threshold (looks
  // made so far), or why the cell was not judged (a confirmation run that did not finish).
  std::optional<theory::SequentialVerdict> verdict;
  std::string not_judged;
  double threshold = 0.0;  // the plan it was judged under
  int looks = 0;
  theory::LookCorrection correction = theory::LookCorrection::bonferroni;
};

// The best eligible cell on the screening runs (ties: the first in grid order).
Chosen choose(const SweepTables& t, const Selection& s);
std::string selection_csv(const SweepTables& t, const std::vector<Chosen>& chosen);
// c.verdict: the sequential looks over the chosen cell's finished confirmation values of the
// selection's metric (in seed order); or c.not_judged when a confirmation run of the cell failed
// or timed out (the later seeds would stand in for it, and the looks' seeds are fixed).
void judge_sequentially(const SweepTables& t, const theory::SequentialPlan& plan, double threshold, Chosen& c);
// Human-readable: the best screening cells and each selection's confirmation.
std::string sweep_report(const SweepTables& t, const std::vector<Chosen>& chosen);

}  // namespace apibrm::experiments
