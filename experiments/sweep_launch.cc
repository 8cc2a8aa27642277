#include "experiments/sweep_launch.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "experiments/durable_io.h"

extern char** environ;

namespace apibrm::experiments {

namespace fs = std::filesystem;

namespace {

std::string log_of(const Launch& l) { return l.folder + ".log"; }

// The last non-empty line of the child's log: its error message.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

LaunchResult result_of(int status, bool killed, const Launch& l, double wall_s) {
  LaunchResult r;
  r.wall_s = wall_s;
  if (killed) {
    r.status = RunStatus::timeout;
    r.error = "timeout: killed after " + std::to_string(static_cast<long>(l.timeout_s)) + " s";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(fs::path(l.folder) / "manifest.json")) {
    r.status = RunStatus::ok;
  } else {
    r.status = RunStatus::failed;
    const std::string code = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                               : "signal " + std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.error = code + ": " + last_line(log_of(l));
  }
  return r;
}

pid_t spawn(const Launch& l) {
  const fs::path folder(l.folder);
  io::make_folder(folder.parent_path(), true);
  // Everything the child needs is built before fork: after it, only async-signal-safe calls.
  std::vector<char*> argv;
  for (const std::string& a : l.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_text = {"APIBRM_NO_PROGRESS=1"};
  // The I/O fault hook (durable_io.h) counts the sweep's own operations: its runs do not inherit it.
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "APIBRM_NO_PROGRESS=", 19) != 0 && std::strncmp(*e, "APIBRM_PROGRESS=", 16) != 0 &&
        std::strncmp(*e, "APIBRM_TEST_FAIL_IO=", 20) != 0 && std::strncmp(*e, "APIBRM_TEST_CRASH_IO=", 21) != 0 &&
        std::strncmp(*e, "APIBRM_TEST_COUNT_IO=", 21) != 0)
      env_text.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string log = log_of(l);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("apibrm sweep: fork failed: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the sweep died between fork and prctl
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

std::string self_binary() { return fs::read_symlink("/proc/self/exe").string(); }

Launch launch_of(const std::string& binary, const SweepRequest& q, const RunSpec& r, const fs::path& out, int threads, double timeout_s,
                 bool resume) {
  Launch l;
  l.timeout_s = timeout_s;
  l.folder = (out / r.folder).string();
  if (resume) {
    l.argv = {binary, "run", "--resume", l.folder, "--threads", std::to_string(threads)};
    return l;
  }
  l.argv = {binary, "run"};
  if (!q.config_path.empty()) l.argv.push_back(q.config_path);
  for (const std::string& s : r.sets) {
    l.argv.push_back("--set");
    l.argv.push_back(s);
  }
  for (const std::string& a : {std::string("--seed"), std::to_string(r.seed), std::string("--out"), l.folder, std::string("--overwrite"),
                               std::string("--threads"), std::to_string(threads)})
    l.argv.push_back(a);
  return l;
}

void ChildPool::signal_all(int signal) const {
  for (const Child& c : children_) ::kill(c.pid, signal);
}

void ChildPool::start(size_t id, const Launch& launch) {
  const pid_t pid = spawn(launch);
  children_.push_back({id, pid, launch, std::chrono::steady_clock::now()});
}

std::vector<ChildPool::Done> ChildPool::poll(int wait_ms) {
  std::vector<Done> done;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
  while (done.empty()) {
    const auto now = std::chrono::steady_clock::now();
    for (size_t i = 0; i < children_.size();) {
      Child& c = children_[i];
      const double age = std::chrono::duration<double>(now - c.start).count();
      if (c.launch.timeout_s > 0 && age > c.launch.timeout_s && !c.killed) {
        ::kill(c.pid, SIGKILL);
        c.killed = true;
      }
      int status = 0;
      if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
        done.push_back({c.id, result_of(status, c.killed, c.launch, age)});
        children_.erase(children_.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    if (!done.empty() || children_.empty() || std::chrono::steady_clock::now() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done;
}

LaunchResult run_launch(const Launch& launch) {
  ChildPool pool;
  pool.start(0, launch);
  for (;;) {
    std::vector<ChildPool::Done> d = pool.poll(1000);
    if (!d.empty()) return d.front().result;
  }
}

}  // namespace apibrm::experiments
