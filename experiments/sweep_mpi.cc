// `apibrm sweep` under mpirun (Boost.MPI over OpenMPI): rank 0 plans, schedules and writes the
// tables; every other rank makes one run at a time (a child `apibrm run`, as the local pool does)
// and sends back its status and manifest.json, so rank 0 needs no view of the workers' disks. The
// run folders are written where each worker runs: put --out on a shared file system for a resumed
// sweep to find them (without one, the recorded sweep.csv rows still count as done).
// Built when CMake finds Boost.MPI (APIBRM_HAVE_MPI); otherwise mpi_rank() is -1.
#include <cstdlib>

#include "experiments/run_folder.h"
#include "experiments/run_results.h"
#include "experiments/sweep.h"
#include "experiments/sweep_columns.h"

#ifdef APIBRM_HAVE_MPI
#include <chrono>
#include <numeric>
#include <thread>

#include <boost/mpi.hpp>
#include <nlohmann/json.hpp>
#endif

namespace apibrm::experiments {

#ifdef APIBRM_HAVE_MPI

namespace mpi = boost::mpi;

namespace {

enum Tag { task = 1, result = 2, stop = 3 };

struct World {
  mpi::environment env;
  mpi::communicator comm;
};

World* world() {
  static World* w = nullptr;
  static bool tried = false;
  if (!tried) {
    tried = true;
    // Only a process started by mpirun starts MPI: a plain `apibrm sweep` stays a local pool.
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_SIZE")) {
      static World instance;
      w = &instance;
    }
  }
  return w;
}

class MpiExecutor : public Executor {
 public:
  explicit MpiExecutor(World& w) : w_(w) {}
  ~MpiExecutor() override {
    for (int r = 1; r < w_.comm.size(); ++r) w_.comm.send(r, stop, std::string());
  }
  void run(const std::vector<std::pair<size_t, Launch>>& todo, const Wanted& wanted, const Done& done,
           const std::function<void(size_t)>& tick) override {
    std::vector<long> busy(static_cast<size_t>(w_.comm.size()), -1);  // the todo index on each rank
    std::vector<size_t> left(todo.size());
    std::iota(left.begin(), left.end(), size_t{0});
    size_t running = 0;
    while (!left.empty() || running > 0) {
      for (int r = 1; r < w_.comm.size() && !left.empty(); ++r)
        if (busy[static_cast<size_t>(r)] < 0) {
          const std::optional<size_t> next = next_launch(left, todo, wanted);
          if (!next) break;
          const Launch& l = todo[*next].second;
          w_.comm.send(r, task, nlohmann::json{{"argv", l.argv}, {sweep_docs().folder.name, l.folder}, {"timeout_s", l.timeout_s}}.dump());
          busy[static_cast<size_t>(r)] = static_cast<long>(*next);
          ++running;
        }
      if (auto st = w_.comm.iprobe(mpi::any_source, result)) {
        std::string text;
        w_.comm.recv(st->source(), result, text);
        const nlohmann::json j = nlohmann::json::parse(text);
        const size_t i = static_cast<size_t>(busy[static_cast<size_t>(st->source())]);
        busy[static_cast<size_t>(st->source())] = -1;
        --running;
        done(todo[i].first, LaunchResult{parse_run_status(j[sweep_docs().status.name], "an MPI worker's message"), j[sweep_docs().error.name], j[timing_fields().wall_s.name]}, j["manifest"]);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      tick(running);
    }
  }
  int slots() const override { return w_.comm.size() - 1; }
  std::string describe() const override {
    return std::to_string(w_.comm.size()) + " MPI ranks (" + std::to_string(w_.comm.size() - 1) + " workers)";
  }

 private:
  World& w_;
};

}  // namespace

int mpi_rank() { return world() ? world()->comm.rank() : -1; }

std::unique_ptr<Executor> mpi_executor() {
  World* w = world();
  if (!w || w->comm.size() < 2) return local_executor(1);  // mpirun -np 1: rank 0 runs them itself
  return std::make_unique<MpiExecutor>(*w);
}

void serve_mpi_worker() {
  World& w = *world();
  for (;;) {
    std::string text;
    const mpi::status st = w.comm.recv(0, mpi::any_tag, text);
    if (st.tag() == stop) return;
    const nlohmann::json j = nlohmann::json::parse(text);
    Launch l{j["argv"].get<std::vector<std::string>>(), j[sweep_docs().folder.name], j["timeout_s"]};
    const LaunchResult r = run_launch(l);
    const std::string manifest = r.status == RunStatus::ok ? read_file(std::filesystem::path(l.folder) / "manifest.json") : "";
    w.comm.send(0, result, nlohmann::json{{sweep_docs().status.name, to_string(r.status)}, {sweep_docs().error.name, r.error}, {timing_fields().wall_s.name, r.wall_s}, {"manifest", manifest}}.dump());
  }
}

#else

int mpi_rank() { return -1; }
std::unique_ptr<Executor> mpi_executor() { return local_executor(1); }
void serve_mpi_worker() {}

#endif

}  // namespace apibrm::experiments
