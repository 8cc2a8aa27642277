// `apibrm evaluate MODEL`: re-scores a saved model (model.json, linear_model.json or fqi_model.json,
// experiments/saved_q.h) on the evaluation grid, by default
// with the run's own evaluation settings, seed and evaluation point, so that it reproduces the run's
// evaluation.csv byte for byte.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/command.h"
#include "app/config_flags.h"
#include "config/evaluation_settings.h"
#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/continuous_outputs.h"
#include "experiments/run_folder.h"
#include "experiments/run_results.h"
#include "experiments/saved_q.h"

namespace apibrm::app {

namespace {

int evaluate(const Args& args) {
  if (args.positional().empty()) throw ConfigError("evaluate: missing MODEL (a model.json, linear_model.json or fqi_model.json that apibrm run wrote)");
  experiments::SavedQ model = experiments::read_saved_q(args.positional());
  for (const std::string& kv : args.all("--set")) {
    if (kv.rfind("evaluation.", 0) != 0) throw ConfigError("--set " + kv + ": apibrm evaluate changes evaluation.* keys only");
    model.config.set(kv);
  }
  const long seed = args.given("--seed") ? args.integer("--seed") : model.seed;
  require_option(seed >= 0, "seed", static_cast<double>(seed), ">= 0");
  const std::string stem = std::filesystem::path(args.positional()).parent_path().filename().string();
  const std::filesystem::path target = args.given("--out") ? experiments::output_path("--out", args.text("--out"))
                                                           : experiments::RunFolder::first_free(std::filesystem::path("runs") / ("evaluate-" + stem));
  experiments::RunFolder folder(target, args.on("--overwrite"));  // before the evaluation: a bad --out fails first
  const Domain& domain = *model.setup.domain;
  const ContinuousSettings cs = continuous_settings(model.config, domain);
  const EvaluationResult ev = evaluate_policy(domain, GreedyPolicy(model.q, domain.num_actions()), cs.eval,
                                              {static_cast<std::uint64_t>(seed), model.evaluation_point});
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "evaluate";
  manifest["model"] = args.positional();
  manifest[experiments::result_fields().algorithm.name] = model.algorithm;
  manifest["config"] = model.config.to_json();
  manifest[result_docs().config_hash.name] = model.config.hash();
  manifest[result_docs().seed.name] = seed;
  manifest["evaluation_point"] = model.evaluation_point;
  nlohmann::json results;
  experiments::put_evaluation(results, ev);
  experiments::put(results, experiments::result_fields().evaluation_states, cs.eval.initial_states.size());
  manifest["results"] = results;
  manifest["files"] = {"evaluation.csv"};
  folder.write("evaluation.csv", experiments::evaluation_csv(domain, ev));
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  std::cout << "apibrm evaluate: " << args.positional() << " — " << domain.name() << ", seed " << seed << ", "
            << cs.eval.initial_states.size() << " initial states x " << cs.eval.runs_per_state << " runs (cap " << cs.eval.max_steps
            << " steps)\n  result: score " << fmt(ev.score) << ", balancing steps " << fmt(ev.mean_steps) << ", survived "
            << fmt(ev.survived_fraction) << ", goal " << fmt(ev.goal_fraction) << "\n  wrote " << target.string()
            << "/ (evaluation.csv, manifest.json)\n";
  return 0;
}

const RegisterCommand registered({
    "evaluate",
    "re-score a saved model (model.json, linear_model.json, fqi_model.json) on the evaluation grid; by default it reproduces the run's evaluation.csv",
    "MODEL",
    {{"--set", "evaluation.KEY=VALUE", "", "change the evaluation (grid, runs, cap)", true},
     {"--seed", "N", "the run's", "the seed of the evaluation episodes"},
     out_flag("runs/evaluate-<run folder>"),
     overwrite_flag(),
     threads_flag()},
    "Every evaluation episode draws from its own stream, derived from the seed, the evaluation point recorded in the "
    "model, the initial state and the run index, so the same model and settings give the same evaluation.csv. A model "
    "of another format version, or whose config hash does not match its config, is refused. A linear_model.json's basis is "
    "rebuilt from its config; an fqi_model.json's trees are re-grown from the transitions.csv beside it (they must have the "
    "recorded number of nodes). Writes evaluation.csv and manifest.json.",
    evaluate,
});

}  // namespace

}  // namespace apibrm::app
