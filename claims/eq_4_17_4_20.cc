// Eqs. 4.17 / 4.20 (thesis lines 6641 and 6707): Theorem 4.4's loss rate is printed with two
// exponents, n^{−1/(2(1+2α))} in the statement and n^{−1/(1+2α)} at the end of its proof (DEVIATIONS T8).
// Its testbed verdict reads the circle's loss sweeps (recorded/circle/loss_*: `check rate` with
// api.iterations = K > 1, the loss ‖Q* − Q^{π_K}‖_{1,ρ} on the spectral grid): not checkable, since the
// bound's horizon term 2γ/(1 − γ)² γ^{K−1} R_max exceeds every loss the circle allows (2 R_max/(1 − γ))
// for K < 22 at γ = 0.9 and its n-term has an unknown constant; the numbers say which printed exponent
// the measured loss slope's interval covers and whether the loss stops at a floor (its last local slope's
// interval holds 0).
#include <algorithm>
#include <filesystem>
#include <map>

#include "claims/ledger.h"
#include "claims/recorded.h"
#include "theory_checks/rate_tables.h"

namespace apibrm::theory {

namespace {
namespace fs = std::filesystem;

std::string interval(double s, double lo, double hi) { return num(s, 3) + " [" + num(lo, 3) + ", " + num(hi, 3) + "]"; }

// One recorded loss sweep: its loss slope against both exponents, and its last local slope.
std::string loss_cell(const fs::path& cell) {
  const RateFitColumns& f = rate_fit_columns();
  const std::string loss = rate_columns().loss.name;
  std::string out = cell.filename().string() + ": ";
  for (const auto& row : read_table(cell / "rate_fit.csv")) {
    if (!row.count(f.quantity.name) || row.at(f.quantity.name) != loss || (row.count(f.power.name) && row.at(f.power.name) != "1")) continue;
    const double s = std::stod(row.at(f.slope.name)), lo = std::stod(row.at(f.ci_low.name)), hi = std::stod(row.at(f.ci_high.name));
    const double printed = std::stod(row.at(f.bound_exponent.name)), proof = 2.0 * printed;  // −1/(2(1+2α)) and −1/(1+2α)
    const auto covers = [&](double e) { return lo <= e && e <= hi; };
    out += "loss slope " + interval(s, lo, hi) + " against " + num(printed, 3) + " (4.17) and " + num(proof, 3) + " (4.20): " +
           (covers(printed) ? covers(proof) ? "consistent with both" : "consistent with (4.17)" : covers(proof) ? "consistent with (4.20)" : "consistent with neither");
  }
  const auto& lc = rate_local_table().columns();  // quantity, power, n_from, n_to, slope, ci_low, ci_high
  std::string last;
  for (const auto& row : read_table(cell / "rate_local.csv"))
    if (row.count(lc[0].name) && row.at(lc[0].name) == loss && row.at(lc[1].name) == "1") {
      const double lo = std::stod(row.at(lc[5].name)), hi = std::stod(row.at(lc[6].name));
      last = "; last local slope (n = " + row.at(lc[2].name) + ".." + row.at(lc[3].name) + ") " + interval(std::stod(row.at(lc[4].name)), lo, hi) +
             (lo <= 0.0 && 0.0 <= hi ? ": a floor is not excluded" : ": still falling");
    }
  // The mean loss at the smallest and the largest n.
  const RateColumns& rc = rate_columns();
  std::map<double, std::pair<double, double>> by_n;  // n → (sum, count)
  for (const auto& row : read_table(cell / "rate.csv")) {
    if (!row.count(loss) || row.at(loss).empty()) continue;
    auto& [sum, count] = by_n[std::stod(row.at(rc.n.name))];
    sum += std::stod(row.at(loss));
    count += 1.0;
  }
  if (!by_n.empty())
    out += "; mean loss " + num(by_n.begin()->second.first / by_n.begin()->second.second, 3) + " at n = " + num(by_n.begin()->first) + ", " +
           num(by_n.rbegin()->second.first / by_n.rbegin()->second.second, 3) + " at n = " + num(by_n.rbegin()->first);
  return out + last;
}
}  // namespace

Claim claim_eq_4_17_4_20(const LedgerContext& c) {
  std::string numbers;
  std::error_code ec;
  std::vector<fs::path> cells;
  for (const auto& e : fs::directory_iterator(fs::path(c.recorded) / "circle", ec))
    if (e.path().filename().string().rfind("loss_", 0) == 0) cells.push_back(e.path());
  std::sort(cells.begin(), cells.end());
  for (const fs::path& cell : cells) numbers += (numbers.empty() ? "" : "; ") + loss_cell(cell);
  const ReadingVerdict one =
      cells.empty() ? ReadingVerdict{"one sample", Verdict::not_run, "no recorded loss sweep (recorded/circle/loss_*) with api.iterations > 1"}
                    : ReadingVerdict{"one sample", Verdict::not_checkable,
                                     "the horizon term 2γ/(1 − γ)² γ^{K−1} R_max exceeds any loss for K < 22 (γ = 0.9) and the n-term's "
                                     "constant is unknown; measured: " + numbers};
  return {"eqs. 4.17 / 4.20", "Theorem 4.4's loss rate", "6641 and 6707",
          "the two printed exponents, and what Theorem 4.3 (linear in ‖ε_k‖_{2,ν}) gives from Theorem 4.2 (4.11)", Verdict::fails,
          "(4.17) states n^{−1/(2(1+2α))}, its proof ends with (4.20) n^{−1/(1+2α)}: at α = 0.5 −0.25 against −0.5. (4.20) is "
          "what (4.11) and Theorem 4.3 give; (4.17) is the rate if (4.11) bounded the squared norm, as in [5]/[35]. The "
          "chain-walk slope above (" +
              num(c.rate_slope(), 3) + ") is near the squared reading by the range's accident (DEVIATIONS T8), so no measurement "
              "here prefers either",
          {},
          {},
          {},
          {one, {"expectation", Verdict::not_run, "the exact expectation serves the state-independent π₀ only (K = 1)"}}};
}

}  // namespace apibrm::theory
