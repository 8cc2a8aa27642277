// `apibrm sweep [CONFIG.toml] --grid KEY=V1,V2,... --seeds LIST`: a parameter search of normal runs
// on a local pool of processes or MPI ranks, resumable, with held-out confirmation
// (experiments/sweep.h).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/text.h"
#include "core/interrupt.h"
#include "experiments/comparison.h"
#include "experiments/run_folder.h"
#include "experiments/sweep.h"
#include "theory_checks/sequential_confirmation.h"

namespace apibrm::app {

namespace {

namespace fs = std::filesystem;
using namespace experiments;

int cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// --confirm-looks N,N,... with --threshold, --correction, --metric-range and --alpha.
void sequential_of(const Args& args, SweepSettings& s) {
  const bool any = args.given("--threshold") || args.given("--metric-range") || args.given("--correction") || args.given("--alpha");
  if (!args.given("--confirm-looks")) {
    if (any) throw ConfigError("--threshold, --correction, --metric-range and --alpha go with --confirm-looks");
    return;
  }
  for (const std::string& item : split(args.text("--confirm-looks"), ',')) {
    const double n = parse_number("--confirm-looks", item);
    if (n != std::floor(n) || n < 2 || n > 1e6) throw ConfigError("--confirm-looks " + args.text("--confirm-looks") + ": seed counts from 2, e.g. 10,20,40");
    s.plan.looks.push_back(static_cast<int>(n));
  }
  if (!args.given("--threshold")) throw ConfigError("--confirm-looks needs --threshold (the claim's value the interval must exclude)");
  s.threshold = args.number("--threshold");
  s.plan.correction = theory::parse_look_correction(args.text("--correction"));
  s.plan.alpha = args.number("--alpha");
  const std::vector<std::string> range = split(args.text("--metric-range"), ':');
  if (range.size() != 2) throw ConfigError("--metric-range " + args.text("--metric-range") + ": LOW:HIGH, e.g. 0:1");
  s.plan.lower = parse_number("--metric-range", range[0]);
  s.plan.upper = parse_number("--metric-range", range[1]);
  if (!(s.plan.lower < s.plan.upper)) throw ConfigError("--metric-range " + args.text("--metric-range") + ": LOW must be below HIGH");
  if (s.selections.empty()) throw ConfigError("--confirm-looks needs --select (the cells it confirms)");
  theory::require_plan(s.plan);
}

SweepSettings settings_of(const Args& args, int slots) {
  SweepSettings s;
  SweepRequest& q = s.request;
  q.config_path = args.positional().empty() ? "" : fs::absolute(args.positional()).string();
  if (!q.config_path.empty() && !fs::exists(q.config_path)) throw InputError(args.positional() + ": no such config file");
  q.base_sets = args.all("--set");
  q.screen_sets = args.all("--screen-set");
  for (const std::string& g : args.all("--grid")) s.axes.push_back(parse_grid(g));
  q.cells = grid_cells(s.axes);
  q.seeds = parse_seeds(args.text("--seeds"));
  if (args.given("--confirm-seeds")) q.confirm_seeds = parse_seeds(args.text("--confirm-seeds"));
  for (const std::string& sel : args.all("--select")) s.selections.push_back(parse_selection(sel));
  const Config base = resolved_config(q.config_path, q.base_sets, 0);
  s.out = args.given("--out") ? output_path("--out", args.text("--out")) : fs::path("runs") / ("sweep-" + base.string("experiment.name"));
  s.out = fs::absolute(s.out);
  const long threads = args.integer("--threads");
  if (threads < 0 || threads > limits::kMaxThreads)
    throw ConfigError("--threads " + std::to_string(threads) + ": must be between 0 (cores / jobs) and " + std::to_string(limits::kMaxThreads));
  s.threads_per_run = threads > 0 ? static_cast<int>(threads) : std::max(1, cores() / std::max(1, slots));
  s.timeout_s = args.number("--timeout");
  if (!(s.timeout_s >= 0)) throw ConfigError("--timeout: must be >= 0 seconds (0: none)");
  s.retry_failed = args.on("--retry-failed");
  s.skip_failed_cells = args.on("--skip-failed-cells");
  s.status_only = args.on("--status");
  s.binary = self_binary();
  sequential_of(args, s);
  return s;
}

std::unique_ptr<Executor> executor_of(const Args& args) {
  if (mpi_rank() == 0) return mpi_executor();
  const long jobs = args.integer("--jobs");
  if (jobs < 0 || jobs > limits::kMaxThreads)
    throw ConfigError("--jobs " + std::to_string(jobs) + ": must be between 0 (every core) and " + std::to_string(limits::kMaxThreads));
  return local_executor(jobs > 0 ? static_cast<int>(jobs) : cores());
}

int sweep(const Args& args) {
  if (mpi_rank() > 0) {
    serve_mpi_worker();
    return 0;
  }
  if (mpi_rank() < 0 && std::getenv("OMPI_COMM_WORLD_SIZE") && std::string(std::getenv("OMPI_COMM_WORLD_SIZE")) != "1")
    throw ConfigError("apibrm sweep under mpirun: this apibrm was built without Boost.MPI (install libboost-mpi-dev and rebuild)");
  // The executor first: when rank 0 stops on an error, its destructor releases the workers.
  const std::unique_ptr<Executor> ex = executor_of(args);
  SweepSettings s = settings_of(args, ex->slots());
  s.command_line = "apibrm sweep";
  for (const std::string& a : args.raw()) s.command_line += " " + a;
  std::cout << "apibrm sweep: " << s.request.cells.size() << (s.request.cells.size() == 1 ? " cell" : " cells") << " x "
            << s.request.seeds.size() << " screening seeds" << (s.request.confirm_seeds.empty() ? "" : ", ")
            << (s.request.confirm_seeds.empty() ? "" : std::to_string(s.request.confirm_seeds.size()) + " confirmation seeds") << " on "
            << ex->describe() << ", " << s.threads_per_run << (s.threads_per_run == 1 ? " thread" : " threads") << " per run\n";
  std::cout.flush();
  std::optional<StopSignals> signals;
  if (mpi_rank() < 0) signals.emplace();  // SIGTERM, SIGINT: the runs in flight stop at a safe point, then exit 128 + signal
  const SweepResult r = run_sweep(s, *ex);
  if (s.status_only) {
    std::cout << sweep_report(r.tables, r.chosen) << "  status of " << s.out.string() << "/ (nothing run or written)\n";
    return 0;
  }
  std::cout << sweep_report(r.tables, r.chosen) << "  made " << r.made << " runs now (" << r.failed << " failed"
            << (r.resumed > 0 ? ", " + std::to_string(r.resumed) + " resumed from checkpoints" : "")
            << (r.skipped > 0 ? "; " + std::to_string(r.skipped) + " skipped" : "") << "); wrote " << s.out.string()
            << "/ (sweep.json, sweep.csv, summary.csv" << (s.selections.empty() ? "" : ", selection.csv") << ", screen/"
            << (s.selections.empty() ? "" : ", confirm/") << ")\n";
  const int unfinished = unsuccessful_runs(r.tables);
  if (unfinished == 0) return 0;
  std::cerr << "apibrm sweep: " << unfinished << (unfinished == 1 ? " run" : " runs")
            << " failed, timed out or skipped (sweep.csv's status and error columns; --retry-failed makes them again)\n";
  return 3;
}

const RegisterCommand registered({
    "sweep",
    "a parameter search: every cell of a grid of config keys x seeds as normal runs, on a local pool or MPI ranks, resumable, "
    "with selection on screening seeds and confirmation on others",
    "[CONFIG.toml]",
    {{"--grid", "KEY=V1,V2,...", "", "one axis of the grid: a config key and its values in TOML (a value with a comma in quotes); several --grid make a cartesian product", true},
     {"--seeds", "LIST", "1-3", "the screening seeds (ranges and lists like 1-3 or 1,4,7-9); every cell runs every seed"},
     {"--select", "SPEC", "", "METRIC[:max|:min][/TIE...][,METRIC<BOUND ...]: the cell with the best screening mean of a result (default :max; equal means go to TIE, then to the first cell) among those whose constraint means hold, e.g. 'survived_fraction,support_fraction_last<0.05'", true},
     {"--confirm-seeds", "LIST", "", "the seeds that judge each selected cell (none of the screening seeds)"},
     {"--confirm-looks", "N,N,...", "", "confirm in batches: the first N of --confirm-seeds, then up to the next N, ...; a cell gets its next "
                                        "batch only while its metric's corrected interval contains --threshold (e.g. 10,20,40)"},
     {"--threshold", "X", "", "with --confirm-looks: the claim's value; a look decides when its interval lies above or below it"},
     {"--correction", "bonferroni|betting", "bonferroni", "the correction for looking more than once: Student t at alpha/looks per look, or the "
                                                          "betting confidence sequence of a metric bounded by --metric-range (valid for bimodal seeds)"},
     {"--metric-range", "LOW:HIGH", "0:1", "the metric's bounds (betting), e.g. 0:1 for survived_fraction"},
     {"--alpha", "A", "0.05", "the error rate over all looks together"},
     {"--screen-set", "KEY=VALUE", "", "a --set for the screening runs only (e.g. evaluation.every=0: the final policy scored only)", true},
     config_set_flag(),
     {"--jobs", "N", "0", "runs at a time on this machine (0: every core); under mpirun every rank but 0 makes one run at a time"},
     {"--threads", "N", "0", "threads of each run (0: the cores divided by the runs at a time)"},
     {"--timeout", "SECONDS", "0", "kill a run after this wall time and record it as a timeout (0: no limit)"},
     {"--retry-failed", "", "", "make the failed and timed-out runs again instead of keeping their records"},
     {"--skip-failed-cells", "", "", "once a screening run of a cell fails or times out, make no more of that cell's screening runs (a cell is selected only when all of them finished) and record them as skipped; the screening runs then go seed by seed across the cells, one run of a cell at a time"},
     {"--status", "", "", "report what the folder holds (finished, failed, still to make; the selections so far) and run and write nothing"},
     {"--out", "DIR", "runs/sweep-<experiment.name>", "the sweep folder; run the same command on it again to resume"}},
    "Each cell x seed is the run folder `apibrm run CONFIG --set ... --seed S` writes, under DIR/screen/CELL/seed-S (and "
    "DIR/confirm/ for the confirmation), its log beside it. Every run's config is checked before any run starts. sweep.csv "
    "(a row per run: the grid's keys, seed, status, error, every result of its manifest, wall time) and summary.csv (per cell: "
    "mean and 95 % interval of each result) are rewritten atomically after every run; selection.csv gives each --select's cell "
    "with its screening mean and its confirmation interval (with --confirm-looks also the look that decided the metric against "
    "--threshold, or, undecided at the cap, the effect the cap could detect and the seeds a decision would need). Running the same command on the same DIR makes only the missing "
    "runs: a row of DIR/sweep.csv with the planned config_hash counts as made (a failed or timed-out one too, unless "
    "--retry-failed), so a recorded table resumes on another machine with the same records. Under "
    "`mpirun -np N apibrm sweep ...` rank 0 schedules and the other N - 1 ranks run. Exit code 0 when every planned run finished, 3 when some failed, timed out or "
    "were skipped (the tables are complete and say which); SIGTERM or SIGINT stop a local sweep: no new runs, the running ones "
    "get SIGTERM (a checkpointed run writes its last checkpoint), then exit 143 or 130; the same command continues.",
    sweep,
});

}  // namespace

}  // namespace apibrm::app
