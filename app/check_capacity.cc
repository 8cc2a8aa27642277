// `apibrm check capacity`: the capacity exponent α of Assumption 4.3 (eq. 3.3) from the eigenvalue
// decay of two Gram matrices on a sample drawn as the config's offline data (theory_checks/capacity.h):
// the base kernel κ(z_t, z_p) on the state-action points z_t = (φ(s_t), ψ(a_t)) and the Bellman
// kernel K̃_tp = ⟨Ψ̂_t, Ψ̂_p⟩ (eq. 3.40) of the per-transition samples with the next-state policy
// π₀ = greedy(Q̂₀ ≡ 0) that the first policy evaluation uses.
#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"
#include "core/rl/result_columns.h"
#include "core/rl/sampling.h"
#include "core/text.h"
#include "experiments/run_results.h"
#include "theory_checks/capacity.h"
#include "theory_checks/capacity_grams.h"
#include "theory_checks/capacity_tables.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>


namespace apibrm::app {

namespace {

int check_capacity(const Args& args) {
  const long n = args.integer("--n"), replicates = args.integer("--replicates");
  require_option(n >= 32 && n <= 20000, "n", static_cast<double>(n), "in [32, 20000] (a dense n x n eigenproblem)");
  require_option(replicates >= 0 && replicates <= 10000, "replicates", static_cast<double>(replicates), "in [0, 10000]");
  const Config config = config_of(args, true);
  Setup setup = make_setup(config);
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(setup.domain->num_actions());
  const Dataset data = collect_transitions(*setup.domain, behaviour, n, static_cast<int>(config.integer("sampling.steps")), rng);
  const theory::CapacityGrams grams = theory::capacity_grams(setup, data);
  const Matrix& base = grams.base;
  const Matrix& bellman = grams.bellman;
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
  spectrum << theory::capacity_spectrum_table().header();
  fit << theory::capacity_fit_table().header();
  summary << "apibrm check capacity: " << setup.domain->name() << ", " << n << " transitions (seed " << setup.seed << "), "
          << replicates << " half-sample replicates; eigenvalues of K/n, fit lambda_i ~ i^-b, alpha = 1/b\n"
          << "  kernel    size   window      b         alpha     95% interval\n";
  nlohmann::json results = nlohmann::json::object();
  for (const Row& r : rows) {
    for (Index i = 0; i < r.e.spectrum.size(); ++i) spectrum << theory::capacity_spectrum_table().row({r.kernel, i + 1, r.e.spectrum(i)});
    const Index size = r.kernel == "base" ? base.rows() : bellman.rows();
    const theory::CapacityFitRow fit_row{r.kernel, size, r.ok ? &r.e : nullptr};
    fit << theory::capacity_fit_table().row(fit_row);
    results[r.kernel] = experiments::json_of(theory::capacity_fit_table().cells(fit_row));
    if (!r.ok) {
      summary << "  " << r.kernel << ": no fit (" << r.why << ")\n";
      continue;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-8s  %5ld  %4d..%-5d  %-8.4g  %-8.4g  [%.4g, %.4g]\n", r.kernel.c_str(), static_cast<long>(size), r.e.fit.first,
                  r.e.fit.last, r.e.fit.b, r.e.fit.alpha, r.e.alpha_low, r.e.alpha_high);
    summary << buf;
  }
  summary << "  result:";
  for (const Row& r : rows) {
    char buf[120] = " no fit";
    if (r.ok) std::snprintf(buf, sizeof buf, " alpha %.4g [%.4g, %.4g]", r.e.fit.alpha, r.e.alpha_low, r.e.alpha_high);
    summary << " " << r.kernel << buf << (&r == &rows.back() ? "\n" : ";");
  }
  if (setup.domain->tabular())
    summary << "  note: a finite domain's Gram matrices have rank <= |S||A|, so the entropy exponent is 0 in the limit; the fit describes the "
               "decay before the rank is reached\n";
  nlohmann::json manifest = check_manifest("capacity", &config);
  manifest[result_docs().seed.name] = setup.seed;
  manifest["options"] = {{"n", n}, {"replicates", replicates}};
  manifest["results"] = results;
  const std::string written = write_check_folder(args, "capacity-seed" + std::to_string(setup.seed),
                                                 {{"capacity_spectrum.csv", spectrum.str()}, {"capacity_fit.csv", fit.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check capacity",
    "the capacity exponent alpha from the eigenvalue decay of the base and the Bellman Gram matrix (eq. 3.40)",
    "[CONFIG.toml]",
    {config_set_flag(), seed_flag(), {"--n", "N", "1500", "transitions of the uniform behaviour (a dense N x N eigenproblem)"},
     {"--replicates", "B", "50", "half-sample replicates of the interval on alpha"}, out_flag("runs/capacity-seed<N>"),
     overwrite_flag(),
     threads_flag()},
    "Fits lambda_i ~ i^-b to the eigenvalues of K/n over a documented window and reports alpha = 1/b with a half-sample "
    "interval, for the base kernel and the Bellman kernel under pi_0. Writes capacity_spectrum.csv, capacity_fit.csv, "
    "manifest.json.",
    check_capacity,
});

}  // namespace

}  // namespace apibrm::app
