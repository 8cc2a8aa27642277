// `apibrm figures [--quick] [--only 5.6,...] [--out DIR]`: every Chapter 5 figure and the theory
// figures, redrawn from this project's own runs (paper_figures/README.md). The drawing is Python
// (matplotlib); this command hands over to paper_figures/figures.py with this binary as the one
// that makes the runs a figure needs, so `apibrm figures` and the script are one entry point.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"

namespace apibrm::app {

namespace {

std::string this_binary() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("figures: cannot find this binary's path (/proc/self/exe): " + ec.message());
  return self.string();
}

int figures(const Args& args) {
  const std::filesystem::path figures_dir = std::filesystem::path(APIBRM_SOURCE_DIR) / "paper_figures";
  const std::filesystem::path script = figures_dir / "figures.py";
  if (!std::filesystem::exists(script)) throw InputError("figures: " + script.string() + " does not exist (the source tree this apibrm was built from)");
  const std::string python = args.text("--python");
  std::vector<std::string> argv = {python, script.string(), "--bin", this_binary(), "--out", args.given("--out") ? args.text("--out") : (figures_dir / "out").string(),
                                   "--threads", std::to_string(args.integer("--threads"))};
  if (args.on("--quick")) argv.push_back("--quick");
  if (args.given("--only")) argv.insert(argv.end(), {"--only", args.text("--only")});
  if (args.on("--list")) argv.push_back("--list");
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  execvp(python.c_str(), c_argv.data());
  throw InputError("figures: cannot start " + python + " (" + std::strerror(errno) + "); install python3 and python3-matplotlib");
}

const RegisterCommand registered({
    "figures",
    "redraw every Chapter 5 figure and the theory figures from this project's own runs (PNG and PDF)",
    "",
    {{"--quick", "", "", "small runs (under a minute here), for the test suite and a first look"},
     {"--only", "LIST", "", "the figures to draw (default: all), by thesis number like 5.6,5.7 or theory name like rate,mixing"},
     {"--out", "DIR", "", "where the figures, their sidecars and the runs they need go (default: paper_figures/out of the source tree)"},
     {"--list", "", "", "print the figures with their runs and whether each run is current, then stop"},
     {"--python", "PATH", APIBRM_PYTHON, "the Python 3 that has matplotlib (Debian: python3-matplotlib)"},
     threads_flag()},
    "Each figure reads only the CSV and JSON files that runs write. A run a figure needs is made when its folder is "
    "missing or stale: its manifest has another config_hash than the request resolves to (apibrm config), another "
    "apibrm_version, or it was made by another request. One progress line per run, then the figures: "
    "fig<number>_<name>.png and .pdf, and a sidecar fig<number>_<name>.json naming the run folders, their config hashes, "
    "the checksums of the files read and of every plotted series.",
    figures,
});

}  // namespace

}  // namespace apibrm::app
