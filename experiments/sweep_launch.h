// How `apibrm sweep` makes a run: a child process `apibrm run CONFIG --set ... --seed S --out
// FOLDER --overwrite --threads T`, so a run folder of a sweep is byte for byte the one `apibrm run`
// writes (timings aside). Its stdout and stderr go to FOLDER.log; it dies with the sweep
// (PR_SET_PDEATHSIG), so a killed sweep leaves no orphan writing into its folder. A run longer
// than the timeout is killed and recorded as "timeout".
//   ChildPool   up to N children at a time (the local pool, --jobs N);
//   run_launch  one child to its end (an MPI worker).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

#include "experiments/run_status.h"
#include "experiments/sweep_plan.h"

namespace apibrm::experiments {

struct Launch {
  std::vector<std::string> argv;  // the apibrm binary, "run", CONFIG, flags
  std::string folder;             // the run folder (absolute)
  double timeout_s = 0.0;         // 0: none
};

struct LaunchResult {
  RunStatus status = RunStatus::failed;  // ok, failed or timeout
  std::string error;   // the run's last line on stderr, with its exit code
  double wall_s = 0.0;
};

// The launch of a planned run under the sweep folder out, each run on `threads` threads; with
// resume, `apibrm run --resume FOLDER` continues it from FOLDER.checkpoint.
Launch launch_of(const std::string& binary, const SweepRequest& q, const RunSpec& r, const std::filesystem::path& out, int threads,
                 double timeout_s, bool resume = false);
// This executable (/proc/self/exe).
std::string self_binary();

class ChildPool {
 public:
  struct Done {
    size_t id;
    LaunchResult result;
  };
  // Starts a child for launch (the caller keeps at most its slots busy).
  void start(size_t id, const Launch& launch);
  // Waits up to wait_ms for children to end (killing those past their timeout) and returns them.
  std::vector<Done> poll(int wait_ms);
  size_t running() const { return children_.size(); }
  // Sends signal to every running child (a sweep asked to stop passes SIGTERM on).
  void signal_all(int signal) const;

 private:
  struct Child {
    size_t id;
    pid_t pid;
    Launch launch;
    std::chrono::steady_clock::time_point start;
    bool killed = false;
  };
  std::vector<Child> children_;
};

// Runs one launch to its end (blocking).
LaunchResult run_launch(const Launch& launch);

}  // namespace apibrm::experiments
