// `apibrm check bound`: Theorem 4.3's error-propagation bound against the measured loss for
// K = 1..max-k on a finite domain, with exact residuals and concentrability (theory_checks/bounds.h).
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
#include "experiments/run_results.h"
#include "theory_checks/bound_table.h"
#include "theory_checks/bounds.h"
#include "theory_checks/finite_run.h"

namespace apibrm::app {

namespace {

// The validated config: the flags' config with api.iterations = --max-k, offline, greedy.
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
  if (!make_setup(config).domain->tabular())
    throw ConfigError("domain.name = \"" + domain + "\": the bound check needs a finite domain (exact quantities)");
  return config;
}

int check_bound(const Args& args) {
  const Config config = bound_config(args);
  const theory::FiniteRun run = theory::finite_run(config);
  const TabularMdp* mdp = &run.mdp;
  const Setup& setup = run.setup;
  const Dataset& data = run.data;
  const int na = mdp->num_actions();
  const Vector& nu = run.nu;
  const Vector rho = Vector::Constant(mdp->num_states() * na, 1.0 / static_cast<double>(mdp->num_states() * na));
  double r_max = mdp->rewards().cwiseAbs().maxCoeff();
  if (r_max == 0) r_max = 1;
  const std::vector<Matrix>& qs = run.q;
  const std::vector<TabularPolicy>& pis = run.pi;
  std::ostringstream csv, summary;
  csv << theory::bound_table().header();
  summary << "apibrm check bound: Theorem 4.3 on " << setup.domain->name() << ", seed " << setup.seed << ", " << data.size()
          << " transitions; rho uniform, nu the data's state-action distribution, R_max " << fmt(r_max) << "\n"
          << "   K   loss        ||eps_K-1||_2,nu   bound (FMS 2010)   bound (thesis)   holds\n";
  nlohmann::json rows = nlohmann::json::array();
  bool all_fms = true, all_thesis = true;
  for (int K = 1; K <= static_cast<int>(qs.size()); ++K) {
    const theory::BoundCheck b = theory::check_api_bound(*mdp, std::vector<Matrix>(qs.begin(), qs.begin() + K),
                                                         std::vector<TabularPolicy>(pis.begin(), pis.begin() + K), rho, nu, r_max);
    const bool hf = b.loss <= b.fms.rhs, ht = b.loss <= b.thesis.rhs;
    all_fms = all_fms && hf;
    all_thesis = all_thesis && ht;
    const double lead = 2 * mdp->gamma() / std::pow(1 - mdp->gamma(), 2);
    const theory::BoundRow row{b, lead};
    csv << theory::bound_table().row(row);
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %2d   %-10.5g  %-17.5g  %-17.5g  %-15.5g  %s\n", K, b.loss, b.residual_l2.back(), b.fms.rhs,
                  b.thesis.rhs, hf && ht ? "both" : hf ? "FMS only" : ht ? "thesis only" : "neither");
    summary << buf;
    rows.push_back(experiments::json_of(theory::bound_table().cells(row)));
  }
  summary << "  result: the bound " << (all_fms ? "holds" : "FAILS") << " (FMS 2010 form) and " << (all_thesis ? "holds" : "FAILS")
          << " (thesis form) for K = 1.." << qs.size() << "\n";
  nlohmann::json manifest = check_manifest("bound", &config);
  manifest["request_config_hash"] = config_of(args, true).hash();  // before --max-k set api.iterations (apibrm config's hash)
  manifest[result_docs().seed.name] = setup.seed;
  const theory::BoundDocs& d = theory::bound_docs();
  const experiments::CheckResultFields& f = experiments::check_result_fields();
  manifest["results"] = {{f.rows.name, rows}, {d.holds_fms.name, all_fms}, {d.holds_thesis.name, all_thesis}, {f.r_max.name, r_max}};
  const std::string written = write_check_folder(args, "bound-seed" + std::to_string(setup.seed), {{"bound.csv", csv.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check bound",
    "Theorem 4.3's error-propagation bound against the measured loss, K = 1..max-k, exact on a finite domain",
    "[CONFIG.toml]",
    {config_set_flag(), seed_flag(), {"--max-k", "K", "10", "the largest number of policy iterations K"},
     out_flag("runs/bound-seed<N>"), overwrite_flag(),
     threads_flag()},
    "Runs offline API-BRMe on the config's data (the same as 'apibrm run'), then for each K compares "
    "||Q* - Q^pi_K||_1,rho (rho uniform) with the bound in the FMS 2010 form and the thesis' printed form, from the "
    "exact concentrability C_PI,rho,nu(K, r) and the exact residuals ||eps_k||_2,nu (nu the data). Writes bound.csv "
    "and manifest.json.",
    check_bound,
});

}  // namespace

}  // namespace apibrm::app
