// `apibrm sweep`: a parameter search over any config keys, run as normal run folders on a local
// pool of processes or on MPI ranks, resumable, with selection on screening seeds and the verdict
// on separate confirmation seeds (docs/REFERENCE.md, "apibrm sweep").
//   1. plan: every cell × screening seed; every run's config is resolved and validated first, so a
//      bad key or value stops the sweep (exit 2) before anything runs;
//   2. the runs without a current record are made (a failed one is recorded with its error and
//      the others go on; --retry-failed makes the failed ones again; --skip-failed-cells makes no
//      more screening runs of a cell that has a failed one, which could not be selected); sweep.csv and summary.csv
//      are rewritten atomically after every run, so a killed sweep keeps what finished;
//   3. each --select picks its cell on the screening runs (sweep_table.h); the chosen cells run on
//      the confirmation seeds, all at once or, with --confirm-looks, batch by batch until each
//      selection's metric is decided against --threshold or the cap is reached (the seeds are
//      taken in the order given, so a resumed or repeated sweep makes the same batches);
//      selection.csv holds both, and the confirmation is the result.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/sweep_launch.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_table.h"

namespace apibrm::experiments {

struct SweepSettings {
  SweepRequest request;
  std::vector<GridAxis> axes;
  std::vector<Selection> selections;
  std::filesystem::path out;
  int threads_per_run = 1;
  double timeout_s = 0.0;     // per run; 0: none
  bool retry_failed = false;
  bool skip_failed_cells = false;  // --skip-failed-cells: a screening cell with a failed or timed-out run makes no more runs
  bool status_only = false;   // --status: read the records, report, run and write nothing
  // --confirm-looks: the confirmation seeds in batches, each chosen cell's next batch made only
  // while its metric's sequential interval (theory_checks/sequential_confirmation.h) contains
  // `threshold`; plan.looks empty: every confirmation seed at once.
  theory::SequentialPlan plan{{}, 0.05, theory::LookCorrection::bonferroni, 0.0, 1.0};
  double threshold = 0.0;
  std::string binary;         // the apibrm that makes each run
  std::string command_line;   // as typed, for sweep.json
};

// What becomes of a launch when a slot is free: made now, not made, or left for later (with
// --skip-failed-cells, while another screening run of its cell is in flight).
enum class Turn { start, skip, wait };

// Makes launches: the local pool (--jobs) or the MPI ranks, in the order of todo. When a slot is
// free, wanted(id) decides each launch's turn (next_launch); done(id, result, manifest text) is
// called once per launch made, in completion order. Both are called on the calling thread.
class Executor {
 public:
  virtual ~Executor() = default;
  using Done = std::function<void(size_t, const LaunchResult&, const std::string&)>;
  using Wanted = std::function<Turn(size_t)>;
  virtual void run(const std::vector<std::pair<size_t, Launch>>& todo, const Wanted& wanted, const Done& done,
                   const std::function<void(size_t)>& tick) = 0;
  virtual int slots() const = 0;
  virtual std::string describe() const = 0;  // "2 local jobs", "3 MPI ranks (2 workers)"
};

std::unique_ptr<Executor> local_executor(int jobs);

// The launch to start now: the first of left (positions in todo, in order) whose turn is start. It
// and the skipped ones before it leave left; the waiting ones stay. None when no launch may start.
std::optional<size_t> next_launch(std::vector<size_t>& left, const std::vector<std::pair<size_t, Launch>>& todo,
                                  const Executor::Wanted& wanted);

struct SweepResult {
  SweepTables tables;
  std::vector<Chosen> chosen;
  int made = 0, failed = 0, resumed = 0;  // runs made by this invocation, of which failed, and resumed from checkpoints
  int skipped = 0;                        // screening runs not made (--skip-failed-cells)
};

// Plans, runs what is missing and writes sweep.json, sweep.csv, summary.csv and selection.csv
// under settings.out; the progress bar reports on a TTY (experiments/progress.h).
SweepResult run_sweep(const SweepSettings& settings, Executor& executor);

// Under mpirun (built with Boost.MPI): rank 0 returns an executor over the other ranks, which
// serve launches until it is destroyed; on the other ranks serve_mpi_worker() runs and returns.
// mpi_rank() is -1 when not started by mpirun or built without MPI.
int mpi_rank();
std::unique_ptr<Executor> mpi_executor();
void serve_mpi_worker();

}  // namespace apibrm::experiments
