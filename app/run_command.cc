// `apibrm run [CONFIG.toml]`: one experiment (Method-1, -2 or -3 of thesis §5.4) from a config,
// written atomically into a run folder.
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/command.h"
#include "app/config_flags.h"
#include "config/baseline_options.h"
#include "config/learner_options.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "experiments/run_checkpoint.h"
#include "experiments/run_experiment.h"
#include "experiments/run_folder.h"

namespace apibrm::app {

namespace {

using experiments::RunOutput;

std::filesystem::path run_target(const Args& args, const Config& config) {
  if (args.given("--out")) return experiments::output_path("--out", args.text("--out"));
  const std::string name = config.string("experiment.name") + "-seed" + std::to_string(config.integer("experiment.seed"));
  return experiments::RunFolder::first_free(std::filesystem::path("runs") / name);
}

// --resume DIR: the config and the state come from DIR.checkpoint; the run ends where it would have.
experiments::RunCheckpoint resumed(const Args& args, const std::filesystem::path& dir, Config& config) {
  if (!args.positional().empty() || args.given("--set") || args.given("--seed"))
    throw ConfigError("--resume: the config comes from the checkpoint; give no CONFIG.toml, --set or --seed");
  if (std::filesystem::exists(dir / "manifest.json")) throw InputError("--resume " + dir.string() + ": the run has finished (manifest.json exists)");
  experiments::RunCheckpoint c = experiments::read_checkpoint(dir);
  config = Config::from_json(c.config, experiments::checkpoint_path(dir).string());
  if (config.hash() != c.config_hash) throw InputError(experiments::checkpoint_path(dir).string() + ": its config does not match its config_hash");
  return c;
}

bool checkpointed(const Config& config) {
  return experiment_method(config) != Method::offline && algorithm_of(config) == Algorithm::api_brm &&
         experiments::checkpoint_settings(config).on();
}

void print_written(const RunOutput& output, const std::filesystem::path& target) {
  std::cout << output.summary << "  wrote " << target.string() << "/ (";
  bool first = true;
  for (const auto& [name, content] : output.files) {
    std::cout << (first ? "" : ", ") << name;
    first = false;
  }
  std::cout << ")\n";
}

int run(const Args& args) {
  const bool resume = args.given("--resume");
  if (resume && args.given("--out")) throw ConfigError("--resume DIR writes DIR: give no --out");
  Config config = resume ? Config::defaults() : config_of(args, true);
  const std::filesystem::path target = resume ? experiments::output_path("--resume", args.text("--resume")) : run_target(args, config);
  const experiments::RunCheckpoint checkpoint = resume ? resumed(args, target, config) : experiments::RunCheckpoint{};
  const bool checkpoints = checkpointed(config);
  if (checkpoints) experiments::check_checkpoint_name(target);
  // The folder first: an existing, unwritable or misnamed --out is refused before the run, not after it.
  experiments::RunFolder folder(target, resume || args.on("--overwrite"), resume ? "--resume" : "--out");
  std::optional<StopSignals> signals;
  if (checkpoints) signals.emplace();  // SIGTERM, SIGINT: a final checkpoint at the period's end, then exit 128 + signal
  RunOutput output;
  try {
    output = experiments::run_experiment(config, {target, resume ? &checkpoint : nullptr});
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), std::string(e.what()) + " (" + experiments::checkpoint_path(target).string() +
                                      "); continue with: apibrm run --resume " + target.string());
  }
  for (const auto& [name, content] : output.files) folder.write(name, content);
  folder.commit();
  std::error_code ec;
  std::filesystem::remove(experiments::checkpoint_path(target), ec);
  print_written(output, target);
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
     {"--resume", "DIR", "", "continue the run whose --out was DIR from DIR.checkpoint (checkpoint.every_steps or checkpoint.every_s); its files are the uninterrupted run's"},
     threads_flag()},
    "experiment.algorithm chooses the learner (api_brm, or the baselines lspi, lsbrm, fqi_extra_trees, q_learning); experiment.method chooses the data regime: offline (Method-1: Algorithm 1 on random episodes), online "
    "(Method-2: Algorithm 3) or growth (Method-3). Writes q_values.csv and iterations.csv or learning_curve.csv on "
    "finite domains, the evaluation tables on continuous ones, and manifest.json; the folder appears at once when the "
    "run has finished (docs/REFERENCE.md, 'Output files'). With checkpoint.every_steps or checkpoint.every_s an online run "
    "saves its whole state to OUT.checkpoint as it goes; `apibrm run --resume OUT` continues a killed run from it, and SIGTERM "
    "or SIGINT stop it at the end of its policy period after a last checkpoint (exit 143 or 130). --overwrite replaces "
    "only an output folder (one with manifest.json, or an empty one), in one atomic step (docs/REFERENCE.md, 'Durability').",
    run,
});

}  // namespace

}  // namespace apibrm::app
