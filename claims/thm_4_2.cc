// Theorem 4.2 (thesis lines 6388-6420): ‖Q̂ − T^πQ̂‖_{2,ν} ≤ c(δ) n^{−1/(1+2α)} with
// λ_n = (1/(n‖Q^π‖²_H))^{1/(1+2α)}. An upper bound with an unknown constant: the row reports the
// chain-walk slope (LedgerContext::rate_slope) and the recorded pendulum sweep, verdict not checkable.
// Its testbed verdicts read the circle study (recorded/circle, docs/results/circle/README.md):
//   one sample  — fails when the one-sample population minimiser's residual (floor/floor_nN.csv,
//                 ε = svr.epsilon) at the largest N is above what the bound's exponent allows from
//                 the smallest N, and the measured mean of cell b2_q2_d1 at its largest n is on it
//                 (≥ 0.9 × the smallest floor; of b2_q2_d1 or b2_q2_d1_lr, whichever reaches the larger
//                 n): a positive limit no c·n^{−r} stays above;
//   expectation — holds (consistent) when, in every recorded `_ex` cell, each local slope of the
//                 residual from n = 400 on is steeper than the printed exponent (its interval's upper
//                 end below it), undecided otherwise. ε = 10⁻⁵ of these cells was chosen from their
//                 results, so a cell is judged on its confirmation `_ex_sN` (`check rate --seed-stream
//                 N`, fresh data sets) where one is recorded, and said to be unconfirmed otherwise.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include <map>
#include "claims/ledger.h"
#include "claims/recorded.h"
#include "theory_checks/rate_tables.h"
#include "theory_checks/truth_tables.h"

