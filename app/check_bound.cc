// `apibrm check bound`: Theorem 4.3's error-propagation bound against the measured loss for
// K = 1..max-k on a finite domain (theory_checks/bounds.h) or the circle (theory_checks/circle_bound.h),
// with exact residuals and concentrability.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "config/learner_options.h"
#include "core/error.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/offline_data.h"
#include "experiments/run_results.h"
#include "theory_checks/bound_table.h"
#include "theory_checks/bounds.h"
#include "theory_checks/circle_bound.h"
#include "theory_checks/circle_truth.h"
#include "theory_checks/finite_run.h"

namespace apibrm::app {

namespace {

// The validated config: the flags' config with api.iterations = --max-k, offline, greedy, on a finite
// domain or the circle (whose data must be collected: ν is their law, known exactly).
Config bound_config(const Args& args) {
  const long max_k = args.integer("--max-k");
  require_option(max_k >= 1 && max_k <= 50, "max_k", static_cast<double>(max_k), "in [1, 50]");
  Config config = config_of(args, true);
  config.set("api.iterations=" + std::to_string(max_k));
  if (experiment_method(config) != Method::offline)
    throw ConfigError("experiment.method: 'apibrm check bound' runs offline API-BRMe (\"offline\")");
  if (config.string("api.next_state_policy") != "greedy")
    throw ConfigError("api.next_state_policy: the bound check needs \"greedy\" next-state policies");
  const std::string domain = config.string("domain.name");
  if (domain == "circle") {
    if (!config.string("sampling.transitions").empty())
      throw ConfigError("sampling.transitions: the bound check on the circle needs collected data (nu is their law)");
  } else if (!make_setup(config).domain->tabular()) {
    throw ConfigError("domain.name = \"" + domain + "\": the bound check needs a finite domain or the circle (exact quantities)");
  }
  return config;
}

// The bound for K = 1..max-k, and what the summary says about the run.
struct BoundRun {
  std::vector<theory::BoundCheck> checks;
  double gamma = 0.0, r_max = 1.0;
  long seed = 0;
  std::string about;  // the domain, the data, ρ, ν
};

BoundRun finite_bounds(const Config& config) {
  const theory::FiniteRun run = theory::finite_run(config);
  const TabularMdp& mdp = run.mdp;
  const int na = mdp.num_actions();
  const Vector rho = Vector::Constant(mdp.num_states() * na, 1.0 / static_cast<double>(mdp.num_states() * na));
  BoundRun out{{}, mdp.gamma(), mdp.rewards().cwiseAbs().maxCoeff(), run.setup.seed, {}};
  if (out.r_max == 0) out.r_max = 1;
  for (size_t K = 1; K <= run.q.size(); ++K)
    out.checks.push_back(theory::check_api_bound(mdp, std::vector<Matrix>(run.q.begin(), run.q.begin() + static_cast<long>(K)),
                                                 std::vector<TabularPolicy>(run.pi.begin(), run.pi.begin() + static_cast<long>(K)), rho,
                                                 run.nu, out.r_max));
  out.about = run.setup.domain->name() + ", seed " + std::to_string(run.setup.seed) + ", " + std::to_string(run.data.size()) +
              " transitions; rho uniform, nu the data's state-action distribution";
  return out;
}

// The circle (theory_checks/circle_bound.h): on the grid of 4096 points (more when the reward has
// more than 2047 terms), ρ the initial law, ν the data's law, C_PI along the run's policies.
BoundRun circle_bounds(const Config& config) {
  const Setup setup = make_setup(config);
  const auto& circle = dynamic_cast<const Circle&>(*setup.domain);
  const experiments::OfflineData d = experiments::collect_offline_data(config, circle, setup.seed);
  const ApiBrmResult res = offline_api_brm(d.data, *setup.map, *setup.kernel, circle.discount(), api_options(config, false));
  int N = 4096;
  while (N <= 2 * circle.options().reward_terms) N *= 2;
  const theory::CircleGrid grid(circle, N);
  const theory::CircleIterates it = theory::circle_iterates(grid, res, circle.num_actions());
  const theory::CircleLaws laws{theory::circle_initial_weights(circle, N), theory::circle_data_weights(circle, static_cast<int>(d.steps), N)};
  const Matrix q_star = grid.q_star();
  BoundRun out{{}, circle.discount(), grid.reward().cwiseAbs().maxCoeff(), setup.seed, {}};
  for (size_t K = 1; K <= it.q.size(); ++K)
    out.checks.push_back(theory::check_circle_bound(grid, std::vector<Matrix>(it.q.begin(), it.q.begin() + static_cast<long>(K)),
                                                    std::vector<Matrix>(it.pi.begin(), it.pi.begin() + static_cast<long>(K)), laws, q_star,
                                                    out.r_max));
  out.about = "circle, seed " + std::to_string(setup.seed) + ", " + experiments::describe(d) + "; on a grid of " + std::to_string(N) +
              " points, rho the initial law, nu the data's law, C_PI along the run's policies (a lower bound of the sup: " +
              "'holds' is decisive, 'FAILS' in the FMS form leaves the theorem undecided)";
  return out;
}

int check_bound(const Args& args) {
  const Config config = bound_config(args);
  const BoundRun run = config.string("domain.name") == "circle" ? circle_bounds(config) : finite_bounds(config);
  std::ostringstream csv, summary;
  csv << theory::bound_table().header();
  summary << "apibrm check bound: Theorem 4.3 on " << run.about << "; R_max " << fmt(run.r_max) << "\n"
          << "   K   loss        ||eps_K-1||_2,nu   bound (FMS 2010)   bound (thesis)   holds\n";
  nlohmann::json rows = nlohmann::json::array();
  bool all_fms = true, all_thesis = true;
  const double lead = 2 * run.gamma / std::pow(1 - run.gamma, 2);
  for (const theory::BoundCheck& b : run.checks) {
    const bool hf = b.loss <= b.fms.rhs, ht = b.loss <= b.thesis.rhs;
    all_fms = all_fms && hf;
    all_thesis = all_thesis && ht;
    const theory::BoundRow row{b, lead};
    csv << theory::bound_table().row(row);
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %2d   %-10.5g  %-17.5g  %-17.5g  %-15.5g  %s\n", b.K, b.loss, b.residual_l2.back(), b.fms.rhs,
                  b.thesis.rhs, hf && ht ? "both" : hf ? "FMS only" : ht ? "thesis only" : "neither");
    summary << buf;
    rows.push_back(experiments::json_of(theory::bound_table().cells(row)));
  }
  summary << "  result: the bound " << (all_fms ? "holds" : "FAILS") << " (FMS 2010 form) and " << (all_thesis ? "holds" : "FAILS")
          << " (thesis form) for K = 1.." << run.checks.size() << "\n";
  nlohmann::json manifest = check_manifest("bound", &config);
  manifest["request_config_hash"] = config_of(args, true).hash();  // before --max-k set api.iterations (apibrm config's hash)
  manifest[result_docs().seed.name] = run.seed;
  const theory::BoundDocs& d = theory::bound_docs();
  const experiments::CheckResultFields& f = experiments::check_result_fields();
  manifest["results"] = {{f.rows.name, rows}, {d.holds_fms.name, all_fms}, {d.holds_thesis.name, all_thesis}, {f.r_max.name, run.r_max}};
  const std::string written = write_check_folder(args, "bound-seed" + std::to_string(run.seed), {{"bound.csv", csv.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check bound",
    "Theorem 4.3's error-propagation bound against the measured loss, K = 1..max-k, exact on a finite domain or the circle",
    "[CONFIG.toml]",
    {config_set_flag(), seed_flag(), {"--max-k", "K", "10", "the largest number of policy iterations K"},
     out_flag("runs/bound-seed<N>"), overwrite_flag(),
     threads_flag()},
    "Runs offline API-BRMe on the config's data (the same as 'apibrm run'), then for each K compares "
    "||Q* - Q^pi_K||_1,rho with the bound in the FMS 2010 form and the thesis' printed form, from the "
    "exact concentrability C_PI,rho,nu(K, r) and the exact residuals ||eps_k||_2,nu (nu the data). On a finite domain "
    "rho is uniform and C_PI the sup over every policy sequence; on the circle (on a grid of 4096 points) rho is the "
    "initial law, nu the data's law, and C_PI follows the run's own policies, a lower bound of the sup, so there a "
    "bound that holds is decisive and one that fails in the FMS form is not. Writes bound.csv and manifest.json.",
    check_bound,
});

}  // namespace

}  // namespace apibrm::app
