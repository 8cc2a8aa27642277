// `apibrm check concentrability`: the coefficients c(m) = ‖d(ρ(P^π)^m)/dν‖_{2,ν} (the terms of
// eq. 4.14 with m1 = 0) on any domain by histogram density ratios (theory_checks/
// concentrability_histogram.h), for m = 0..m_max and partitions of increasing resolution. ν is the
// config's offline sampling distribution (uniform behaviour, episodes of sampling.steps), ρ the
// domain's initial-state distribution with a₀ ~ π, and π either that uniform behaviour or the
// greedy policy of the Q̂_K that `apibrm run` learns from the config's data.
#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "experiments/saved_q.h"
#include "config/learner_options.h"
#include "config/setup.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/rl/api_brm.h"
#include "core/rl/policy.h"
#include "core/rl/result_columns.h"
#include "core/rl/sampling.h"
#include "core/text.h"
#include "experiments/run_results.h"
#include "theory_checks/concentrability_histogram.h"
#include "theory_checks/concentrability_table.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>


namespace apibrm::app {

namespace {

std::vector<int> bins_of(const Args& args) {
  std::vector<int> bins;
  for (const std::string& b : split(args.text("--bins"), ',')) bins.push_back(static_cast<int>(parse_integer("--bins", b)));
  if (bins.empty()) throw ConfigError("--bins: give at least one number of bins per coordinate");
  for (int b : bins) require_option(b >= 1 && b <= 1000, "bins", b, "in [1, 1000]");
  return bins;
}

// π: the uniform behaviour, or the greedy policy of the Q̂_K `apibrm run` learns from the config's data.
std::shared_ptr<const Policy> policy_of(const std::string& name, const Config& config, const Setup& setup) {
  const Domain& domain = *setup.domain;
  const int na = domain.num_actions();
  if (name == "uniform") return std::make_shared<UniformPolicy>(na);
  const ApiBrmOptions options = api_options(config, domain.tabular().has_value());
  Rng rng(static_cast<std::uint64_t>(setup.seed));  // the data of `apibrm run` with this config and seed
  const Dataset data = collect_episodes(domain, UniformPolicy(na), static_cast<int>(config.integer("sampling.episodes")),
                                        static_cast<int>(config.integer("sampling.steps")), rng);
  return std::make_shared<GreedyPolicy>(offline_api_brm(data, *setup.map, *setup.kernel, domain.discount(), options).q, na);
}

// --model: π = greedy(saved Q̂) instead of re-learning it; ConfigError for a model of another domain.
std::optional<experiments::SavedQ> model_of(const Args& args, const Config& config) {
  if (!args.given("--model")) return std::nullopt;
  experiments::SavedQ model = experiments::read_saved_q(args.text("--model"));
  if (model.config.string("domain.name") != config.string("domain.name") || model.config.domain_params() != config.domain_params())
    throw ConfigError("--model " + args.text("--model") + ": a model of " + model.config.string("domain.name") +
                      " with other parameters than the config's domain (" + config.string("domain.name") + ")");
  return model;
}

// The bootstrap intervals of every (m, bins), index m · |bins| + b, each from its own seed, in
// parallel slots (so they do not depend on --threads).
std::vector<std::array<double, 2>> intervals(const std::vector<theory::StateActionSample>& mus, const theory::StateActionSample& nu,
                                             const std::vector<theory::CellHistogram>& cells, long steps, long bootstrap, std::uint64_t seed) {
  const long nb = static_cast<long>(cells.size());
  std::vector<std::array<double, 2>> ci(mus.size() * cells.size());
  parallel_for(static_cast<long>(ci.size()), [&](long i) {
    ci[static_cast<size_t>(i)] = theory::histogram_concentrability_interval(mus[static_cast<size_t>(i / nb)], nu, cells[static_cast<size_t>(i % nb)], steps,
                                                                           static_cast<int>(bootstrap), seed * 1000003ULL + static_cast<std::uint64_t>(i));
  });
  return ci;
}

int check_concentrability(const Args& args) {
  const std::string policy_name = args.text("--policy");
  const long m_max = args.integer("--m-max"), trajectories = args.integer("--trajectories"),
             nu_samples = args.integer("--nu-samples"), bootstrap = args.integer("--bootstrap");
  if (policy_name != "uniform" && policy_name != "greedy")
    throw ConfigError("--policy " + policy_name + ": must be uniform (the behaviour) or greedy (of the Q-hat that 'apibrm run' learns)");
  require_option(m_max >= 0 && m_max <= 1000, "m_max", static_cast<double>(m_max), "in [0, 1000]");
  require_option(trajectories >= 100 && trajectories <= limits::kMaxSamples, "trajectories", static_cast<double>(trajectories), "in [100, 1e8]");
  require_option(nu_samples >= 100 && nu_samples <= limits::kMaxSamples, "nu_samples", static_cast<double>(nu_samples), "in [100, 1e8]");
  require_option(bootstrap >= 0 && bootstrap <= 10000, "bootstrap", static_cast<double>(bootstrap), "in [0, 10000]");
  const std::vector<int> bins = bins_of(args);
  const Config config = config_of(args, true);
  Setup setup = make_setup(config);
  const Domain& domain = *setup.domain;
  const std::optional<experiments::SavedQ> model = model_of(args, config);
  const std::shared_ptr<const Policy> pi =
      model ? std::make_shared<GreedyPolicy>(model->q, domain.num_actions()) : policy_of(policy_name, config, setup);
  Rng nu_rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 29), mu_rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 31);
  const theory::StateActionSample nu = theory::uniform_transition_sample(domain, nu_samples, static_cast<int>(config.integer("sampling.steps")), nu_rng);
  const std::vector<theory::StateActionSample> mus = theory::propagate_distribution(domain, *pi, static_cast<int>(m_max), trajectories, mu_rng);
  std::ostringstream csv, summary;
  csv << theory::concentrability_table().header();
  summary << "apibrm check concentrability: " << domain.name() << ", pi = " << (model ? "greedy(" + args.text("--model") + ")" : policy_name) << ", rho = initial states, nu = "
          << nu_samples << " transitions of the uniform behaviour; " << trajectories << " trajectories\n"
          << "  c_hat(m) = ||d(rho P^m)/d nu||_2,nu by histogram (a lower bound); [uncovered mu mass]\n     m   mass    ";
  for (int b : bins) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%-22s", ("bins " + std::to_string(b)).c_str());
    summary << buf;
  }
  summary << (bootstrap > 0 ? "95% interval (bins " + std::to_string(bins.back()) + ")" : std::string()) << "\n";
  std::vector<theory::CellHistogram> nu_cells;
  for (int b : bins) nu_cells.emplace_back(nu, b);
  const long nb = static_cast<long>(bins.size());
  const std::vector<std::array<double, 2>> ci =
      intervals(mus, nu, nu_cells, config.integer("sampling.steps"), bootstrap, static_cast<std::uint64_t>(setup.seed));
  const double gamma = domain.discount();
  double series = 0;
  nlohmann::json rows = nlohmann::json::array();
  for (int m = 0; m <= m_max; ++m) {
    const theory::StateActionSample& mu = mus[static_cast<size_t>(m)];
    char head[40];
    std::snprintf(head, sizeof head, "  %4d   %.3f   ", m, mu.mass);
    summary << head;
    double finest = 0;
    for (const theory::CellHistogram& cells : nu_cells) {
      const int b = cells.bins();
      const theory::HistogramConcentrability h = theory::histogram_concentrability(mu, cells);
      const std::array<double, 2>& c95 = ci[static_cast<size_t>(m * nb + (&cells - nu_cells.data()))];
      const theory::ConcentrabilityRow row{m, b, h, c95, mu.mass};
      csv << theory::concentrability_table().row(row);
      char cell[40];
      std::snprintf(cell, sizeof cell, "%-8.4g [%-8.3g]    ", h.c, h.uncovered_mass);
      summary << cell;
      finest = std::isnan(h.c) ? 0 : h.c;
      rows.push_back(experiments::json_of(theory::concentrability_table().cells(row)));
    }
    const std::array<double, 2>& last = ci[static_cast<size_t>(m * nb + nb - 1)];
    char interval[60] = "";
    if (bootstrap > 0) std::snprintf(interval, sizeof interval, "[%.4g, %.4g]", last[0], last[1]);
    summary << interval << "\n";
    series += std::pow(gamma, m) * finest;
  }
  char result[80];
  std::snprintf(result, sizeof result, "%.4g", series);
  summary << "  result: sum_m gamma^m c_hat(m) for m <= " << m_max << " at " << bins.back() << " bins = " << result
          << " (lower bounds: c_hat underestimates, more so where mass is uncovered)\n";
  nlohmann::json manifest = check_manifest("concentrability", &config);
  manifest[result_docs().seed.name] = setup.seed;
  manifest["options"] = {{"policy", policy_name}, {"m_max", m_max}, {"trajectories", trajectories}, {"nu_samples", nu_samples}, {"bins", bins}, {"bootstrap", bootstrap}};
  if (model) manifest["options"]["model"] = args.text("--model");  // π = greedy(saved Q̂), not --policy
  const experiments::CheckResultFields& f = experiments::check_result_fields();
  manifest["results"] = {{f.rows.name, rows}, {f.discounted_series_finest.name, series}};
  const std::string written = write_check_folder(args, "concentrability-seed" + std::to_string(setup.seed),
                                                 {{"concentrability.csv", csv.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check concentrability",
    "the concentrability coefficients c(m) = ||d(rho P^m)/d nu||_2,nu by histogram density ratios, on any domain",
    "[CONFIG.toml]",
    {config_set_flag(), seed_flag(),
     {"--policy", "uniform|greedy", "uniform", "pi: the uniform behaviour, or the greedy policy of the Q-hat 'apibrm run' learns"},
     {"--model", "MODEL", "", "pi: the greedy policy of a saved model.json of the config's domain (instead of --policy)"},
     {"--m-max", "M", "10", "the largest number of steps m"},
     {"--trajectories", "T", "20000", "trajectories from rho that estimate rho P^m"},
     {"--nu-samples", "N", "50000", "transitions of the uniform behaviour that estimate nu"},
     {"--bins", "B,B,...", "1,2,4,8,16", "partitions: bins per coordinate, coarse to fine"},
     {"--bootstrap", "B", "200", "bootstrap replicates of the 95% intervals (0: none)"},
     out_flag("runs/concentrability-seed<N>"), overwrite_flag(),
     threads_flag()},
    "The terms of eq. 4.14 with m1 = 0: nu is the config's offline sampling distribution, rho the domain's initial "
    "states with a0 ~ pi. Histogram ratios are lower bounds; the uncovered mass says how much of rho P^m falls where nu "
    "has none. The 95% intervals resample the trajectories and nu's episodes (their coverage: 'apibrm check coverage'). "
    "Writes concentrability.csv and manifest.json.",
    check_concentrability,
});

}  // namespace

}  // namespace apibrm::app
