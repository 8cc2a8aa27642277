// `apibrm check capacity`: the capacity exponent α of Assumption 4.3 (eq. 3.3) from the eigenvalue
// decay of two Gram matrices on a sample drawn as the config's offline data (theory_checks/capacity.h):
// the base kernel κ(z_t, z_p) on the state-action points z_t = (φ(s_t), ψ(a_t)) and the Bellman
// kernel K̃_tp = ⟨Ψ̂_t, Ψ̂_p⟩ (eq. 3.40) of the per-transition samples with the next-state policy
// π₀ = greedy(Q̂₀ ≡ 0) that the first policy evaluation uses.
#include "experiments/check_common.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/kernels/bellman_kernel.h"
#include "core/rl/bellman_samples.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/run_folder.h"
#include "theory_checks/capacity.h"

namespace apibrm::experiments {

int check_capacity(const std::vector<std::string>& args) {
  std::string config_path, out;
  std::vector<std::string> sets;
  long n = 1500, replicates = 50;
  bool overwrite = false;
  auto integer = [](const char* flag, long& target) { return [flag, &target](const std::string& v) { target = parse_integer(flag, v); }; };
  parse_flags(args, "apibrm check capacity",
              {{"--set", [&](const std::string& v) { sets.push_back(v); }},
               {"--seed", [&](const std::string& v) { sets.push_back("experiment.seed=" + v); }},
               {"--n", integer("--n", n)},
               {"--replicates", integer("--replicates", replicates)},
               {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, &config_path);
  require(n >= 32 && n <= 20000, "--n", static_cast<double>(n), "in [32, 20000] (a dense n x n eigenproblem)");
  require(replicates >= 0 && replicates <= 10000, "--replicates", static_cast<double>(replicates), "in [0, 10000]");
  Config config = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const auto& s : sets) config.set(s);
  Setup setup = make_setup(config);
  const int na = setup.domain->num_actions();
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(na);
  const Dataset data = collect_transitions(*setup.domain, behaviour, n, static_cast<int>(config.integer("sampling.steps")), rng);
  Matrix base(n, n);
  {
    Matrix z(n, setup.map->dim());
    for (Index t = 0; t < n; ++t) z.row(t) = (*setup.map)(data[static_cast<size_t>(t)].state, data[static_cast<size_t>(t)].action).transpose();
    for (Index t = 0; t < n; ++t) setup.kernel->row(z.row(t).transpose(), z, base.col(t));  // symmetric: column t = row t
  }
  const GreedyPolicy pi0(std::make_shared<ZeroQFunction>(na), na);
  BellmanSamples samples = build_bellman_samples(data, *setup.map, pi0, setup.domain->discount(), Formulation::per_transition);
  const Matrix bellman = BellmanKernel(*setup.kernel, std::move(samples.expansion)).to_dense();
  struct Row {
    std::string kernel;
    theory::CapacityEstimate e;
    bool ok = true;
    std::string why;
  };
  std::vector<Row> rows;
  for (const auto& [name, K] : {std::pair<std::string, const Matrix*>{"base", &base}, {"bellman", &bellman}}) {
    Row r;
    r.kernel = name;
    try {
      const Matrix& G = *K;
      r.e = theory::estimate_capacity(G.rows(), [&G](const std::vector<Index>& idx) { return G(idx, idx).eval(); }, static_cast<int>(replicates),
                                      static_cast<std::uint64_t>(setup.seed), 0.95);
    } catch (const InputError& err) {
      r.ok = false;
      r.why = err.what();
    }
    rows.push_back(std::move(r));
  }
  std::ostringstream spectrum, fit, summary;
  spectrum << "kernel,i,eigenvalue\n";
  fit << "kernel,size,b,alpha,alpha_ci_low,alpha_ci_high,window_first,window_last\n";
  summary << "apibrm check capacity: " << setup.domain->name() << ", " << n << " transitions (seed " << setup.seed << "), "
          << replicates << " half-sample replicates; eigenvalues of K/n, fit lambda_i ~ i^-b, alpha = 1/b\n"
          << "  kernel    size   window      b         alpha     95% interval\n";
  nlohmann::json results = nlohmann::json::object();
  for (const Row& r : rows) {
    for (Index i = 0; i < r.e.spectrum.size(); ++i) spectrum << r.kernel << "," << i + 1 << "," << fmt(r.e.spectrum(i)) << "\n";
    const Index size = r.kernel == "base" ? base.rows() : bellman.rows();
    if (!r.ok) {
      fit << r.kernel << "," << size << ",,,,,,\n";
      summary << "  " << r.kernel << ": no fit (" << r.why << ")\n";
      continue;
    }
    fit << r.kernel << "," << size << "," << fmt(r.e.fit.b) << "," << fmt(r.e.fit.alpha) << "," << csv_number(r.e.alpha_low) << ","
        << csv_number(r.e.alpha_high) << "," << r.e.fit.first << "," << r.e.fit.last << "\n";
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-8s  %5ld  %4d..%-5d  %-8.4g  %-8.4g  [%.4g, %.4g]\n", r.kernel.c_str(), static_cast<long>(size), r.e.fit.first,
                  r.e.fit.last, r.e.fit.b, r.e.fit.alpha, r.e.alpha_low, r.e.alpha_high);
    summary << buf;
    results[r.kernel] = {{"b", r.e.fit.b}, {"alpha", r.e.fit.alpha}, {"alpha_ci", {r.e.alpha_low, r.e.alpha_high}},
                         {"window", {r.e.fit.first, r.e.fit.last}}, {"size", size}};
  }
  if (setup.domain->tabular())
    summary << "  note: a finite domain's Gram matrices have rank <= |S||A|, so the entropy exponent is 0 in the limit; the fit describes the "
               "decay before the rank is reached\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check capacity";
  manifest["config"] = config.to_json();
  manifest["seed"] = setup.seed;
  manifest["options"] = {{"n", n}, {"replicates", replicates}};
  manifest["results"] = results;
  const std::string written = write_check_folder(out, "capacity-seed" + std::to_string(setup.seed), overwrite,
                                                 {{"capacity_spectrum.csv", spectrum.str()}, {"capacity_fit.csv", fit.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}

}  // namespace apibrm::experiments
