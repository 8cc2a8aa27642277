// `apibrm check claims`: the claims ledger of claims/ (docs/CLAIMS.md).
#include <iostream>

#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "claims/ledger.h"
#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/run_results.h"

namespace apibrm::app {

namespace {

int check_claims(const Args& args) {
  const std::string recorded = args.text("--recorded");
  const theory::LedgerContext context(Config::defaults(), recorded);
  std::vector<theory::Claim> claims = theory::run_ledger(context);
  if (args.on("--thresholds")) {
    for (const theory::Claim& c : claims)
      if (c.threshold)
        std::cout << c.id << "\t" << c.threshold->config << "\t" << c.threshold->statistic << "\t" << fmt(c.threshold->value) << "\t"
                  << (c.threshold->binary ? 1 : 0) << "\n";
    return 0;
  }
  if (args.on("--comparisons")) {
    for (const theory::Claim& c : claims)
      if (c.comparison)
        std::cout << c.id << "\t" << c.comparison->config << "\t" << c.comparison->statistic << "\t" << c.comparison->baseline << "\t"
                  << (c.comparison->higher_is_better ? 1 : 0) << "\n";
    return 0;
  }
  theory::judge_exact_rows_by_reading(claims, context);
  nlohmann::json manifest = check_manifest("claims", &context.base);
  manifest[result_docs().seed.name] = context.run.setup.seed;
  manifest["options"] = {{"recorded", recorded}};
  nlohmann::json verdicts = nlohmann::json::array();
  for (const theory::Claim& c : claims) {
    const theory::LedgerDocs& d = theory::ledger_docs();
    nlohmann::json row = {{d.claim.name, c.id}, {d.statement.name, c.statement}, {d.verdict.name, to_string(c.verdict)}};
    for (const theory::ReadingVerdict& r : c.by_reading) row["by_reading"][r.reading] = to_string(r.verdict);
    verdicts.push_back(row);
  }
  manifest["results"] = {{experiments::check_result_fields().claims.name, verdicts}};
  const std::string written = write_check_folder(
      args, "claims",
      {{"claims.md", theory::ledger_markdown(claims, recorded, APIBRM_VERSION)}, {"claims.csv", theory::ledger_csv(claims)},
       {"claims_by_reading.csv", theory::ledger_readings_csv(claims)}},
      manifest);
  std::cout << theory::ledger_text(claims) << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check claims",
    "the claims ledger: every checkable statement of the thesis with its computation and verdict (docs/CLAIMS.md)",
    "",
    {{"--recorded", "DIR", "docs/results", "folder of the recorded studies; the Chapter 5 rows read its readings/ matrix"},
     {"--thresholds", "", "", "print the Chapter 5 performance claims' thresholds (claim, config, statistic, threshold, binary; "
                              "tab-separated: what parameter_study.py --sequential decides against) and exit"},
     {"--comparisons", "", "", "print the Chapter 5 comparative claims (claim, config, statistic, baseline, higher is better; "
                               "tab-separated: what readings_sequential.py continues) and exit"},
     out_flag("runs/claims"),
     overwrite_flag(),
     threads_flag()},
    "The exact rows run on the 8-state chain walk of §5.5 (default config, seed 1, 10 policy iterations) in about half "
    "a second, and again under every reading of the recorded readings matrix (its switches applied; a few seconds). "
    "The Chapter 5 rows (balancing, the goal, sparsity) read the readings matrix recorded under "
    "--recorded/readings (experiments/scripts/readings_study.py) and give a verdict under every reading, beside the "
    "reference controller: holds or fails when the 95 % interval over the seeds lies on one side of the threshold, "
    "undecided when it contains it, and 'holds for |S| only' where only the margin vectors satisfy a sparsity claim. "
    "Writes claims.md, claims.csv, claims_by_reading.csv, manifest.json.",
    check_claims,
});

}  // namespace

}  // namespace apibrm::app
