// `apibrm check capacity`: the capacity exponent α of Assumption 4.3 (eq. 3.3) of two Gram matrices on
// a sample drawn as the config's offline data: the base kernel κ(z_t, z_p) on the state-action points
// z_t = (φ(s_t), ψ(a_t)) and the Bellman kernel K̃_tp = ⟨Ψ̂_t, Ψ̂_p⟩ (eq. 3.40) of the per-transition
// samples with the next-state policy π₀ = greedy(Q̂₀ ≡ 0) that the first policy evaluation uses.
//   --method effective-dimension (default): the slope of N(λ) over λ ∈ [log n/n, 10 log n/n] from a
//     pivoted Cholesky factor, with its interval and the verdict over n/16, n/4, n
//     (theory_checks/effective_dimension.h); the kernels' rows are computed on demand.
//   --method window: the eigenvalue-decay fit of a dense n × n eigenproblem (theory_checks/capacity.h).
#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"
#include "core/rl/result_columns.h"
#include "core/rl/sampling.h"
#include "experiments/progress.h"
#include "experiments/run_results.h"
#include "theory_checks/capacity.h"
#include "theory_checks/capacity_grams.h"
#include "theory_checks/capacity_tables.h"
#include "theory_checks/effective_dimension.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace apibrm::app {

