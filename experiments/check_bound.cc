#include "experiments/check_common.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "experiments/run_folder.h"
#include "theory_checks/bounds.h"

namespace apibrm::experiments {

int check_bound(const std::vector<std::string>& args) {
  std::string config_path, out;
  std::vector<std::string> sets;
  long max_k = 10;
  bool overwrite = false;
  parse_flags(args, "apibrm check bound",
              {{"--set", [&](const std::string& v) { sets.push_back(v); }},
               {"--seed", [&](const std::string& v) { sets.push_back("experiment.seed=" + v); }},
               {"--max-k", [&](const std::string& v) { max_k = parse_integer("--max-k", v); }},
               {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, &config_path);
  require(max_k >= 1 && max_k <= 50, "--max-k", static_cast<double>(max_k), "in [1, 50]");
  Config config = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const auto& s : sets) config.set(s);
  config.set("api.iterations=" + std::to_string(max_k));
  if (config.string("experiment.method") != "offline") throw ConfigError("experiment.method: 'apibrm check bound' runs offline API-BRMe (\"offline\")");
  if (config.string("api.next_state_policy") != "greedy") throw ConfigError("api.next_state_policy: the bound check needs \"greedy\" next-state policies");
  Setup setup = make_setup(config);
  const std::optional<TabularMdp> mdp = setup.domain->tabular();
  if (!mdp) throw ConfigError("domain.name = \"" + setup.domain->name() + "\": the bound check needs a finite domain (exact quantities)");
  const ApiBrmOptions options = api_options(config, true);
  // The same data as `apibrm run` with this config and seed.
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(setup.domain->num_actions());
  const Dataset data = collect_episodes(*setup.domain, behaviour, static_cast<int>(config.integer("sampling.episodes")),
                                        static_cast<int>(config.integer("sampling.steps")), rng);
  const ApiBrmResult result = offline_api_brm(data, *setup.map, *setup.kernel, setup.domain->discount(), options);
  const Index ns = mdp->num_states();
  const int na = mdp->num_actions();
  // ν: the empirical state-action distribution of the data; ρ: uniform.
  Vector nu = Vector::Zero(ns * na);
  for (const Transition& t : data) nu(setup.domain->tabular_index(t.state) * na + t.action) += 1.0;
  nu /= nu.sum();
  const Vector rho = Vector::Constant(ns * na, 1.0 / static_cast<double>(ns * na));
  double r_max = mdp->rewards().cwiseAbs().maxCoeff();
  if (r_max == 0) r_max = 1;
  std::vector<Matrix> qs;
  std::vector<TabularPolicy> pis;
  Matrix previous = Matrix::Zero(ns, na);  // Q̂_0 ≡ 0: π_0 = greedy(0), all action 0 (DEVIATIONS A1)
  for (const PolicyIterationRecord& rec : result.iterations) {
    pis.push_back(TabularMdp::to_stochastic(TabularMdp::greedy(previous), na));
    previous = tabulate(*rec.q, *setup.domain, ns);
    qs.push_back(previous);
  }
  std::ostringstream csv, summary;
  csv << "K,loss,residual_l2_last,rhs_fms,r_fms,c_pi_fms,residual_part_fms,rhs_thesis,r_thesis,c_pi_thesis,residual_part_thesis,"
         "horizon_part,holds_fms,holds_thesis\n";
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
    csv << K << "," << fmt(b.loss) << "," << fmt(b.residual_l2.back()) << "," << fmt(b.fms.rhs) << "," << fmt(b.fms.r) << ","
        << fmt(b.fms.concentrability) << "," << fmt(b.fms.rhs - lead * b.fms.horizon_term) << "," << fmt(b.thesis.rhs) << ","
        << fmt(b.thesis.r) << "," << fmt(b.thesis.concentrability) << "," << fmt(b.thesis.rhs - lead * b.thesis.horizon_term) << ","
        << fmt(lead * b.fms.horizon_term) << "," << (hf ? 1 : 0) << "," << (ht ? 1 : 0) << "\n";
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %2d   %-10.5g  %-17.5g  %-17.5g  %-15.5g  %s\n", K, b.loss, b.residual_l2.back(), b.fms.rhs,
                  b.thesis.rhs, hf && ht ? "both" : hf ? "FMS only" : ht ? "thesis only" : "neither");
    summary << buf;
    rows.push_back({{"K", K}, {"loss", b.loss}, {"rhs_fms", b.fms.rhs}, {"rhs_thesis", b.thesis.rhs}});
  }
  summary << "  result: the bound " << (all_fms ? "holds" : "FAILS") << " (FMS 2010 form) and " << (all_thesis ? "holds" : "FAILS")
          << " (thesis form) for K = 1.." << qs.size() << "\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check bound";
  manifest["config"] = config.to_json();
  manifest["seed"] = setup.seed;
  manifest["results"] = {{"rows", rows}, {"holds_fms", all_fms}, {"holds_thesis", all_thesis}, {"r_max", r_max}};
  const std::string written = write_check_folder(out, "bound-seed" + std::to_string(setup.seed), overwrite, {{"bound.csv", csv.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}


}  // namespace apibrm::experiments
