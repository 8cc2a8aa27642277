// `apibrm check rate`: the n-sweep of Theorems 4.2 and 4.4 (theory_checks/rate_sweep.h) on the
// command line: flags, rate.csv, rate_fit.csv, the summary and the manifest.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>

#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "config/setup.h"
#include "core/error.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/run_results.h"
#include "theory_checks/rate_sweep.h"
#include "theory_checks/rate_tables.h"

namespace apibrm::app {

namespace {

// The settings a run's row depends on besides its config, n, rep and C: a folder made with others
// cannot be continued.
const char* const kRowSettings[] = {"c_rule", "epsilon_rule", "points", "draws", "reference_box", "reference_nodes", "reference_draws",
                                    "loss_states", "loss_rollouts", "seed_stream"};

nlohmann::json row_settings(const theory::RateSweepOptions& o, const std::string& box, long nodes) {
  return {{"c_rule", o.c_rule}, {"epsilon_rule", o.epsilon_rule}, {"points", o.points}, {"draws", o.draws}, {"reference_box", box}, {"reference_nodes", nodes},
          {"reference_draws", o.reference_draws}, {"loss_states", o.loss_states}, {"loss_rollouts", o.loss_rollouts},
          {"seed_stream", o.seed_stream}};
}

// --resume DIR: the rows of DIR/rate.csv, which DIR/manifest.json says this apibrm made for the
// same row settings; the config hash is checked by the sweep (after it has derived its base).
void resume_from(const std::string& dir, theory::RateSweepOptions& o, const nlohmann::json& settings, double epsilon) {
  const std::filesystem::path folder(dir);
  std::ifstream in(folder / "manifest.json");
  nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (!in || m.is_discarded() || !m.is_object() || m.value("command", "") != "check rate" || !m.contains("options"))
    throw ConfigError("--resume " + dir + ": not a check rate folder (no readable manifest.json of check rate)");
  if (m.value("apibrm_version", "") != APIBRM_VERSION)
    throw ConfigError("--resume " + dir + ": made by apibrm " + m.value("apibrm_version", "?") + ", this is " + APIBRM_VERSION);
  if (!m["options"].contains("epsilon_rule")) m["options"]["epsilon_rule"] = "fixed";  // made before --epsilon-rule
  if (!m["options"].contains("seed_stream")) m["options"]["seed_stream"] = 0;          // made before --seed-stream
  for (const char* key : kRowSettings)
    if (!m["options"].contains(key) || m["options"][key] != settings[key])
      throw ConfigError("--resume " + dir + ": its runs had " + key + " = " + (m["options"].contains(key) ? m["options"][key].dump() : "?") +
                        ", this sweep has " + settings[key].dump());
  o.resume_config_hash = m.value(result_docs().config_hash.name, "");
  o.resume_rows = theory::read_rate_rows((folder / "rate.csv").string(), epsilon);
}

theory::RateSweepOptions sweep_options(const Args& args, const Config& base) {
  theory::RateSweepOptions o;
  o.n_min = args.integer("--n-min");
  o.n_max = args.integer("--n-max");
  o.reps = args.integer("--reps");
  o.bootstrap = args.integer("--bootstrap");
  o.points = args.integer("--points");
  o.draws = args.integer("--draws");
  o.n0 = static_cast<double>(args.integer("--n0"));
  o.c_rule = args.text("--c-rule");
  o.epsilon_rule = args.text("--epsilon-rule");
  o.alpha = args.number("--alpha");
  o.h_norm2 = args.number("--h-norm2");
  o.reference_draws = args.integer("--reference-draws");
  o.loss_states = args.integer("--loss-states");
  o.loss_rollouts = args.integer("--loss-rollouts");
  const long stream = args.integer("--seed-stream");
  require_option(stream >= 0, "seed_stream", static_cast<double>(stream), ">= 0");
  o.seed_stream = static_cast<std::uint64_t>(stream);
  o.validate();
  if (args.given("--resume"))
    resume_from(args.text("--resume"), o, row_settings(o, args.text("--reference-box"), args.integer("--reference-nodes")),
                base.number("svr.epsilon"));
  const long nodes = args.integer("--reference-nodes");
  if (nodes != 0) {
    require_option(nodes >= 5 && nodes <= 2001, "reference_nodes", static_cast<double>(nodes), "in [5, 2001] (0: no reference)");
    const Setup setup = make_setup(base);
    if (!setup.domain->tabular())
      o.reference = theory::parse_grid_box(args.text("--reference-box"), setup.domain->state_dim(), setup.domain->name(),
                                           static_cast<int>(nodes));
    else
      throw ConfigError("--reference-nodes: a finite domain has its exact Q*; the reference grid is for continuous domains");
  }
  return o;
}

std::string rate_csv(const theory::RateSweep& s) {
  std::string csv = theory::rate_table().header();
  for (const theory::RateRow& m : s.rows) csv += theory::rate_table().row(m);
  return csv;
}

std::string fit_csv(const theory::RateSweep& s, const theory::RateSweepOptions& o, double e42, double e44) {
  const Table<theory::RateFitRow>& t = theory::rate_fit_table();
  const double a = s.alpha;
  std::string csv = t.header();
  for (const theory::RateAnalysis& an : s.analyses) {
    const double p = an.power;
    const bool loss = an.quantity == theory::rate_columns().loss.name;
    // q_error has the residual's rates: (I − γP^π) and its inverse are bounded on L2(ν).
    csv += t.row({&an, loss ? "4.4" : "4.2", o.n0, (loss ? e44 : e42) * p, loss ? std::nan("") : -p / (2 * (1 + 2 * a)),
                  loss ? std::nan("") : -p / (2 * (1 + a))});
  }
  return csv;
}

std::string local_csv(const theory::RateSweep& s) {
  const Table<theory::RateLocalRow>& t = theory::rate_local_table();
  std::string csv = t.header();
  for (const theory::RateAnalysis& an : s.analyses)
    for (const theory::LocalSlope& l : an.local) csv += t.row({&an, &l});
  return csv;
}

std::string rate_summary(const theory::RateSweep& s, const theory::RateSweepOptions& o, double e42, double e44) {
  std::ostringstream summary;
  const bool loss = s.finite || s.reference || s.circle;
  summary << "apibrm check rate: " << s.domain << ", n = " << o.n_min << ".." << o.n_max << " (x2), " << o.reps << " repetitions, C "
          << (o.c_rule == "fixed" ? "fixed at " + fmt(s.base.number("svr.C")) : "from lambda_n, alpha " + fmt(s.alpha)) << "; "
          << (s.exact() ? std::string(s.circle ? "the circle: exact residuals, loss and " : "exact residuals, ") + "||Q^pi0||_H^2 = " + fmt(s.h_norm2)
                       : "residuals estimated at " + std::to_string(o.points) + " held-out points from nu, " +
                             std::to_string(o.draws) + " next-state draws each")
          << "\n       n   mean ||Q1 - T^pi0 Q1||_2,nu   mean loss   mean |S u E|\n";
  for (size_t i = 0; i < s.n.size(); ++i) {
    const double reps = static_cast<double>(o.reps);
    const double br_mean = std::accumulate(s.residuals[i].begin(), s.residuals[i].end(), 0.0) / reps;
    const double loss_mean = std::accumulate(s.losses[i].begin(), s.losses[i].end(), 0.0) / reps;
    char loss_text[32] = "n/a", buf[160];
    if (loss) std::snprintf(loss_text, sizeof loss_text, "%.5g", loss_mean);
    std::snprintf(buf, sizeof buf, "  %6.0f   %-26.5g  %-10s  %.1f\n", s.n[i], br_mean, loss_text, s.support_mean[i]);
    summary << buf;
  }
  const auto& br = s.residual_fit;
  const auto& lf = s.loss_fit;
  summary << "  result: Bellman-residual slope " << fmt_printed(br[0]) << " [" << fmt_printed(br[1]) << ", " << fmt_printed(br[2]) << "]"
          << (std::isnan(e42) ? "" : " against -1/(1+2 alpha) = " + fmt_printed(e42)) << "; loss slope "
          << (loss ? fmt_printed(lf[0]) + " [" + fmt_printed(lf[1]) + ", " + fmt_printed(lf[2]) + "]" +
                         (std::isnan(e44) ? "" : " against -1/(2(1+2 alpha)) = " + fmt_printed(e44))
                   : std::string("not checkable (Q* of a continuous domain is unknown; see --reference-nodes)"))
          << "\n";
  const theory::RateAnalysis& r = s.analyses.front();  // the residual's norm
  double lo = r.local.empty() ? std::nan("") : r.local.front().slope, hi = lo;
  for (const theory::LocalSlope& l : r.local) lo = std::min(lo, l.slope), hi = std::max(hi, l.slope);
  summary << "  power law? the residual's local slopes run from " << fmt_printed(lo) << " to " << fmt_printed(hi) << "; lack-of-fit p = "
          << fmt_printed(r.law.p_value) << " over n >= " << fmt(o.n0) << ", "
          << (std::isnan(r.from) ? std::string("no n from which a power law fits") : "a power law fits from n = " + fmt(r.from))
          << " (rate_fit.csv, rate_local.csv)\n";
  return summary.str();
}

std::string reference_summary(const Args& args, const theory::RateSweep& s, const theory::RateSweepOptions& o) {
  return "  loss against a grid Q* (" + args.text("--reference-nodes") + " nodes per variable, " + std::to_string(o.reference_draws) +
         " draws per node and action; Q^pi_K by " + std::to_string(o.loss_rollouts) + " rollouts at " +
         std::to_string(o.loss_states) + " initial states x " + std::to_string(s.num_actions) +
         " actions); the grid's own error, mean |Q*_grid - Q*_coarse| over rho, is " + fmt(s.reference_error) + "\n";
}

nlohmann::json rate_manifest(const Args& args, const theory::RateSweep& s, const theory::RateSweepOptions& o) {
  nlohmann::json manifest = check_manifest("rate", &s.base);
  manifest["options"] = row_settings(o, args.text("--reference-box"), args.integer("--reference-nodes"));
  manifest["options"].update({{"n_min", o.n_min}, {"n_max", o.n_max}, {"reps", o.reps}, {"bootstrap", o.bootstrap}, {"n0", o.n0}});
  const auto& br = s.residual_fit;
  const experiments::CheckResultFields& f = experiments::check_result_fields();
  nlohmann::json& results = manifest["results"];
  results = {{f.bellman_residual_slope.name, br[0]}, {f.bellman_residual_slope_ci.name, {br[1], br[2]}}, {f.exact_residuals.name, s.exact()}};
  if (s.finite || s.reference || s.circle) results[f.loss_slope.name] = s.loss_fit[0];
  if (s.reference) results[f.reference_error.name] = s.reference_error;
  if (!std::isnan(s.h_norm2)) results[f.h_norm2.name] = s.h_norm2;
  return manifest;
}

int check_rate(const Args& args) {
  const Config base = config_of(args);
  const theory::RateSweepOptions o = sweep_options(args, base);
  const theory::RateSweep s = theory::rate_sweep(base, o);
  const double e42 = std::isnan(s.alpha) ? std::nan("") : -1.0 / (1.0 + 2.0 * s.alpha);
  const double e44 = std::isnan(s.alpha) ? std::nan("") : -1.0 / (2.0 * (1.0 + 2.0 * s.alpha));
  std::string summary = rate_summary(s, o, e42, e44);
  if (s.reference) summary += reference_summary(args, s, o);
  const std::string written =
      write_check_folder(args, "rate", {{"rate.csv", rate_csv(s)}, {"rate_fit.csv", fit_csv(s, o, e42, e44)}, {"rate_local.csv", local_csv(s)}}, rate_manifest(args, s, o));
  std::cout << summary << "  wrote " << written << "\n";
  return 0;
}

const theory::RateSweepOptions kRate{};

const RegisterCommand registered({
    "check rate",
    "Theorems 4.2 / 4.4: the Bellman residual and the loss against n, with bootstrap log-log slopes",
    "[CONFIG.toml]",
    {config_set_flag(),
     // The defaults are RateSweepOptions' (tests/app/check_commands_test.cc compares them).
     {"--n-min", "N", std::to_string(kRate.n_min), "the smallest data size n (n doubles up to --n-max)"},
     {"--n-max", "N", std::to_string(kRate.n_max), "the largest data size n"},
     {"--reps", "R", std::to_string(kRate.reps), "independent data sets per n"},
     {"--bootstrap", "B", std::to_string(kRate.bootstrap), "bootstrap replicates of the slope intervals (0: none)"},
     {"--n0", "N", std::to_string(static_cast<long>(kRate.n0)), "the fits use n >= N"},
     {"--c-rule", "fixed|lambda", kRate.c_rule, "C fixed at svr.C, or from Theorem 4.2's lambda_n = (1/(n h))^(1/(1+2 alpha))"},
     {"--epsilon-rule", "fixed|sqrt", kRate.epsilon_rule, "epsilon fixed at svr.epsilon, or eps_n = svr.epsilon sqrt(100/n) -> 0 (svr.epsilon = 0: the plain absolute loss)"},
     {"--alpha", "A", "", "the capacity exponent of the lambda rule, in (0, 1) (the circle: 1/b); also prints the bounds' exponents"},
     {"--h-norm2", "H", "", "||Q^pi0||_H^2 of the lambda rule (finite domains: the interpolant's, computed)"},
     {"--points", "P", std::to_string(kRate.points), "continuous: held-out state-action points from nu for the residual"},
     {"--draws", "D", std::to_string(kRate.draws), "continuous: next-state draws per point (>= 2: the unbiased U-statistic)"},
     {"--reference-box", "LO:HI,...", "", "continuous: the reference grid's box, lo:hi per state variable"},
     {"--reference-nodes", "N", "0", "continuous: nodes per variable of the grid Q* that makes the loss measurable (0: none)"},
     {"--reference-draws", "D", std::to_string(kRate.reference_draws), "next-state draws per grid node and action"},
     {"--loss-states", "S", std::to_string(kRate.loss_states), "initial states of rho for the loss"},
     {"--loss-rollouts", "R", std::to_string(kRate.loss_rollouts), "Monte-Carlo rollouts per state and action for Q^pi_K"},
     {"--seed-stream", "S", "0", "0: run (n, rep) has the seed 1000 n + rep + 1; S > 0: that seed hashed with S, fresh data sets for a confirmation"},
     {"--resume", "DIR", "", "continue the sweep in DIR (a check rate folder of the same config and settings): its runs are taken, not made again"},
     out_flag("runs/rate"),
     overwrite_flag(),
     threads_flag()},
    "Finite domains: exact residuals and the exact loss ||Q* - Q^pi_K||_1,rho (rho uniform). Continuous domains: the "
    "residual of Q-hat_1 estimated through the generative model; the loss only against a reference grid Q* (grid value "
    "iteration). The circle with kernel.type = \"periodic\": the residual, ||Q-hat_1 - Q^pi0||_2,nu and the loss exactly "
    "(Fourier and spectral grid), alpha = 1/b and ||Q^pi0||_H^2 of the lambda rule from the truth unless given. Writes "
    "rate.csv (one row per run), rate_fit.csv (the slopes, the readings' exponents, the power-law test), rate_local.csv "
    "(the slopes between consecutive sizes) and manifest.json.",
    check_rate,
});

}  // namespace

}  // namespace apibrm::app