namespace apibrm::theory {

namespace {
// The residual's fitted slope in a recorded pendulum sweep's _fit.csv, "slope [low, high]", or "".
std::string recorded_slope(const std::string& recorded, const std::string& name, double* bound = nullptr) {
  const RateFitColumns& c = rate_fit_columns();
  const auto value = [](const std::map<std::string, std::string>& row, const std::string& key) {
    const auto it = row.find(key);
    return it == row.end() || it->second.empty() ? std::nan("") : std::stod(it->second);
  };
  for (const auto& row : read_table(std::filesystem::path(recorded) / name))
    if (row.count(c.quantity.name) && row.at(c.quantity.name) == rate_columns().residual.name && !std::isnan(value(row, c.slope.name))) {
      if (bound) *bound = value(row, c.bound_exponent.name);
      return num(value(row, c.slope.name), 3) + " [" + num(value(row, c.ci_low.name), 3) + ", " + num(value(row, c.ci_high.name), 3) + "]";
    }
  return "";
}

// The recorded pendulum sweeps (docs/RESULTS.md, "Theorem 4.2 rate on the inverted pendulum"), each
// named by its bias form (DEVIATIONS K1): the λ_n and fixed-C sweeps under the absorbing form, and the
// fixed-C sweep under the printed form, today's default.
std::string pendulum_sweep(const std::string& recorded) {
  double bound = 0;
  const std::string lambda = recorded_slope(recorded, "inverted_pendulum_rate_lambda_fit.csv", &bound);
  if (lambda.empty()) return "; no recorded pendulum sweep at " + recorded + "/inverted_pendulum_rate_lambda_fit.csv";
  std::string out = "; the recorded pendulum sweeps (" + recorded + "/inverted_pendulum_rate_*_fit.csv), under the absorbing bias form (K1): "
                    "the λ_n rule, slope " + lambda + " against " + num(bound, 3);
  const std::string fixed = recorded_slope(recorded, "inverted_pendulum_rate_fixed_fit.csv");
  if (!fixed.empty()) out += ", fixed C " + fixed;
  const std::string printed = recorded_slope(recorded, "inverted_pendulum_rate_fixed_thesis_bias_fit.csv");
  if (!printed.empty()) out += "; under the printed bias form (the default), fixed C " + printed + ": the residual does not decay";
  return out;
}
namespace fs = std::filesystem;

// (N, residual) of the one-sample population minimisers recorded in circle/floor/floor_nN.csv.
std::vector<std::pair<double, double>> one_sample_floors(const fs::path& circle) {
  std::vector<std::pair<double, double>> out;
  const auto& cols = truth_floor_table().columns();  // next_state_law, n, lambda, C, residual, q_error
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(circle / "floor", ec)) {
    if (e.path().filename().string().rfind("floor_n", 0) != 0) continue;  // floor_eps…: another ε
    for (const auto& row : read_table(e.path()))
      if (row.count(cols[0].name) && row.at(cols[0].name) == "one sample")
        out.push_back({std::stod(row.at(cols[1].name)), std::stod(row.at(cols[4].name))});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The mean residual of a cell's rate.csv at its largest n: (n, mean); (0, 0) when none.
std::pair<double, double> last_mean(const fs::path& cell) {
  const RateColumns& c = rate_columns();
  double n_max = 0.0, sum = 0.0, count = 0.0;
  const auto rows = read_table(cell / "rate.csv");
  for (const auto& r : rows) n_max = std::max(n_max, std::stod(r.at(c.n.name)));
  for (const auto& r : rows)
    if (std::stod(r.at(c.n.name)) == n_max) sum += std::stod(r.at(c.residual.name)), count += 1.0;
  return {n_max, count > 0 ? sum / count : 0.0};
}

ReadingVerdict one_sample_verdict(const fs::path& circle) {
  const auto floors = one_sample_floors(circle);
  std::error_code ec;
  const bool low_rank = fs::exists(circle / "b2_q2_d1_lr" / "rate.csv", ec);
  auto [n, mean] = fs::exists(circle / "b2_q2_d1" / "rate.csv", ec) ? last_mean(circle / "b2_q2_d1") : std::pair<double, double>{0.0, 0.0};
  if (low_rank)
    if (const auto lr = last_mean(circle / "b2_q2_d1_lr"); lr.first > n) std::tie(n, mean) = lr;
  if (floors.size() < 2 || n == 0.0) return {"one sample", Verdict::not_run, "no recorded floors or cell b2_q2_d1 under " + circle.string()};
  std::string f;
  double lowest = floors.front().second;
  for (const auto& [N, r] : floors) f += (f.empty() ? "" : ", ") + num(r, 3) + " (N = " + num(N, 7) + ")", lowest = std::min(lowest, r);
  const double allowed = floors.front().second * std::pow(floors.back().first / floors.front().first, -0.5);  // α = ½ for b = 2
  const bool floor = floors.back().second > allowed && mean >= 0.9 * lowest;
  return {"one sample", floor ? Verdict::fails : Verdict::undecided,
          "the one-sample population minimiser's residual at λ_N stays " + f + " where n^{−1/(1+2α)} would have fallen to " +
              num(allowed, 3) + "; measured mean " + num(mean, 3) + " at n = " + num(n, 7) +
              " (b = 2, q = 2): the residual tends to a positive limit, eq. 3.26's Jensen bias (DEVIATIONS T15)"};
}

// The `_ex` cells to judge, each with its label: its confirmation `_ex_sN` (the largest N) where one
// is recorded, else the cell itself, said to be unconfirmed.
std::vector<std::pair<fs::path, std::string>> judged_ex_cells(const fs::path& circle) {
  std::vector<fs::path> cells;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(circle, ec))
    if (e.path().filename().string().ends_with("_ex")) cells.push_back(e.path());
  std::sort(cells.begin(), cells.end());
  std::vector<std::pair<fs::path, std::string>> out;
  for (const fs::path& cell : cells) {
    const std::string name = cell.filename().string();
    fs::path confirmation;
    for (int stream = 2; stream < 100; ++stream)
      if (fs::exists(circle / (name + "_s" + std::to_string(stream)) / "rate_local.csv", ec))
        confirmation = circle / (name + "_s" + std::to_string(stream));
    if (confirmation.empty())
      out.push_back({cell, name + " (unconfirmed: ε chosen on these seeds)"});
    else
      out.push_back({confirmation, confirmation.filename().string() + " (confirms " + name + " on fresh seeds)"});
  }
  return out;
}

ReadingVerdict expectation_verdict(const fs::path& circle) {
  const auto& cols = rate_local_table().columns();  // quantity, power, n_low, n_high, local_slope, ci_low, ci_high
  const RateFitColumns& fc = rate_fit_columns();
  std::string numbers;
  bool all = true, any = false;
  for (const auto& [cell, label] : judged_ex_cells(circle)) {
    double bound = -0.5;
    for (const auto& r : read_table(cell / "rate_fit.csv"))
      if (r.at(fc.quantity.name) == rate_columns().residual.name && r.at(fc.power.name) == "1") bound = std::stod(r.at(fc.bound_exponent.name));
    double steepest = 0.0, slowest = -1e9;
    for (const auto& r : read_table(cell / "rate_local.csv")) {
      if (r.at(cols[0].name) != rate_columns().residual.name || r.at(cols[1].name) != "1" || std::stod(r.at(cols[2].name)) < 400) continue;
      const double slope = std::stod(r.at(cols[4].name)), high = r.at(cols[6].name).empty() ? 0.0 : std::stod(r.at(cols[6].name));
      steepest = std::min(steepest, slope), slowest = std::max(slowest, slope), any = true;
      all = all && high < bound;
    }
    const auto [n, mean] = last_mean(cell);
    numbers += (numbers.empty() ? "" : "; ") + label + ": " + num(mean, 3) + " at n = " + num(n, 7) + ", local slopes from n = 400 " +
               num(steepest, 3) + " … " + num(slowest, 3) + " against " + num(bound, 3);
  }
  if (!any) return {"expectation", Verdict::not_run, "no recorded _ex cell under " + circle.string()};
  return {"expectation", all ? Verdict::holds : Verdict::undecided,
          numbers + (all ? ": every local slope steeper than the printed exponent, no floor (consistent with the bound)" : "")};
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
              "range, and the chain walk (finite, α = 0) does not meet Assumption 4.3's power law; the closeness to "
              "−1/(2(1+2α)) = −0.25 is the range's (the sweep to n = 51 200 has slope −0.48 and is no power law on any range, "
              "DEVIATIONS T8, T16); the testbed column decides on the circle" +
              pendulum_sweep(c.recorded),
          {},
          {},
          {},
          {one_sample_verdict(fs::path(c.recorded) / "circle"), expectation_verdict(fs::path(c.recorded) / "circle")}};
}

}  // namespace apibrm::theory
