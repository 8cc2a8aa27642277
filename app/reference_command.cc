// `apibrm reference CONFIG`: a reference controller for the config's domain (grid value iteration
// or LQR, theory_checks/reference_controllers.h), scored exactly as a run scores its Q̂: the same
// grid, runs, caps, actions and per-episode streams (seed, evaluation point 0), and the same
// trajectory.csv. A reference, not a bound.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "app/config_flags.h"
#include "config/evaluation_settings.h"
#include "core/domains/registry.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/continuous_outputs.h"
#include "experiments/run_folder.h"
#include "experiments/run_results.h"
#include "theory_checks/reference_controllers.h"

namespace apibrm::app {

namespace {

std::vector<int> node_counts(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || end != item.c_str() + item.size() || v < 2 || v > 100000)
      throw ConfigError("--nodes " + text + ": '" + item + "' is not an integer in [2, 100000]");
    out.push_back(static_cast<int>(v));
  }
  double nodes = 1.0;
  for (int v : out) nodes *= v;
  if (nodes > static_cast<double>(limits::kMaxGridNodes))
    throw ConfigError("--nodes " + text + ": " + fmt(nodes) + " grid nodes, at most 1e7 (docs/REFERENCE.md, \"Errors, limits and fuzzing\")");
  return out;
}

theory::ReferenceSettings reference_settings(const Args& args) {
  theory::ReferenceSettings s;
  s.kind = theory::parse_reference_kind(args.text("--controller"));
  if (args.given("--nodes")) s.nodes = node_counts(args.text("--nodes"));
  const long draws = args.integer("--draws");
  require_option(draws >= 0 && draws <= 100000, "draws", static_cast<double>(draws), "an integer in [0, 100000]");
  s.draws = static_cast<int>(draws);
  s.lqr_r = args.number("--lqr-r");
  return s;
}

nlohmann::json manifest_of(const Config& config, const theory::ReferenceController& ref, const EvaluationResult& ev,
                           const experiments::TrajectoryResult& traj, double build_s) {
  nlohmann::json m;
  m["apibrm_version"] = APIBRM_VERSION;
  m["command"] = "reference";
  m["config"] = config.to_json();
  m[result_docs().config_hash.name] = config.hash();
  m[result_docs().seed.name] = config.integer("experiment.seed");
  m["controller"] = {{"kind", ref.kind}, {"description", ref.description}, {"iterations", ref.iterations},
                     {"last_change", ref.last_change}, {"build_s", build_s}};
  const experiments::ResultFields& f = experiments::result_fields();
  nlohmann::json results;
  experiments::put_evaluation(results, ev);
  experiments::put(results, f.trajectory_steps, traj.steps);
  experiments::put(results, f.trajectory_terminal, traj.terminal);
  experiments::put(results, f.trajectory_goal, traj.goal);
  m["results"] = results;
  m["files"] = {"evaluation.csv", "trajectory.csv", "policy_grid.csv"};
  return m;
}

int reference(const Args& args) {
  const Config config = config_of(args, true);
  const theory::ReferenceSettings settings = reference_settings(args);
  const std::filesystem::path target =
      args.given("--out") ? experiments::output_path("--out", args.text("--out"))
                          : experiments::RunFolder::first_free(std::filesystem::path("runs") / ("reference-" + config.string("experiment.name")));
  experiments::RunFolder folder(target, args.on("--overwrite"));  // before the controller is built: a bad --out fails first
  const auto t0 = std::chrono::steady_clock::now();
  Rng model_rng(static_cast<std::uint64_t>(config.integer("experiment.seed")) ^ 0x5eed5eedULL);
  const theory::ReferenceController ref = theory::make_reference(config, settings, model_rng);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto domain = make_domain(config.string("domain.name"), config.domain_params());
  const ContinuousSettings cs = continuous_settings(config, *domain);
  const long seed = config.integer("experiment.seed");
  const EvaluationResult ev = evaluate_policy(*domain, GreedyPolicy(ref.q, domain->num_actions()), cs.eval,
                                              {static_cast<std::uint64_t>(seed), 0});
  Rng traj_rng(static_cast<std::uint64_t>(seed) ^ 0x27d4eb2fULL);  // as a run's trajectory.csv
  const auto traj = experiments::greedy_trajectory(*domain, *ref.q, cs.trajectory_start, cs.trajectory_steps, traj_rng);
  folder.write("evaluation.csv", experiments::evaluation_csv(*domain, ev));
  folder.write("trajectory.csv", traj.csv);
  folder.write("policy_grid.csv", experiments::policy_grid_csv(*domain, *ref.q, cs.slice));
  folder.write("manifest.json", manifest_of(config, ref, ev, traj, build_s).dump(2) + "\n");
  folder.commit();
  std::cout << "apibrm reference: " << domain->name() << " — " << ref.description << " (" << ref.iterations << " iterations, "
            << fmt(build_s) << " s)\n  evaluation over " << cs.eval.initial_states.size() << " initial states x " << cs.eval.runs_per_state
            << " runs (cap " << cs.eval.max_steps << " steps), seed " << seed << "\n  trajectory: " << traj.steps << " steps"
            << (traj.goal ? ", reached the goal" : traj.terminal ? ", ended in a terminal state" : ", no terminal state within the cap")
            << "\n  result: score " << fmt(ev.score) << ", balancing steps " << fmt(ev.mean_steps) << "/" << cs.eval.max_steps
            << ", survived " << fmt(ev.survived_fraction) << ", goal " << fmt(ev.goal_fraction) << "\n  wrote " << target.string()
            << "/ (evaluation.csv, trajectory.csv, policy_grid.csv, manifest.json)\n";
  return 0;
}

const RegisterCommand registered({
    "reference",
    "score a reference controller (grid value iteration or LQR) on a config's evaluation grid, as a run scores its Q-hat",
    "CONFIG.toml",
    {{"--controller", "KIND", "auto", "auto (grid_vi on the pendulum and the car, lqr on the cart-pole and the bicycle), grid_vi or lqr"},
     {"--nodes", "N,N,...", "", "grid_vi: nodes per state variable (default: pendulum 121,121; car 201,201)"},
     {"--draws", "M", "0", "grid_vi: next-state draws per node and action (0: 20, or 1 on a noise-free domain)"},
     {"--lqr-r", "R", "0.01", "lqr: the input cost R = r I on the centred action indicator"},
     config_set_flag(),
     seed_flag(),
     out_flag("runs/reference-<experiment.name>"),
     overwrite_flag(),
     threads_flag()},
    "A reference, not a bound: a state the controller recovers from is recoverable, one it does not is 'not shown "
    "recoverable'. grid_vi is value iteration on a regular grid of the raw state with multilinear interpolation "
    "(pendulum [-pi/2, pi/2] x [-6, 6], car [-1, 1] x [-3, 3]); lqr is the infinite-horizon LQR of the noise-free "
    "linearisation at the zero state (cart-pole: theta, theta-dot, x, x-dot; bicycle: omega, omega-dot, theta, "
    "theta-dot, and psi when riding, with its setpoint kept within 0.2 rad of the current heading), cost "
    "diag(1/scale^2), projected onto the domain's actions by a one-step lookahead on the noise-free model. The evaluation uses the config's grid, runs, caps and seed, with the episode streams of a run's final "
    "evaluation, so the numbers stand beside a run's. Writes evaluation.csv, trajectory.csv, policy_grid.csv (the greedy action and V on the slice grid, as a run writes it) and manifest.json.",
    reference,
});

}  // namespace

}  // namespace apibrm::app