namespace {

struct Row {
  std::string kernel;
  Index size = 0;
  theory::CapacityEstimate window;
  theory::DimensionEstimate dimension;
  bool ok = true;
  std::string why;
};

struct Options {
  bool window = false;
  long n = 0, replicates = 0, max_rank = 0;
};

Options options_of(const Args& args) {
  Options o;
  const std::string method = args.text("--method");
  if (method != "effective-dimension" && method != "window") throw ConfigError("--method " + method + ": must be effective-dimension or window");
  o.window = method == "window";
  o.n = args.integer("--n");
  o.replicates = args.integer("--replicates");
  o.max_rank = args.integer("--max-rank");
  if (o.window)
    require_option(o.n >= 32 && o.n <= 20000, "n", static_cast<double>(o.n), "in [32, 20000] with --method window (a dense n x n eigenproblem)");
  else
    require_option(o.n >= 64 && o.n <= 200000, "n", static_cast<double>(o.n), "in [64, 200000]");
  require_option(o.replicates >= 0 && o.replicates <= 10000, "replicates", static_cast<double>(o.replicates), "in [0, 10000]");
  require_option(o.max_rank >= 8 && o.max_rank <= 20000, "max-rank", static_cast<double>(o.max_rank), "in [8, 20000]");
  return o;
}

// The effective dimension of K: its factor (a progress bar over the pivots), then the fit.
theory::DimensionEstimate dimension_of(const KernelMatrix& K, const std::string& name, const Options& o, std::uint64_t seed) {
  const Index cap = std::min<Index>(o.max_rank, K.size());
  experiments::ProgressBar bar(cap);
  const theory::PivotedCholesky f = theory::pivoted_cholesky(K, cap, theory::effective_dimension_tolerance(K.size()), [&](Index rank) {
    bar.update(rank, name + " kernel: pivot " + std::to_string(rank) + " (at most " + std::to_string(cap) + ")");
  });
  bar.finish();
  return theory::estimate_effective_dimension(f, seed);
}

std::vector<Row> estimate(const Setup& setup, const Dataset& data, const Options& o) {
  std::vector<Row> rows;
  const auto run = [&](Row& r, const std::function<void()>& body) {
    try {
      body();
    } catch (const InputError& err) {
      r.ok = false;
      r.why = err.what();
    }
  };
  if (o.window) {
    const theory::CapacityGrams grams = theory::capacity_grams(setup, data);
    for (const auto& [name, G] : {std::pair<std::string, const Matrix*>{"base", &grams.base}, {"bellman", &grams.bellman}}) {
      Row r;
      r.kernel = name;
      r.size = G->rows();
      run(r, [&] {
        r.window = theory::estimate_capacity(G->rows(), [G](const std::vector<Index>& idx) { return (*G)(idx, idx).eval(); },
                                             static_cast<int>(o.replicates), static_cast<std::uint64_t>(setup.seed), 0.95);
      });
      rows.push_back(std::move(r));
    }
    return rows;
  }
  const theory::CapacityKernels kernels = theory::capacity_kernels(setup, data);
  for (const auto& [name, K] : {std::pair<std::string, const KernelMatrix*>{"base", kernels.base.get()}, {"bellman", kernels.bellman.get()}}) {
    Row r;
    r.kernel = name;
    r.size = K->size();
    run(r, [&] { r.dimension = dimension_of(*K, name, o, static_cast<std::uint64_t>(setup.seed)); });
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string summary_line(const Row& r, bool window) {
  char buf[400];
  if (!r.ok) return "  " + r.kernel + ": no fit (" + r.why + ")\n";
  if (window) {
    std::snprintf(buf, sizeof buf, "  %-8s  %6ld  window %d..%d  b %-8.4g  alpha %-8.4g  spread [%.4g, %.4g]\n", r.kernel.c_str(),
                  static_cast<long>(r.size), r.window.fit.first, r.window.fit.last, r.window.fit.b, r.window.fit.alpha, r.window.alpha_low,
                  r.window.alpha_high);
    return buf;
  }
  const theory::DimensionEstimate& e = r.dimension;
  char trajectory[100] = "-";
  if (!e.nested.empty()) std::snprintf(trajectory, sizeof trajectory, "%.3g, %.3g, %.3g", e.nested[0].alpha, e.nested[1].alpha, e.fit.alpha);
  std::snprintf(buf, sizeof buf, "  %-8s  %6ld  rank %-5ld  alpha %.4g [%.4g, %.4g]  over n/16, n/4, n: %s -> %s\n", r.kernel.c_str(),
                static_cast<long>(r.size), static_cast<long>(e.rank), e.fit.alpha, e.fit.alpha_low, e.fit.alpha_high, trajectory, e.verdict.c_str());
  return buf;
}

std::string summary_of(const Setup& setup, const std::vector<Row>& rows, const Options& o) {
  std::ostringstream s;
  s << "apibrm check capacity: " << setup.domain->name() << ", " << o.n << " transitions (seed " << setup.seed << "), ";
  if (o.window)
    s << o.replicates << " half-sample replicates; eigenvalues of K/n, fit lambda_i ~ i^-b, alpha = 1/b (a spread, not a confidence interval: T13)\n";
  else
    s << "alpha = -d log N / d log lambda of the effective dimension N(lambda) = tr K(K + n lambda)^-1 over lambda in [log n/n, 10 log n/n], "
         "95% block-jackknife interval (measured coverage 0.895-0.99 at n = 10^4: a spread, not yet a confidence interval, DEVIATIONS T21); "
         "the verdict from the nested sub-samples\n";
  for (const Row& r : rows) s << summary_line(r, o.window);
  for (const Row& r : rows)
    if (r.ok && !o.window && r.dimension.fit.conservative)
      s << "  note: " << r.kernel << "'s interval is widened by alpha_truncation " << r.dimension.fit.alpha_truncation << " (the factor stopped at "
        << r.dimension.rank << " pivots, trace " << r.dimension.residual_trace << " of K/n left out): conservative; a larger --max-rank narrows it\n";
  s << "  result:";
  for (const Row& r : rows) {
    char buf[200] = " no fit";
    const double a = o.window ? r.window.fit.alpha : r.dimension.fit.alpha, lo = o.window ? r.window.alpha_low : r.dimension.fit.alpha_low,
                 hi = o.window ? r.window.alpha_high : r.dimension.fit.alpha_high;
    if (r.ok) std::snprintf(buf, sizeof buf, " alpha %.4g [%.4g, %.4g]%s", a, lo, hi, o.window ? "" : (" " + r.dimension.verdict).c_str());
    s << " " << r.kernel << buf << (&r == &rows.back() ? "\n" : ";");
  }
  if (setup.domain->tabular())
    s << "  note: a finite domain's Gram matrices have rank <= |S||A|, so the entropy exponent is 0 in the limit; the fit describes the "
         "decay before the rank is reached\n";
  return s.str();
}

int check_capacity(const Args& args) {
  const Options o = options_of(args);
  const Config config = config_of(args, true);
  Setup setup = make_setup(config);
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(setup.domain->num_actions());
  const Dataset data = collect_transitions(*setup.domain, behaviour, o.n, static_cast<int>(config.integer("sampling.steps")), rng);
  const std::vector<Row> rows = estimate(setup, data, o);
  std::ostringstream spectrum, dimension, fit;
  spectrum << theory::capacity_spectrum_table().header();
  dimension << theory::capacity_dimension_table().header();
  fit << theory::capacity_fit_table().header();
  nlohmann::json results = nlohmann::json::object();
  for (const Row& r : rows) {
    const Vector& mu = o.window ? r.window.spectrum : r.dimension.fit.spectrum;
    for (Index i = 0; r.ok && i < mu.size(); ++i) spectrum << theory::capacity_spectrum_table().row({r.kernel, i + 1, mu(i)});
    if (r.ok && !o.window) {
      std::vector<const theory::DimensionFit*> fits;
      for (const theory::DimensionFit& f : r.dimension.nested) fits.push_back(&f);
      fits.push_back(&r.dimension.fit);
      for (const theory::DimensionFit* f : fits)
        for (size_t j = 0; j < f->lambdas.size(); ++j) dimension << theory::capacity_dimension_table().row({r.kernel, *f, j});
    }
    const theory::CapacityFitRow fit_row{r.kernel, r.size, r.ok && o.window ? &r.window : nullptr, r.ok && !o.window ? &r.dimension : nullptr};
    fit << theory::capacity_fit_table().row(fit_row);
    results[r.kernel] = experiments::json_of(theory::capacity_fit_table().cells(fit_row));
  }
  nlohmann::json manifest = check_manifest("capacity", &config);
  manifest[result_docs().seed.name] = setup.seed;
  manifest["options"] = {{"method", o.window ? "window" : "effective-dimension"}, {"n", o.n}, {"replicates", o.replicates}, {"max_rank", o.max_rank}};
  manifest["results"] = results;
  std::vector<std::pair<std::string, std::string>> files{{"capacity_spectrum.csv", spectrum.str()}, {"capacity_fit.csv", fit.str()}};
  if (!o.window) files.push_back({"capacity_dimension.csv", dimension.str()});
  const std::string written = write_check_folder(args, "capacity-seed" + std::to_string(setup.seed), files, manifest);
  std::cout << summary_of(setup, rows, o) << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check capacity",
    "the capacity exponent alpha of the base and the Bellman Gram matrix (eq. 3.40) from their effective dimension",
    "[CONFIG.toml]",
    {config_set_flag(), seed_flag(), {"--method", "effective-dimension|window", "effective-dimension",
      "effective-dimension: the slope of N(lambda) from a partial factorisation; window: the eigenvalue-decay fit of a dense eigenproblem"},
     {"--n", "N", "4000", "transitions of the uniform behaviour (at most 200000; 20000 with --method window)"},
     {"--max-rank", "R", "2000", "pivots of the partial factorisation at most (memory: 8 R N bytes); its left-out trace is reported"},
     {"--replicates", "B", "50", "--method window: half-sample replicates of the spread on alpha"}, out_flag("runs/capacity-seed<N>"),
     overwrite_flag(), threads_flag()},
    "Estimates alpha (Assumption 4.3, eq. 3.3) for the base kernel and the Bellman kernel under pi_0: by default the slope "
    "-d log N / d log lambda of the effective dimension N(lambda) = tr K(K + n lambda)^-1 over lambda in [log n/n, 10 log n/n], with a 95% "
    "interval, and the verdict 'super-polynomial' (alpha = 0+, e.g. Gaussian kernels) when it keeps falling over the nested sub-samples n/16, "
    "n/4, n. Writes capacity_spectrum.csv, capacity_fit.csv, capacity_dimension.csv, manifest.json.",
    check_capacity,
});

}  // namespace

}  // namespace apibrm::app
