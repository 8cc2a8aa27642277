// `apibrm check coverage`: the measured coverage of the 95 % intervals the theory checks print, on
// ground-truth cases (theory_checks/coverage.h, coverage_cases.h).
#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/progress.h"
#include "experiments/run_results.h"
#include "theory_checks/coverage.h"
#include "theory_checks/coverage_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace apibrm::app {

namespace {

std::vector<std::string> estimators_of(const std::string& text) {
  const std::vector<std::string> known = theory::coverage_estimators();
  if (text == "all") return known;
  std::vector<std::string> out = split(text, ',');
  if (out.empty()) throw ConfigError("--estimator: give an estimator (mixing, residual, concentrability, capacity, rate) or all");
  for (const std::string& e : out)
    if (std::find(known.begin(), known.end(), e) == known.end())
      throw ConfigError("--estimator " + e + ": unknown (mixing, residual, concentrability, capacity or rate)");
  return out;
}

std::vector<long> sizes_of(const std::string& text) {
  std::vector<long> sizes;
  for (const std::string& s : split(text, ',')) {
    const long n = parse_integer("--n", s);
    require_option(n >= 1 && n <= limits::kMaxSamples, "n", static_cast<double>(n), "in [1, 1e8]");
    sizes.push_back(n);
  }
  if (sizes.empty()) throw ConfigError("--n: give at least one sample size");
  return sizes;
}

std::string summary_row(const theory::CoverageRow& r) {
  char buf[240];
  const bool low = r.wilson_high < 0.93, high = r.wilson_low > 0.97;
  std::snprintf(buf, sizeof buf, "  %-16s %-28s %-12s %8ld  %5.3f [%5.3f, %5.3f]  %-10.4g %-11.4g %s\n", r.estimator.c_str(), r.case_name.c_str(),
                r.parameter.c_str(), r.n, r.coverage, r.wilson_low, r.wilson_high, r.mean_width, r.mean_bias,
                low ? "UNDER" : high ? "OVER" : "");
  return buf;
}

// "result: a of b rows in [0.93, 0.97]; under: estimator case (n), ..." from the manifest's rows.
std::string result_line(const nlohmann::json& rows) {
  long inside = 0;
  std::vector<std::string> under;
  const theory::CoverageColumns& k = theory::coverage_columns();
  for (const nlohmann::json& r : rows) {
    const double c = r[k.coverage.name].get<double>();
    inside += c >= 0.93 && c <= 0.97;
    const std::string name = r[k.estimator.name].get<std::string>() + " " + r[k.case_name.name].get<std::string>() +
                             " (n = " + std::to_string(r[k.n.name].get<long>()) + ")";
    if (r[k.wilson_high.name].get<double>() < 0.93 && (under.empty() || under.back() != name)) under.push_back(name);
  }
  std::string line = "  result: " + std::to_string(inside) + " of " + std::to_string(rows.size()) + " rows have a coverage in [0.93, 0.97]; ";
  if (under.empty()) return line + "no interval under-covers\n";
  line += "under-covering:";
  for (const std::string& u : under) line += " " + u + (&u == &under.back() ? "" : ";");
  return line + "\n";
}

// --list: one line per case of the estimators, "estimator<TAB>case<TAB>min n<TAB>max n" (for scripts
// that split a study into cells, experiments/scripts/coverage_study.py).
int list_cases(const std::vector<std::string>& estimators, theory::CoverageIntervals intervals) {
  for (const std::string& estimator : estimators)
    for (const theory::CoverageCase& c : theory::coverage_cases(estimator, intervals))
      std::cout << estimator << '\t' << c.name << '\t' << c.min_n << '\t' << c.max_n << '\n';
  return 0;
}

// --merge-replications A,B,...: the rows of the replications in the files (a cell's chunks, each
// run with --first-replication and --replications), as one run of them all would give them.
int merge_replications(const Args& args) {
  std::vector<theory::CoverageReplication> all;
  std::vector<std::string> files = split(args.text("--merge-replications"), ',');
  for (const std::string& f : files) {
    const std::vector<theory::CoverageReplication> part = theory::read_replications(f);
    all.insert(all.end(), part.begin(), part.end());
  }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.replication < b.replication; });
  const std::vector<theory::CoverageRow> measured = theory::coverage_rows(all);
  std::string csv = theory::coverage_table().header(), replications_csv = theory::replications_table().header();
  for (const theory::CoverageReplication& d : all) replications_csv += theory::replications_table().row(d);
  nlohmann::json rows = nlohmann::json::array();
  std::cout << "apibrm check coverage: the rows of " << all.size() << " replication draws from " << files.size() << " files\n";
  for (const theory::CoverageRow& r : measured) {
    csv += theory::coverage_table().row(r);
    std::cout << summary_row(r);
    rows.push_back(experiments::json_of(theory::coverage_table().cells(r)));
  }
  nlohmann::json manifest = check_manifest("coverage");
  manifest["options"] = {{"merge_replications", files}};
  manifest["results"] = rows;
  std::cout << result_line(rows) << "  wrote "
            << write_check_folder(args, "coverage-merged", {{"coverage.csv", csv}, {"replications.csv", replications_csv}}, manifest) << "\n";
  return 0;
}

