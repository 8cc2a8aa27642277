// The `apibrm` command line: dispatches to the command table (app/command.h).
//   apibrm COMMAND [arguments]; apibrm check NAME [arguments]; apibrm help [COMMAND]; apibrm --help;
//   apibrm --version
// Exit codes (docs/REFERENCE.md, "Durability"): 0 ok; 2 bad input or an output that cannot be
// written (one line on stderr naming what is wrong); 1 a numerical failure (a non-finite value,
// core/error.h), out of memory or an internal error; 3 a sweep that finished with failed runs;
// 128 + N a checkpointed run or a sweep stopped by signal N (SIGTERM 143, SIGINT 130) at a safe point.
#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/check_common.h"
#include "app/command.h"
#include "app/exit_codes.h"
#include "app/reference.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"

namespace {

using namespace apibrm;
using namespace apibrm::app;

// "check rate ..." → the command "check rate"; "run ..." → "run". Erases the name from args.
const Command& take_command(std::vector<std::string>& args) {
  if (args.size() >= 2)
    if (const Command* c = find_command(args[0] + " " + args[1])) {
      args.erase(args.begin(), args.begin() + 2);
      return *c;
    }
  if (const Command* c = find_command(args[0])) {
    args.erase(args.begin());
    return *c;
  }
  if (args[0] == "check") {
    const std::string what = args.size() >= 2 ? "check " + args[1] + ": unknown check" : "check: missing NAME";
    throw ConfigError(what + " (see apibrm help check)");
  }
  throw ConfigError("unknown command '" + args[0] + "' (see apibrm --help)");
}

int help(const std::vector<std::string>& args) {
  std::string name;
  for (size_t i = 1; i < args.size(); ++i) name += (name.empty() ? "" : " ") + args[i];
  if (name.empty()) std::cout << overview_help();
  else if (name == "check") std::cout << overview_help("check");
  else if (name == "--markdown") std::cout << reference_markdown();
  else if (name == "--markdown-outputs") std::cout << outputs_markdown();
  else if (const Command* c = find_command(name)) std::cout << command_help(*c);
  else throw ConfigError("help " + name + ": unknown command (see apibrm --help)");
  return 0;
}

// --threads N, for the commands that have it (app/config_flags.h): the thread count of core/parallel.h.
void apply_threads(const Command& c, const Args& args) {
  for (const Flag& f : c.flags)
    if (f.name == "--threads") {
      const long n = args.integer("--threads");
      if (n < 0 || n > limits::kMaxThreads)
        throw ConfigError("--threads " + std::to_string(n) + ": must be between 0 (every core) and " + std::to_string(limits::kMaxThreads));
      set_threads(static_cast<int>(n));
    }
}

int dispatch(std::vector<std::string> args) {
  if (args.empty()) {
    std::cerr << overview_help();
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") return help(args);
  if (args[0] == "--version" && args.size() == 1) {
    std::cout << "apibrm " << APIBRM_VERSION << "\n";
    return 0;
  }
  const Command& c = take_command(args);
  if (c.raw_flags) return c.run(Args(args));
  const Args parsed(c.name, c.flags, c.positional, args);
  if (parsed.help()) {
    std::cout << command_help(c);
    return 0;
  }
  apply_threads(c, parsed);
  if (c.name.rfind("check ", 0) == 0) probe_check_folder(parsed);
  return c.run(parsed);
}

}  // namespace

// Every output on stdout is checked: a full disk or a closed file is exit code 2, not a cut CSV with 0.
int checked_stdout(int code) {
  std::cout.flush();
  if (std::cout.good()) return code;
  std::cerr << "apibrm: standard output: write failed (" << std::strerror(errno) << "); what it shows is incomplete\n";
  return code == 0 ? 2 : code;
}

int main(int argc, char** argv) {
  try {
    return checked_stdout(dispatch(std::vector<std::string>(argv + 1, argv + argc)));
  } catch (...) {
    return checked_stdout(report_error(std::current_exception(), std::cerr));
  }
}
