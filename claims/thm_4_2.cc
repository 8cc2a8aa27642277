// Theorem 4.2 (thesis lines 6388-6420): ‖Q̂ − T^πQ̂‖_{2,ν} ≤ c(δ) n^{−1/(1+2α)} with
// λ_n = (1/(n‖Q^π‖²_H))^{1/(1+2α)}. An upper bound with an unknown constant: the row reports the
// chain-walk slope (LedgerContext::rate_slope) and the recorded pendulum sweep, verdict not checkable.
#include "claims/ledger.h"
#include "claims/recorded.h"
#include "theory_checks/rate_tables.h"

namespace apibrm::theory {

namespace {
std::string pendulum_sweep(const std::string& recorded) {
  const std::string file = recorded + "/inverted_pendulum_rate_lambda_fit.csv";
  std::string out = "; no recorded pendulum sweep at " + file;
  const RateFitColumns& c = rate_fit_columns();
  for (const auto& row : read_table(std::filesystem::path(recorded) / "inverted_pendulum_rate_lambda_fit.csv"))
    if (row.count(c.quantity.name) && row.at(c.quantity.name) == rate_columns().residual.name)
      out = "; the recorded pendulum sweep with the λ_n rule (" + file + "): slope " + num(std::stod(row.at(c.slope.name)), 3) +
            " [" + num(std::stod(row.at(c.ci_low.name)), 3) + ", " + num(std::stod(row.at(c.ci_high.name)), 3) + "] against " +
            num(std::stod(row.at(c.bound_exponent.name)), 3);
  return out;
}
}  // namespace

Claim claim_thm_4_2(const LedgerContext& c) {
  return {"Thm 4.2", "‖Q̂ − T^πQ̂‖_{2,ν} ≤ c(δ) n^{−1/(1+2α)} with λ_n = (1/(n‖Q^π‖²_H))^{1/(1+2α)}", "6388-6420",
          "chain walk, n = 100..6400 (×2), 10 repetitions, λ_n rule with α = 0.5, exact residual of the first evaluation; "
          "log-log slope of the mean (`apibrm check rate --c-rule lambda --alpha 0.5` adds a bootstrap CI); the pendulum's "
          "recorded sweep (RESULTS.md §4)",
          Verdict::not_checkable,
          "measured slope " + num(c.rate_slope(), 3) +
              " against the bound's −1/(1+2α) = −0.5: an upper bound with an unknown constant cannot be refuted on a finite "
              "range, but the measured decay is slower than the exponent and close to −1/(2(1+2α)) = −0.25" +
              pendulum_sweep(c.recorded)};
}

}  // namespace apibrm::theory
