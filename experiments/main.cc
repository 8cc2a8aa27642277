// The `apibrm` command line (DESIGN.md §6).
//   apibrm run [CONFIG] [--out DIR] [--seed N] [--set key=value]... [--overwrite]
//   apibrm svr FILE [LIBSVM flags] [--model OUT]
//   apibrm simulate DOMAIN ...; apibrm check NAME ...
// Exit codes: 0 ok, 2 bad input (one line on stderr naming what is wrong), 1 internal failure.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "experiments/check_command.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "experiments/online_experiment.h"
#include "experiments/run_folder.h"
#include "experiments/simulate_command.h"
#include "experiments/svr_command.h"

namespace {

using namespace apibrm;
using namespace apibrm::experiments;

const char* kUsage =
    "usage: apibrm run [CONFIG.toml] [--out DIR] [--seed N] [--set key=value]... [--overwrite]\n"
    "       apibrm svr FILE [-s 3] [-t 0|2|4] [-c C] [-p eps] [-g gamma] [-e tol] [-h 0|1] [-m MB] [--model OUT]\n"
    "       apibrm simulate DOMAIN --state x,y,... --actions i,j,... [--seed N] [--set param=value]...\n"
    "       apibrm check mixing --input PATH.csv [--columns a,b] [--max-lag L] [--memory d] [--bins k] [--bootstrap B] [--seed N] [--out DIR] [--overwrite]\n"
    "       apibrm check mixing-calibration [--max-n N] [--seed N]\n"
    "  run with no CONFIG runs the default experiment: offline API-BRMe on the thesis' 8-state chain walk.\n";

int run_command(const std::vector<std::string>& args) {
  std::string config_path, out;
  std::vector<std::string> sets;
  std::string seed;
  bool overwrite = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const std::string& flag) -> std::string {
      if (i + 1 >= args.size()) throw ConfigError(flag + ": missing value");
      return args[++i];
    };
    if (a == "--out") out = value(a);
    else if (a == "--seed") seed = value(a);
    else if (a == "--set") sets.push_back(value(a));
    else if (a.rfind("--set=", 0) == 0) sets.push_back(a.substr(6));
    else if (a == "--overwrite") overwrite = true;
    else if (!a.empty() && a[0] == '-') throw ConfigError(a + ": unknown option of 'apibrm run' (known: --out, --seed, --set, --overwrite)");
    else if (config_path.empty()) config_path = a;
    else throw ConfigError(a + ": only one config file is accepted");
  }
  Config config = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const auto& s : sets) config.set(s);
  if (!seed.empty()) config.set("experiment.seed=" + seed);
  // Validate and compute everything first: bad input leaves nothing behind.
  const std::string method = config.string("experiment.method");
  if (method != "offline" && method != "online" && method != "growth")
    throw ConfigError("experiment.method = \"" + method + "\": must be \"offline\" (Method-1), \"online\" (Method-2) or \"growth\" (Method-3)");
  RunOutput output = method == "offline" ? run_offline_experiment(config) : run_online_experiment(config);
  const std::filesystem::path target =
      out.empty() ? RunFolder::first_free(std::filesystem::path("runs") /
                                          (config.string("experiment.name") + "-seed" + std::to_string(config.integer("experiment.seed"))))
                  : std::filesystem::path(out);
  RunFolder folder(target, overwrite);
  for (const auto& [name, content] : output.files) folder.write(name, content);
  folder.commit();
  std::cout << output.summary << "  wrote " << target.string() << "/ (";
  bool first = true;
  for (const auto& [name, content] : output.files) {
    std::cout << (first ? "" : ", ") << name;
    first = false;
  }
  std::cout << ")\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "run") return run_command(args);
    if (cmd == "svr") return svr_command(args);
    if (cmd == "simulate") return simulate_command(args);
    if (cmd == "check") return check_command(args);
    std::cerr << "apibrm: unknown command '" << cmd << "' (known: run, svr, simulate, check; see apibrm --help)\n";
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << "apibrm: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "apibrm: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "apibrm: internal error: " << e.what() << "\n";
    return 1;
  }
}
