// `apibrm check claims`: the claims ledger of theory_checks/claims/ (docs/CLAIMS.md).
#include <iostream>

#include "app/check_common.h"
#include "app/command.h"
#include "app/config_flags.h"
#include "theory_checks/claims/ledger.h"

namespace apibrm::app {

namespace {

int check_claims(const Args& args) {
  const std::string recorded = args.text("--recorded");
  const theory::LedgerContext context(Config::defaults(), recorded);
  const std::vector<theory::Claim> claims = theory::run_ledger(context);
  nlohmann::json manifest = check_manifest("claims", &context.base);
  manifest["seed"] = context.run.setup.seed;
  manifest["options"] = {{"recorded", recorded}};
  nlohmann::json verdicts = nlohmann::json::array();
  for (const theory::Claim& c : claims) verdicts.push_back({{"claim", c.id}, {"verdict", c.verdict}});
  manifest["results"] = {{"claims", verdicts}};
  const std::string written = write_check_folder(
      args, "claims",
      {{"claims.md", theory::ledger_markdown(claims, recorded, APIBRM_VERSION)}, {"claims.csv", theory::ledger_csv(claims)}},
      manifest);
  std::cout << theory::ledger_text(claims) << "  wrote " << written << "\n";
  return 0;
}

const RegisterCommand registered({
    "check claims",
    "the claims ledger: every checkable statement of the thesis with its computation and verdict (docs/CLAIMS.md)",
    "",
    {{"--recorded", "DIR", "docs/results", "folder of the recorded seed studies the Chapter 5 sparsity rows read"},
     out_flag("runs/claims"),
     overwrite_flag()},
    "The exact rows run on the 8-state chain walk of §5.5 (default config, seed 1, 10 policy iterations) in about half "
    "a second; the sparsity rows read the seed studies in --recorded. Verdicts: holds, fails, not checkable, and "
    "'holds for |S| only' where only the margin vectors satisfy a sparsity claim. Writes claims.md, claims.csv, "
    "manifest.json.",
    check_claims,
});

}  // namespace

}  // namespace apibrm::app
