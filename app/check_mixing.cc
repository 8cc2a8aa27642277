#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/progress.h"
#include "experiments/run_results.h"
#include "theory_checks/mixing.h"
#include "theory_checks/mixing_calibration.h"
#include "theory_checks/mixing_tables.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>


namespace apibrm::app {

namespace {

theory::MixingOptions mixing_options(const Args& args) {
  theory::MixingOptions o;
  o.max_lag = static_cast<int>(args.integer("--max-lag"));
  o.memory = static_cast<int>(args.integer("--memory"));
  o.bins = static_cast<int>(args.integer("--bins"));
  o.bootstrap = static_cast<int>(args.integer("--bootstrap"));
  o.seed = static_cast<std::uint64_t>(args.integer("--seed"));
  o.level = args.number("--level");
  o.interval = theory::parse_mixing_interval(args.text("--interval"));
  o.real = theory::parse_real_estimator(args.text("--real-estimator"));
  o.order = args.number("--order");
  if (args.given("--test-rate")) {
    o.test_rate = theory::parse_mixing_rate_null(args.text("--test-rate"));
    if (o.bootstrap == 0) throw ConfigError("--test-rate: needs the bootstrap's replicates (--bootstrap > 0)");
  }
  return o;
}

// How the path was read: its episodes, the rows left out, and whether it looks stationary.
std::string path_summary(const SamplePath& sample, const theory::MixingEstimate& e) {
  std::string out = "  ";
  if (e.segments > 1)
    out += std::to_string(e.segments) + " episodes (column " + sample.episode_column + "): pairs within an episode only, the bootstrap " +
           (e.segments >= theory::kMinPieces ? "resampling episodes" : "drawing blocks inside them");
  else
    out += sample.unknown_episodes ? "one path (the episode column is -1 throughout: episodes not known)" : "one path (no episode column used)";
  if (sample.skipped_draws > 0) out += "; " + std::to_string(sample.skipped_draws) + " rows with draw > 0 left out (not steps of the path)";
  const theory::StationarityTest& st = e.stationarity;
  out += "\n  stationarity: first against second halves of " + std::to_string(st.pieces) + (st.episodes ? " episodes" : " pieces of the path") +
         ", sign-flip p = " + fmt(st.p_value) +
         (st.p_value < 0.05 ? ": the path looks non-stationary (its start is not the stationary law?), so beta_hat mixes the transient in"
                            : ": no evidence against stationarity") +
         "\n";
  return out;
}

std::string estimator_summary(const theory::MixingEstimate& e) {
  if (e.finite) return "plug-in estimator on the path's values";
  if (e.extrapolated)
    return "bin sweep extrapolated to zero width (" + std::to_string(2 * e.bins) + " and " + std::to_string(e.bins) + " bins per real column)";
  return "histogram estimator, " + std::to_string(e.bins) + " bins per real column (the binned path's beta)";
}

int check_mixing(const Args& args) {
  const std::string input = args.text("--input");
  const std::vector<std::string> columns = args.given("--columns") ? split(args.text("--columns"), ',') : std::vector<std::string>{};
  const theory::MixingOptions o = mixing_options(args);
  if (input.empty()) throw ConfigError("--input: 'apibrm check mixing' needs a trajectory CSV");
  const SamplePath sample = read_sample_path(input, columns, args.text("--episode-column"));
  const Matrix& path = sample.values;
  experiments::ProgressBar bar(o.bootstrap);
  theory::MixingOptions with_bar = o;
  with_bar.progress = [&](long done, long total) { bar.update(done, "bootstrap replicate " + std::to_string(done) + "/" + std::to_string(total)); };
  const theory::MixingEstimate e = theory::estimate_mixing(path, with_bar, sample.episode);
  bar.finish();
  std::string table = theory::mixing_lags_table().header();
  for (size_t l = 0; l < e.lags.size(); ++l) table += theory::mixing_lags_table().row({e, l});
  const theory::MixingFitRow fit_row{e, o.memory, path.rows()};
  const std::string fit = theory::mixing_fit_table().header() + theory::mixing_fit_table().row(fit_row);
  nlohmann::json manifest = check_manifest("mixing");
  manifest["input"] = input;
  manifest["options"] = {{"max_lag", o.max_lag}, {"memory", o.memory}, {"bins", o.bins}, {"bootstrap", o.bootstrap},
                         {"level", o.level}, {"columns", columns}, {"interval", theory::to_string(o.interval)}, {"real_estimator", theory::to_string(o.real)}, {"order", o.order},
                         {"episode_column", sample.episode_column}, {"test_rate", args.text("--test-rate")}};
  manifest[result_docs().seed.name] = o.seed;
  nlohmann::json results = experiments::json_of(theory::mixing_fit_table().cells(fit_row));
  results[experiments::check_result_fields().variables.name] = path.cols();
  manifest["results"] = results;
  const std::string written = write_check_folder(args, "mixing-" + std::filesystem::path(input).stem().string(),
                                                 {{"mixing.csv", table}, {"mixing_fit.csv", fit}}, manifest);
  std::cout << "apibrm check mixing: " << input << ", " << path.rows() << " steps x " << path.cols() << " variables, "
            << estimator_summary(e)
            << ", memory " << o.memory << "\n" << path_summary(sample, e) << "  lag  beta_hat   " << std::to_string(static_cast<int>(o.level * 100)) << "% interval ("
            << (o.bootstrap > 0 ? theory::to_string(e.interval) : std::string("none")) << " bootstrap)  bias-corrected\n";
  for (size_t l = 0; l < e.lags.size(); ++l) {
    char buf[160];
    const Index i = static_cast<Index>(l);
    std::snprintf(buf, sizeof buf, "  %3d  %.5f  [%.5f, %.5f]          %.5f\n", e.lags[l], e.beta(i), e.ci_low(i), e.ci_high(i), e.beta_corrected(i));
    std::cout << buf;
  }
  if (o.bootstrap > 0) std::cout << "  the intervals are " << theory::mixing_interval_note(e) << "\n";
  std::cout << "  noise floor (blocks n/2 apart) " << fmt_printed(e.noise_floor) << "\n";
  if (e.rate_test.run) {
    const theory::MixingRateTest& t = e.rate_test;
    std::cout << "  test of H0 beta(a) <= " << fmt_printed(t.null.beta0) << " exp(-" << fmt_printed(t.null.b) << " a^" << fmt_printed(t.null.kappa) << "), a = 1.." << o.max_lag
              << ": p = " << fmt_printed(t.p_value) << (t.p_value < 1 - o.level ? ", rejected" : ", not rejected") << " at "
              << std::to_string(static_cast<int>(std::round((1 - o.level) * 100))) << "% (furthest above the bound at lag " << t.worst_lag
              << "); the rates not rejected with this B0, KAPPA: B <= " << fmt_printed(t.rate_upper) << "\n";
  }
  if (e.fit.lags_used > 0)
    std::cout << "  result: fitted beta(a) ~ " << fmt_printed(e.fit.beta0) << " exp(-" << fmt_printed(e.fit.beta1) << " a) over " << e.fit.lags_used
              << (o.bootstrap > 0 ? " lags whose interval excludes 0 (bias-corrected)" : " lags above twice the noise floor")
              << ", a description; its bootstrap spread [" << fmt_printed(e.beta1_low) << ", " << fmt_printed(e.beta1_high)
              << "] is not a confidence interval for the asymptotic rate (on AR(1) phi = 0.8 it holds -log phi in 0-23 % of paths, its "
                 "beta not yet exponential at lags 1-4: DEVIATIONS T20; --test-rate tests a rate)\n";
  else
    std::cout << "  result: " << (o.bootstrap > 0 ? "no lag's interval excludes 0" : "no lag is above twice the noise floor")
              << ": the rate is not identifiable from this path\n";
  std::cout << "  wrote " << written << "\n";
  return 0;
}

// One path per (process, n): the estimate at every lag against the exact β(a); the stdout table is
// the largest error over the lags.
struct CalibrationCell {
  theory::MixingEstimate estimate;
  Vector exact;
};

int check_mixing_calibration(const Args& args) {
  const long max_n = args.integer("--max-n"), bootstrap = args.integer("--bootstrap");
  const std::uint64_t seed = static_cast<std::uint64_t>(args.integer("--seed"));
  require_option(max_n >= 1000, "max_n", static_cast<double>(max_n), ">= 1000");
  require_option(bootstrap >= 0 && bootstrap <= 10000, "bootstrap", static_cast<double>(bootstrap), "in [0, 10000]");
  const std::vector<theory::CalibrationProcess> procs = theory::calibration_processes();
  std::ostringstream csv;
  csv << theory::calibration_table().header();
  std::cout << "max over a = 1..10 of |beta_hat(a) - beta(a)| (plug-in on the chains, histogram on AR(1)), seed " << seed << "\n\n| n |";
  for (const auto& p : procs) std::cout << " " << p.name << " |";
  std::cout << "\n|---|";
  for (size_t k = 0; k < procs.size(); ++k) std::cout << "---|";
  std::cout << "\n";
  for (long n = 1000; n <= max_n; n *= 10) {
    std::cout << "| 10^" << static_cast<int>(std::round(std::log10(static_cast<double>(n)))) << " |";
    for (size_t k = 0; k < procs.size(); ++k) {
      Rng rng(seed * 1000003ULL + k);
      const Matrix path = theory::simulate_path(procs[k], n, rng);
      theory::MixingOptions o;
      o.bootstrap = static_cast<int>(bootstrap);
      o.seed = seed;
      const CalibrationCell c{theory::estimate_mixing(path, o), theory::exact_beta(procs[k], 10)};
      for (Index a = 0; a < c.exact.size(); ++a) csv << theory::calibration_table().row({procs[k].name, n, c.estimate, c.exact, a, bootstrap > 0});
      char buf[32];
      std::snprintf(buf, sizeof buf, " %.4f |", (c.estimate.beta - c.exact).cwiseAbs().maxCoeff());
      std::cout << buf << std::flush;
    }
    std::cout << "\n";
  }
  nlohmann::json manifest = check_manifest("mixing-calibration", nullptr);
  manifest[result_docs().seed.name] = seed;
  manifest["max_n"] = max_n;
  manifest["bootstrap"] = bootstrap;
  std::cout << "  wrote " << write_check_folder(args, "mixing-calibration", {{"calibration.csv", csv.str()}}, manifest) << "\n";
  return 0;
}

const theory::MixingOptions kMixing{};

const RegisterCommand registered_mixing({
    "check mixing",
    "beta-mixing coefficients of a trajectory, with bootstrap intervals and an exponential rate fit",
    "",
    {{"--input", "PATH.csv", "", "the trajectory: a header row, one row per time step, one column per state variable (required)"},
     {"--columns", "A,B,...", "", "the columns to use (default: all but the episode and draw columns), e.g. the state columns of trials.csv"},
     {"--episode-column", "NAME|none", "", "the column of episode labels: pairs are taken within an episode only (default: `episode` "
                                           "when the file has it, as transitions.csv and trials.csv do; none: one path)"},
     // The defaults are MixingOptions' (tests/app/check_commands_test.cc compares them).
     {"--max-lag", "L", std::to_string(kMixing.max_lag), "the largest lag a"},
     {"--memory", "D", std::to_string(kMixing.memory), "the block length d of the estimator"},
     {"--bins", "K", std::to_string(kMixing.bins), "bins per real-valued column (0: the rule of theory_checks/mixing.h)"},
     {"--real-estimator", "extrapolated|histogram", theory::to_string(kMixing.real),
      "real-valued columns: extrapolated counts 2K and K bins and extrapolates to zero width (the path's own beta); histogram counts "
      "K bins (the binned path's beta, below the path's own)"},
     {"--order", "R", fmt(kMixing.order), "the extrapolation's order: the binned beta's deficit falls as K^-R (2 on bounded densities, 1.5 on Gaussian paths)"},
     {"--bootstrap", "B", std::to_string(kMixing.bootstrap), "bootstrap replicates of the intervals (0: none)"},
     {"--seed", "N", std::to_string(kMixing.seed), "the bootstrap's seed"},
     {"--test-rate", "B0,B,KAPPA", "", "test H0: beta(a) <= B0 exp(-B a^KAPPA) at every lag (one-sided, simultaneous; the size is "
                                       "1 - --level), from the bootstrap's replicates"},
     {"--level", "P", fmt(kMixing.level), "the confidence level of the bootstrap intervals, in (0, 1)"},
     {"--interval", "chain|basic|percentile", theory::to_string(kMixing.interval),
      "chain: parametric bootstrap from the fitted chain of a finite path (basic elsewhere); basic: bias-corrected block bootstrap; "
      "percentile: the block bootstrap's quantiles"},
     out_flag("runs/mixing-<input name>"), overwrite_flag(),
     threads_flag()},
    "A column with at most 64 values keeps them (a path of such columns: the plug-in estimator); the others are binned. A file with a draw "
    "column (transitions.csv) gives its draw-0 rows only. Writes "
    "mixing.csv (beta_hat per lag), mixing_fit.csv (the exponential rate) and manifest.json; their columns: docs/REFERENCE.md, "
    "\"Output files\".",
    check_mixing,
});

const RegisterCommand registered_calibration({
    "check mixing-calibration",
    "the mixing estimators against the exact beta(a) on three finite chains and two Gaussian AR(1) processes",
    "",
    {{"--max-n", "N", "1000000", "the longest path, n = 10^3 .. N"},
     {"--seed", "N", "1", "the seed of the simulated paths and of the bootstrap"},
     {"--bootstrap", "B", "0", "bootstrap replicates of each estimate's interval (0: none, the columns left empty)"},
     out_flag("runs/mixing-calibration"), overwrite_flag()},
    "Prints a Markdown table of max over a = 1..10 of |beta_hat(a) - beta(a)| for n = 10^3, 10^4, ... on stdout, and writes "
    "calibration.csv (one row per lag of every path; its columns: docs/REFERENCE.md, \"Output files\") and manifest.json.",
    check_mixing_calibration,
});

}  // namespace

}  // namespace apibrm::app
