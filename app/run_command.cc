// `apibrm run [CONFIG.toml]`: one experiment (Method-1, -2 or -3 of thesis §5.4) from a config,
// written atomically into a run folder.
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"
#include "config/baseline_options.h"
#include "experiments/baseline_experiment.h"
#include "experiments/baseline_online_experiment.h"
#include "experiments/offline_experiment.h"
#include "experiments/online_experiment.h"
#include "experiments/run_folder.h"

namespace apibrm::app {

namespace {

using experiments::RunOutput;

std::filesystem::path run_target(const Args& args, const Config& config) {
  if (args.given("--out")) return args.text("--out");
  const std::string name = config.string("experiment.name") + "-seed" + std::to_string(config.integer("experiment.seed"));
  return experiments::RunFolder::first_free(std::filesystem::path("runs") / name);
}

int run(const Args& args) {
  Config config = config_of(args, true);
  // Validate and compute everything first: bad input leaves nothing behind.
  const std::string method = config.string("experiment.method");
  if (method != "offline" && method != "online" && method != "growth")
    throw ConfigError("experiment.method = \"" + method +
                      "\": must be \"offline\" (Method-1), \"online\" (Method-2) or \"growth\" (Method-3)");
  const bool baseline = algorithm_of(config) != Algorithm::api_brm;
  const RunOutput output = baseline ? (method == "offline" ? experiments::run_baseline_experiment(config)
                                                           : experiments::run_baseline_online_experiment(config))
                           : method == "offline" ? experiments::run_offline_experiment(config)
                                                 : experiments::run_online_experiment(config);
  const std::filesystem::path target = run_target(args, config);
  experiments::RunFolder folder(target, args.on("--overwrite"));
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

const RegisterCommand registered({
    "run",
    "run one experiment from a config (default: offline API-BRMe on the thesis' 8-state chain walk)",
    "[CONFIG.toml]",
    {config_set_flag(),
     seed_flag(),
     out_flag("runs/<experiment.name>-seed<N>"),
     overwrite_flag(),
     threads_flag()},
    "experiment.algorithm chooses the learner (api_brm, or the baselines lspi, lsbrm, fqi_extra_trees, q_learning); experiment.method chooses the data regime: offline (Method-1: Algorithm 1 on random episodes), online "
    "(Method-2: Algorithm 3) or growth (Method-3). Writes q_values.csv and iterations.csv or learning_curve.csv on "
    "finite domains, the evaluation tables on continuous ones, and manifest.json; the folder appears at once when the "
    "run has finished (docs/REFERENCE.md, 'Output files').",
    run,
});

}  // namespace

}  // namespace apibrm::app
