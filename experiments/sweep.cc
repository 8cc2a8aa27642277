#include "experiments/sweep.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <cmath>
#include <numeric>
#include <iostream>
#include <set>

#include "core/error.h"
#include "core/interrupt.h"
#include "core/text.h"
#include "experiments/durable_io.h"
#include "experiments/progress.h"
#include "experiments/run_checkpoint.h"
#include "experiments/run_folder.h"

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {

class LocalExecutor : public Executor {
 public:
  explicit LocalExecutor(int jobs) : jobs_(std::max(1, jobs)) {}
  void run(const std::vector<std::pair<size_t, Launch>>& todo, const Wanted& wanted, const Done& done,
           const std::function<void(size_t)>& tick) override {
    ChildPool pool;
    std::vector<size_t> left(todo.size());
    std::iota(left.begin(), left.end(), size_t{0});
    bool stopping = false;
    while (!left.empty() || pool.running() > 0) {
      if (stop_requested() != 0 && !stopping) {  // SIGTERM or SIGINT: no new runs; the running ones checkpoint and end
        stopping = true;
        left.clear();
        pool.signal_all(SIGTERM);
      }
      while (!stopping && pool.running() < static_cast<size_t>(jobs_)) {
        const std::optional<size_t> next = next_launch(left, todo, wanted);
        if (!next) break;
        pool.start(*next, todo[*next].second);
      }
      for (const ChildPool::Done& d : pool.poll(500)) {
        if (stopping && d.result.status != RunStatus::ok) continue;  // interrupted: no record, it continues from its checkpoint
        const Launch& l = todo[d.id].second;
        done(todo[d.id].first, d.result, d.result.status == RunStatus::ok ? read_file(fs::path(l.folder) / "manifest.json") : "");
      }
      tick(pool.running());
    }
  }
  int slots() const override { return jobs_; }
  std::string describe() const override { return std::to_string(jobs_) + (jobs_ == 1 ? " local job" : " local jobs"); }

 private:
  int jobs_;
};

// The sweep's state while it runs: the tables, what is left, and the progress line.
struct Running {
  const SweepSettings& s;
  SweepTables tables;
  std::map<std::string, std::pair<std::string, RunRecord>> recorded;
  int made = 0, failed = 0, resumed = 0, skipped = 0;
  std::set<size_t> in_flight{};  // --skip-failed-cells: the screening runs started and not done

  void write_tables() const {
    write_file_atomic(s.out / "sweep.csv", tables.sweep_csv());
    write_file_atomic(s.out / "summary.csv", tables.summary_csv());
  }

  // The runs of `runs` without a current record are appended to the tables and returned as launches.
  std::vector<std::pair<size_t, Launch>> add(const std::vector<RunSpec>& runs) {
    std::vector<std::pair<size_t, Launch>> todo;
    for (const RunSpec& r : runs) {
      RunRecord record;
      if (auto rec = read_record(s.out, r); rec && (rec->status == RunStatus::ok || !s.retry_failed)) record = *rec;
      else if (auto it = recorded.find(r.folder);
               it != recorded.end() && it->second.first == r.config_hash && (it->second.second.status == RunStatus::ok || !s.retry_failed))
        record = it->second.second;
      tables.runs.push_back(r);
      tables.records.push_back(record);
      if (record.status != RunStatus::pending) continue;
      // A run killed after a checkpoint (checkpoint.* among the sets) continues from it; a damaged
      // checkpoint is kept aside for inspection and its run starts from the beginning.
      const CheckpointStatus ck = checkpoint_status(s.out / r.folder);
      if (!ck.damage.empty() && !s.status_only) {
        const fs::path kept = set_aside_checkpoint(s.out / r.folder);
        std::cerr << "apibrm sweep: " << ck.damage << "; kept as " << kept.string() << ", the run starts again from the beginning\n";
      }
      const bool resume = ck.present && ck.damage.empty() && ck.config_hash == r.config_hash;
      resumed += resume;
      todo.emplace_back(tables.runs.size() - 1, launch_of(s.binary, s.request, r, s.out, s.threads_per_run, s.timeout_s, resume));
    }
    return todo;
  }

  // --skip-failed-cells: a cell with a failed or timed-out screening run cannot be selected (choose()
  // needs every screening run of a cell finished), so its screening runs not yet started are recorded
  // as skipped instead of made, and a run waits while another of its cell is in flight. Without the
  // flag, and for the confirmation, every run starts in its turn.
  Turn turn(size_t i) {
    const RunSpec& run = tables.runs[i];
    if (!s.skip_failed_cells || run.phase != Phase::screen) return Turn::start;
    for (size_t j = 0; j < tables.runs.size(); ++j) {
      const RunSpec& other = tables.runs[j];
      const RunStatus status = tables.records[j].status;
      if (other.phase != Phase::screen || other.cell != run.cell) continue;
      if (in_flight.count(j) > 0) return Turn::wait;
      if (!did_not_finish(status)) continue;
      tables.records[i] = RunRecord{RunStatus::skipped, "not made: seed " + std::to_string(other.seed) + " of this cell " +
                                                   (status == RunStatus::timeout ? "timed out" : "failed") + " (--skip-failed-cells)"};
      ++skipped;
      write_tables();
      return Turn::skip;
    }
    in_flight.insert(i);
    return Turn::start;
  }

  // With --skip-failed-cells the screening runs are launched seed by seed across the cells, so that a
  // cell that fails shows it at its first seed and makes no more.
  void order_by_seed(std::vector<std::pair<size_t, Launch>>& todo) const {
    if (!s.skip_failed_cells) return;
    std::map<long, size_t> position;
    for (const long seed : s.request.seeds) position.emplace(seed, position.size());
    const auto key = [&](const std::pair<size_t, Launch>& p) {
      const RunSpec& r = tables.runs[p.first];
      return std::make_pair(r.phase == Phase::screen ? position.at(r.seed) : 0, p.first);
    };
    std::sort(todo.begin(), todo.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  }

  void execute(std::vector<std::pair<size_t, Launch>> todo, Executor& ex, const std::string& phase) {
    if (s.status_only) return;
    write_tables();
    if (todo.empty()) return;
    order_by_seed(todo);
    ProgressBar bar(static_cast<long>(todo.size()));
    const auto t0 = std::chrono::steady_clock::now();
    size_t done = 0, bad = 0, passed = 0;  // done: made or skipped; passed: skipped
    const auto line = [&](size_t running) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::string eta = "";
      if (done > passed) {  // the time per run made, times the runs left
        const double left = elapsed / static_cast<double>(done - passed) * static_cast<double>(todo.size() - done);
        eta = ", about " + (left < 90 ? fmt(std::round(left)) + " s" : left < 5400 ? fmt(std::round(left / 60)) + " min" : fmt(std::round(left / 360) / 10) + " h") + " left";
      }
      bar.update(static_cast<long>(done), "sweep " + phase + ": " + std::to_string(done) + "/" + std::to_string(todo.size()) + " done, " +
                                              std::to_string(running) + " running, " + std::to_string(bad) + " failed" +
                                              (passed > 0 ? ", " + std::to_string(passed) + " skipped" : "") + eta);
    };
    const auto want = [&](size_t i) {
      const Turn t = turn(i);
      done += t == Turn::skip;
      passed += t == Turn::skip;
      return t;
    };
    ex.run(todo, want, [&](size_t i, const LaunchResult& lr, const std::string& manifest) {
      RunRecord r;
      if (lr.status == RunStatus::ok) {
        if (auto rec = record_of_manifest(manifest, tables.runs[i].config_hash)) r = *rec;
        else r = RunRecord{RunStatus::failed, "the run's manifest.json does not have the planned config_hash"};
      } else {
        r.status = lr.status;
        r.error = lr.error;
        r.wall_s = lr.wall_s;
      }
      tables.records[i] = r;
      in_flight.erase(i);
      write_failure(s.out, tables.runs[i], r);
      ++done;
      ++made;
      if (r.status != RunStatus::ok) ++bad, ++failed;
      write_tables();
    }, line);
    bar.finish();
    if (const int signal = stop_requested()) {
      write_tables();
      throw Interrupted(signal, "sweep stopped by " + signal_name(signal) + ": the runs in flight were stopped (those with checkpoints wrote one); run the same command to continue");
    }
  }
};

// One sweep at a time on a folder: an flock on OUT/.sweep.lock, released when the sweep ends
// (or dies: the kernel drops the lock with the process).
class FolderLock {
 public:
  explicit FolderLock(const fs::path& out) : fd_(::open((out / ".sweep.lock").c_str(), O_RDWR | O_CREAT, 0644)) {
    if (fd_ < 0) throw InputError("--out " + out.string() + ": cannot create its lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError("--out " + out.string() + ": another apibrm sweep is running on this folder");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

void write_request(const SweepSettings& s, const Executor& ex) {
  nlohmann::json axes = nlohmann::json::array();
  for (const GridAxis& a : s.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  nlohmann::json sel = nlohmann::json::array();
  for (const Selection& x : s.selections) sel.push_back(x.spec);
  const nlohmann::json j = {{"apibrm_version", APIBRM_VERSION}, {"command", s.command_line}, {"config", s.request.config_path},
                            {"set", s.request.base_sets}, {"screen_set", s.request.screen_sets}, {"grid", axes},
                            {"seeds", s.request.seeds}, {"confirm_seeds", s.request.confirm_seeds}, {"select", sel},
                            {"confirm_looks", s.plan.looks}, {"threshold", s.threshold}, {"correction", theory::to_string(s.plan.correction)},
                            {"metric_range", {s.plan.lower, s.plan.upper}}, {"error_rate", s.plan.alpha},
                            {"timeout_s", s.timeout_s}, {"skip_failed_cells", s.skip_failed_cells}, {"threads_per_run", s.threads_per_run}, {"executor", ex.describe()}};
  write_file_atomic(s.out / "sweep.json", j.dump(2) + "\n");
}

}  // namespace

std::unique_ptr<Executor> local_executor(int jobs) { return std::make_unique<LocalExecutor>(jobs); }

std::optional<size_t> next_launch(std::vector<size_t>& left, const std::vector<std::pair<size_t, Launch>>& todo,
                                  const Executor::Wanted& wanted) {
  for (auto it = left.begin(); it != left.end();) {
    const Turn t = wanted(todo[*it].first);
    if (t == Turn::wait) {
      ++it;
      continue;
    }
    const size_t pos = *it;
    it = left.erase(it);
    if (t == Turn::start) return pos;
  }
  return std::nullopt;
}

namespace {

// The confirmation runs of the chosen cells: every seed at once, or (--confirm-looks) the seeds of
// one look at a time for the cells with a selection still pending after the look before.
void confirm_chosen(Running& st, const SweepSettings& s, Executor& executor, const std::vector<size_t>& cells, std::vector<Chosen>& chosen) {
  const std::vector<long>& seeds = s.request.confirm_seeds;
  const std::vector<int>& looks = s.plan.looks;
  if (looks.empty()) {
    std::vector<RunSpec> confirm;
    for (const size_t c : cells)
      for (const long seed : seeds) confirm.push_back(make_run(s.request, Phase::confirm, c, seed));
    st.execute(st.add(confirm), executor, "confirmation");
    return;
  }
  std::set<size_t> open(cells.begin(), cells.end());
  size_t from = 0;
  for (size_t k = 0; k < looks.size() && !open.empty(); ++k) {
    std::vector<RunSpec> batch;
    for (const size_t c : open)
      for (size_t i = from; i < static_cast<size_t>(looks[k]); ++i) batch.push_back(make_run(s.request, Phase::confirm, c, seeds[i]));
    st.execute(st.add(batch), executor, "confirmation, look " + std::to_string(k + 1) + "/" + std::to_string(looks.size()));
    from = static_cast<size_t>(looks[k]);
    open.clear();
    for (Chosen& c : chosen) {
      if (!c.cell) continue;
      judge_sequentially(st.tables, s.plan, s.threshold, c);
      if (c.verdict && c.verdict->pending) open.insert(*c.cell);
    }
  }
}

}  // namespace

SweepResult run_sweep(const SweepSettings& s, Executor& executor) {
  for (const long seed : s.request.confirm_seeds)
    if (std::find(s.request.seeds.begin(), s.request.seeds.end(), seed) != s.request.seeds.end())
      throw ConfigError("--confirm-seeds: seed " + std::to_string(seed) + " is also a screening seed (a selection is confirmed on other seeds)");
  if (!s.selections.empty() && s.request.confirm_seeds.empty()) throw ConfigError("--select needs --confirm-seeds (the seeds that judge the chosen cell)");
  if (!s.plan.looks.empty() && s.request.confirm_seeds.size() < static_cast<size_t>(s.plan.looks.back()))
    throw ConfigError("--confirm-looks: the last look needs " + std::to_string(s.plan.looks.back()) + " seeds, --confirm-seeds gives " +
                      std::to_string(s.request.confirm_seeds.size()));
  const std::vector<RunSpec> screening = screening_runs(s.request);  // validates every run's config first
  std::optional<FolderLock> lock;
  if (!s.status_only) {
    io::make_folder(s.out, true);
    lock.emplace(s.out);
    write_request(s, executor);
  }
  Running st{s, SweepTables{&s.request, {}, {}, {}}, recorded_rows(s.out / "sweep.csv")};
  for (const GridAxis& a : s.axes) st.tables.axis_keys.push_back(a.key);
  st.execute(st.add(screening), executor, "screening");
  SweepResult out;
  std::vector<size_t> cells;
  for (const Selection& sel : s.selections) {
    out.chosen.push_back(choose(st.tables, sel));
    if (out.chosen.back().cell && std::find(cells.begin(), cells.end(), *out.chosen.back().cell) == cells.end())
      cells.push_back(*out.chosen.back().cell);
  }
  for (size_t i = 0; i < out.chosen.size(); ++i) out.chosen[i].selection = &s.selections[i];
  confirm_chosen(st, s, executor, cells, out.chosen);
  if (!s.selections.empty() && !s.status_only) write_file_atomic(s.out / "selection.csv", selection_csv(st.tables, out.chosen));
  out.tables = std::move(st.tables);
  out.made = st.made;
  out.failed = st.failed;
  out.resumed = st.resumed;
  out.skipped = st.skipped;
  return out;
}

}  // namespace apibrm::experiments