int check_coverage(const Args& args) {
  if (!args.text("--merge-replications").empty()) return merge_replications(args);
  const std::vector<std::string> estimators = estimators_of(args.text("--estimator"));
  if (args.on("--list")) return list_cases(estimators, theory::parse_coverage_intervals(args.text("--intervals")));
  const std::vector<long> sizes = sizes_of(args.text("--n"));
  const long reps = args.integer("--reps");
  require_option(reps >= 1 && reps <= 1000000, "reps", static_cast<double>(reps), "in [1, 1e6]");
  const std::uint64_t seed = static_cast<std::uint64_t>(args.integer("--seed"));
  const std::string only = args.text("--case");
  const theory::CoverageIntervals intervals = theory::parse_coverage_intervals(args.text("--intervals"));
  const bool each = args.on("--replications");
  const long first = args.integer("--first-replication");
  require_option(first >= 0 && first <= 1000000, "first_replication", static_cast<double>(first), "in [0, 1e6]");
  std::ostringstream csv, replications_csv;
  csv << theory::coverage_table().header();
  if (each) replications_csv << theory::replications_table().header();
  std::cout << "apibrm check coverage: " << reps << " replications per case and n, seed " << seed
            << "; coverage of the nominal 95% interval [its Wilson 95% interval]\n"
            << "  estimator        case                         parameter           n  coverage               mean width mean bias\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const std::string& estimator : estimators) {
    const std::vector<theory::CoverageCase> cases = theory::coverage_cases(estimator, intervals);
    for (size_t k = 0; k < cases.size(); ++k) {
      if (!only.empty() && cases[k].name != only) continue;
      for (long n : sizes) {
        if (n < cases[k].min_n || n > cases[k].max_n) {
          std::cout << "  " << estimator << " " << cases[k].name << ": n = " << n << " skipped (defined for n in [" << cases[k].min_n << ", "
                    << cases[k].max_n << "])\n";
          continue;
        }
        experiments::ProgressBar bar(reps);
        const std::string label = estimator + " " + cases[k].name + ", n = " + std::to_string(n) + ": replication ";
        const auto report = [&](long done) { bar.update(done, label + std::to_string(done) + "/" + std::to_string(reps)); };
        std::vector<theory::CoverageReplication> draws;
        const std::vector<theory::CoverageRow> measured =
            theory::measure_coverage(cases[k], static_cast<int>(k), n, reps, seed, 0.95, report, each ? &draws : nullptr, first);
        bar.finish();
        for (const theory::CoverageReplication& d : draws) replications_csv << theory::replications_table().row(d);
        for (const theory::CoverageRow& r : measured) {
          csv << theory::coverage_table().row(r);
          std::cout << summary_row(r) << std::flush;
          rows.push_back(experiments::json_of(theory::coverage_table().cells(r)));
        }
      }
    }
  }
  if (rows.empty() && !only.empty()) throw ConfigError("--case " + only + ": no case of " + args.text("--estimator") + " has that name and is defined at the given --n");
  if (rows.empty()) throw ConfigError("--n " + args.text("--n") + ": no case of " + args.text("--estimator") + " is defined at these sizes");
  nlohmann::json manifest = check_manifest("coverage");
  manifest[result_docs().seed.name] = seed;
  manifest["options"] = {{"estimators", estimators}, {"n", sizes}, {"reps", reps}, {"first_replication", first}, {"case", only}, {"intervals", args.text("--intervals")},
                         {"replications", each}};
  std::vector<std::pair<std::string, std::string>> files{{"coverage.csv", csv.str()}};
  if (each) files.emplace_back("replications.csv", replications_csv.str());
  manifest["results"] = rows;
  std::cout << "  UNDER / OVER: the Wilson interval lies wholly below 0.93 / above 0.97\n" << result_line(rows) << "  wrote "
            << write_check_folder(args, "coverage-seed" + std::to_string(seed), files, manifest) << "\n";
  return 0;
}

