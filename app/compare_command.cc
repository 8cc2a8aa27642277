// `apibrm compare [CONFIG.toml]`: API-BRMε and the baselines on one config, the seeds side by side
// on --threads threads, on the same data, scored the same way (experiments/comparison.h), written
// atomically into one folder.
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "app/config_flags.h"
#include "core/text.h"
#include "experiments/comparison.h"
#include "experiments/run_folder.h"

namespace apibrm::app {

namespace {

int compare(const Args& args) {
  experiments::ComparisonRequest q{config_of(args), experiments::parse_algorithms(args.text("--algorithms")), experiments::parse_seeds(args.text("--seeds"))};
  const std::filesystem::path target =
      args.given("--out") ? experiments::output_path("--out", args.text("--out"))
                          : experiments::RunFolder::first_free(std::filesystem::path("runs") / ("compare-" + q.config.string("experiment.name")));
  // The folder first: an existing --out is refused before any run, not after all of them.
  experiments::RunFolder folder(target, args.on("--overwrite"));
  const experiments::RunOutput out = experiments::run_comparison(q, [](const std::string& line) { std::cerr << line << "\n"; });
  for (const auto& [name, content] : out.files) folder.write(name, content);
  folder.commit();
  std::cout << out.summary << "\nwrote " << target.string() << "/ (comparison.csv, summary.md, manifest.json, data/, runs/)\n";
  return 0;
}

const RegisterCommand registered({
    "compare",
    "API-BRMe against the baselines on one config: the same data per seed, the same scoring, comparison.csv and a summary",
    "[CONFIG.toml]",
    {{"--algorithms", "A,B,...", "api_brm,lspi,fqi_extra_trees", "the learners, in the order of the tables (experiment.algorithm values)"},
     {"--seeds", "LIST", "1-10", "the seeds: ranges and lists like 1-10 or 1,3,5-7"},
     config_set_flag(),
     out_flag("runs/compare-<experiment.name>"),
     overwrite_flag(),
     threads_flag()},
    "Every offline learner of a seed learns from the same data (Method-1's episodes of that seed, or sampling.transitions); "
    "on an online config lspi and q_learning run online, lsbrm and fqi_extra_trees offline on its sampling.* data; api_brm runs the config's method. Writes "
    "comparison.csv (one row per run; learning_s is the only column that changes between identical runs), summary.md (means "
    "with 95 % intervals), data/seed-S.transitions.csv and every run's files under runs/ALGORITHM-seedS/. The seeds run "
    "side by side, one per thread; the files do not depend on --threads.",
    compare,
});

}  // namespace

}  // namespace apibrm::app