const RegisterCommand registered({
    "check coverage",
    "the measured coverage of the theory checks' 95% intervals on cases with a known true value",
    "",
    {{"--estimator", "NAME,...", "all", "mixing, residual, concentrability, capacity, rate, or all"},
     {"--n", "N,N,...", "10000", "sample sizes (steps of a path, points, transitions: see the case)"},
     {"--reps", "R", "200", "independent replications per case and n"},
     {"--case", "NAME", "", "only the case of this name (e.g. '2-state chain')"},
     {"--intervals", "shipped|percentile", "shipped",
      "shipped: the checks' own intervals; percentile: the percentile bootstrap instead (mixing, concentrability, rate), to compare"},
     {"--seed", "N", "1", "the seed of the replications' streams"},
     {"--list", "", "", "print the cases, one per line (estimator, case, smallest and largest n, tab-separated), and exit"},
     {"--replications", "", "", "also write replications.csv: every replication's estimate, interval and (capacity) standard error"},
     {"--first-replication", "R0", "0", "run replications R0 .. R0 + R − 1 (each its own stream): a chunk of a longer cell"},
     {"--merge-replications", "FILE,...", "", "the coverage rows of these replications.csv files (a cell's chunks) as one run of them "
                                                "all gives them, and the merged replications.csv; runs nothing"},
     out_flag("runs/coverage-seed<N>"), overwrite_flag(), threads_flag()},
    "For every estimator, ground-truth case and n: R replications, each a fresh sample and its 95% interval; the "
    "fraction that holds the exact value, with its Wilson interval, the mean width and the mean bias of the point "
    "estimate. The cases and what n counts in each: docs/REFERENCE.md, 'apibrm check coverage in detail'. Times on 2 "
    "cores at the default n = 10^4 and 200 replications: about 25 s per mixing case, but a capacity case on the circle takes "
    "about 90 s per replication on one core (some 2.5 hours per case: pick cases with --estimator or --case, list them with "
    "--list); at n = 10^5 a real-valued mixing case takes 10-20 minutes and a capacity replication 161 s and 1.5 GB (Fourier "
    "b = 2). A study split into cells that a later run continues: experiments/scripts/coverage_study.py. Writes coverage.csv "
    "and manifest.json (and replications.csv with --replications: experiments/scripts/replication_spread.py sets the "
    "estimates' spread against the intervals' standard errors). A cell too long for one sitting runs as chunks "
    "(--first-replication R0 --reps R --replications), merged by --merge-replications into the rows one run would give.",
    check_coverage,
});

}  // namespace

}  // namespace apibrm::app
