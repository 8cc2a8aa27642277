// Chapter 5's performance claims, judged per reading of the readings matrix against the reference
// controllers (docs/RESULTS.md §5): the pendulum (line 8136), the cart-pole (8234-8236) and the
// bicycle (8683-8686) balance, the car reaches the top from (−0.5, 0) (Fig. 5.18, lines 8461,
// 8480), the bicycle rides to the goal (Fig. 5.25, lines 8745-8748).
//   balancing: the survived fraction of the evaluation episodes (the config's grid, runs and cap)
//              must reach 90 % of the reference controller's, which shows what is recoverable;
//   the goal:  the final greedy trajectory reaches the goal in at least half of the seeds ("a
//              typical trajectory").
// A verdict is decided only when the 95 % interval over the seeds lies on one side (Student t for
// the survived fraction, Clopper-Pearson for the 0/1 goal outcome of each seed). A reading whose
// seeds were continued sequentially (READING/CONFIG.sequential.json, readings_study.py
// --sequential) is judged at the plan's looks instead, like a tuned cell, and says at which look.
#include <algorithm>
#include <cmath>

#include "claims/ledger.h"
#include "claims/reading_study.h"
#include "claims/tuned.h"
#include "claims/recorded.h"
#include "experiments/run_results.h"
#include "experiments/sweep_columns.h"
#include "theory_checks/seed_statistics.h"

namespace apibrm::theory {

namespace {

struct Performance {
  std::string id, statement, where, config, statistic, what, label;
  bool relative;     // the threshold is `level` × the reference controller's mean
  double level;
  bool binary;       // the statistic is a 0/1 outcome per seed (Clopper-Pearson)
  std::string judged_at{};  // a reading that judges the claim in the defaults' place when recorded
};

// The bicycle's full 500 s runs fit only under the low-rank solver (DEVIATIONS I7); every other
// reading runs it for 50 s (docs/RESULTS.md §3).
const std::string kFullBicycle = "low_rank_500s";

// The verdict at the cell the grid search chose for the claim's metric, confirmed on its own seeds
// (and, when the sparsity-constrained selection chose another cell, that cell's verdict beside it).
// Mixed seed outcomes (some seeds reach the threshold, some do not) said as such: "on k of n seeds
// [Clopper-Pearson 95 %], X on those", beside the mean with its wide interval.
std::string success_text(const std::vector<double>& v, double threshold, bool binary) {
  if (binary || v.empty()) return "";
  const SuccessSummary s = success_summary(v, threshold);
  if (s.successes == 0 || s.successes == s.seeds) return "";
  return "; at or above the threshold on " + std::to_string(s.successes) + " of " + std::to_string(s.seeds) + " seeds [" + num(s.low, 2) +
         ", " + num(s.high, 2) + "], " + num(s.success_mean, 3) + " on those";
}

// A sequentially confirmed cell's verdict is its deciding look's (selection.csv), said with the look;
// one confirmed on all its seeds at once is judged by the 95 % interval over them.
Verdict tuned_verdict(const TunedCell& c, const Estimate& e, double threshold, std::string& numbers) {
  if (c.decision.empty()) return threshold_verdict(e, threshold, true);
  const std::string look = " [" + num(c.look_low, 3) + ", " + num(c.look_high, 3) + "] at " + std::to_string(c.look_n) + " seeds";
  if (c.decision == "above" || c.decision == "below") {
    numbers += "; decided at look " + std::to_string(c.decided_at) + " of the sequential confirmation," + look;
    return c.decision == "above" ? Verdict::holds : Verdict::fails;
  }
  if (c.decision == "undecided")
    numbers += "; undecided at the sequential confirmation's cap," + look + ": it could detect an effect of " + num(c.cap_half_width, 2) +
               ", a decision at this mean would need " +
               (std::isfinite(c.seeds_needed) ? "about " + std::to_string(static_cast<long>(c.seeds_needed)) + " seeds" : "more seeds than any cap (the mean is the threshold)");
  else
    numbers += "; the sequential confirmation is " + c.decision + " (more seeds to run, or a run that did not finish)";
  return Verdict::undecided;
}

// A reading's seeds run sequentially (readings_study.py --sequential) are judged like a tuned cell's:
// the plan's looks in seed order, the verdict the deciding look's.
TunedCell sequential_cell(const SequentialPlan& plan, const std::vector<double>& v, double threshold) {
  const SequentialVerdict s = confirm_sequentially(plan, v, threshold);
  TunedCell c;
  c.decision = s.pending ? "pending" : to_string(s.decision);
  c.decided_at = s.decided_at;
  c.look_n = s.looks.empty() ? 0 : s.looks.back().seeds;
  c.look_low = s.looks.empty() ? 0.0 : s.looks.back().low;
  c.look_high = s.looks.empty() ? 0.0 : s.looks.back().high;
  c.cap_half_width = s.cap_half_width;
  c.seeds_needed = s.seeds_needed;
  return c;
}

ReadingVerdict reading_performance(const LedgerContext& ctx, const Performance& p, const std::string& reading, double threshold) {
  const std::vector<double> v = recorded_values(ctx.recorded, reading, p.config, p.statistic, p.binary);
  const Estimate e = estimate_of(v, p.binary);
  if (!e.seeds) return ReadingVerdict{reading, Verdict::not_run, e.text()};
  std::string numbers = p.label + " " + e.text() + success_text(v, threshold, p.binary);
  const auto plan = reading == "reference" ? std::nullopt : recorded_plan(ctx.recorded, reading, p.config);
  if (!plan || static_cast<int>(v.size()) < plan->looks.front()) return ReadingVerdict{reading, threshold_verdict(e, threshold, true), numbers};
  const Verdict verdict = tuned_verdict(sequential_cell(*plan, v, threshold), e, threshold, numbers);
  return ReadingVerdict{reading, verdict, numbers};
}

ReadingVerdict tuned_performance(const LedgerContext& ctx, const Performance& p, const TunedSetup& t, double threshold) {
  const auto alone = tuned_cell(ctx.recorded, t.setup, false, p.statistic);
  if (!alone || alone->cell.empty()) return {t.column, Verdict::not_run, ""};
  const Estimate e = estimate_of(alone->values, p.binary);
  std::string numbers = "at " + cell_text(alone->cell) + ": " + p.label + " " + e.text() + success_text(alone->values, threshold, p.binary);
  const Verdict verdict = alone->metric == p.statistic ? tuned_verdict(*alone, e, threshold, numbers) : threshold_verdict(e, threshold, true);
  const auto sparse = tuned_cell(ctx.recorded, t.setup, true, p.statistic);
  if (sparse && !sparse->cell.empty() && sparse->cell != alone->cell) {
    const Estimate s = estimate_of(sparse->values, p.binary);
    numbers += "; under the sparsity claim, at " + cell_text(sparse->cell) + ": " + to_string(threshold_verdict(s, threshold, true)) + ", " + p.label + " " + s.text();
  }
  return {t.column, verdict, numbers};
}

// The ok rows' `column` of a recorded sweep.csv, in row order (of one phase, when given).
std::vector<std::string> sweep_column(const std::string& file, const std::string& column, const std::string& phase = "") {
  std::vector<std::string> out;
  const experiments::SweepDocs& d = experiments::sweep_docs();
  for (const auto& row : read_table(file)) {
    const auto status = row.find(d.status.name), v = row.find(column), ph = row.find(d.phase.name);
    if (!phase.empty() && (ph == row.end() || ph->second != phase)) continue;
    if (status != row.end() && status->second == "ok" && v != row.end() && !v->second.empty()) out.push_back(v->second);
  }
  return out;
}

// What the bicycle's 500 s verdicts rest on (docs/RESULTS.md §8): the low-rank solver's greedy policy
// against the exact solver's at the thesis' σ (measured on the balancing task), and, for balancing,
// the exact solver's own verdict at σ × ¼, where the two solvers agree.
std::string low_rank_basis(const LedgerContext& ctx, const Performance& p, double threshold) {
  const experiments::ResultFields& f = experiments::result_fields();
  const std::string folder = ctx.recorded + "/low_rank_agreement/";
  const std::vector<std::string> ranks = sweep_column(folder + "bicycle/sweep.csv", f.rank_last.name);
  const std::vector<std::string> agree = sweep_column(folder + "bicycle/sweep.csv", f.exact_agreement_last.name);
  if (ranks.empty() || ranks.size() != agree.size()) return "";
  std::string out = "; the 500 s verdict rests on the low-rank solver, whose greedy action is the exact solver's on a fraction of the "
                    "evaluation states at the thesis' σ of";
  for (size_t i = 0; i < ranks.size(); ++i) out += std::string(i ? "," : "") + " " + num(100 * std::stod(agree[i]), 2) + " % (m = " + ranks[i] + ")";
  out += " (balancing, docs/results/low_rank_agreement/bicycle)";
  if (p.statistic != f.survived_fraction.name) return out;
  std::vector<double> quarter;
  for (const std::string& v : sweep_column(folder + "bicycle_sigma_quarter_exact/sweep.csv", f.survived_fraction.name)) quarter.push_back(std::stod(v));
  if (quarter.empty()) return out;
  double lo = 1, hi = 0;
  for (const std::string& v : sweep_column(folder + "bicycle_sigma_quarter/sweep.csv", f.exact_agreement_last.name, "confirm"))
    lo = std::min(lo, std::stod(v)), hi = std::max(hi, std::stod(v));
  const Estimate e = estimate_of(quarter);
  return out + "; the exact solver at σ × ¼ (500 s" + (hi >= lo ? ", where its low-rank run agrees on " + num(100 * lo, 3) + "-" + num(100 * hi, 3) + " %" : std::string()) +
         "): survived " + e.text() + ", " + to_string(threshold_verdict(e, threshold, true));
}

Claim performance_claim(const LedgerContext& ctx, const Performance& p) {
  const bool binary = p.binary;
  const Estimate ref = recorded_estimate(ctx.recorded, "reference", p.config, p.statistic, binary);
  const double threshold = p.relative ? p.level * ref.mean : p.level;
  Claim c{p.id, p.statement, p.where,
          "the readings matrix of `" + p.config + "` (Method-2, experiments/scripts/readings_study.py): " + p.what +
              ", mean ± 95 % CI over the seeds, against " + (p.relative ? num(100 * p.level) + " % of the reference controller's" : num(p.level)) +
              " (threshold " + num(threshold, 3) + ")",
          Verdict::not_run, "", {}, p.label + " " + ref.text()};
  if (p.relative && ref.seeds == 0) {
    c.verdict = Verdict::not_checkable;
    c.numbers = "no reference controller recorded (readings_study.py --readings reference)";
    return c;
  }
  c.threshold = Claim::Threshold{p.config, p.statistic, threshold, p.binary};
  judge_by_reading(c, ctx.recorded, [&](const std::string& reading) { return reading_performance(ctx, p, reading, threshold); });
  if (!p.judged_at.empty()) {
    judge_at_reading(c, p.judged_at, "at 500 s under the low-rank solver");
    c.numbers += low_rank_basis(ctx, p, threshold);
  }
  for (const TunedSetup& t : tuned_setups(p.config)) c.tuned.push_back(tuned_performance(ctx, p, t, threshold));
  return c;
}

const std::string kBalance = "the survived fraction of the evaluation episodes";
const std::string kGoal = "the fraction of seeds whose final greedy trajectory reaches the goal";

}  // namespace

Claim claim_pendulum_balancing(const LedgerContext& c) {
  return performance_claim(c, {"§5.6 balancing", "online API-BRMε balances the inverted pendulum (score over a grid of initial states, up to 3000 steps)",
                               "8136-8137", "inverted_pendulum_online", experiments::result_fields().survived_fraction.name, kBalance, "survived", true, 0.9, false});
}
Claim claim_cart_pole_balancing(const LedgerContext& c) {
  return performance_claim(c, {"§5.7 balancing", "online API-BRMε balances the cart-pole (score over a grid of initial states, up to 3000 steps)",
                               "8234-8236", "cart_pole_online", experiments::result_fields().survived_fraction.name, kBalance, "survived", true, 0.9, false});
}
Claim claim_car_top(const LedgerContext& c) {
  return performance_claim(c, {"§5.8 goal", "a typical trajectory of the learned policy from (−0.5, 0) reaches the top of the hill (Fig. 5.18)",
                               "8461, 8480", "car_on_hill_online", experiments::result_fields().trajectory_goal.name, kGoal, "goal in", false, 0.5, true});
}
Claim claim_bicycle_balancing(const LedgerContext& c) {
  return performance_claim(c, {"§5.9 balancing", "online API-BRMε balances the bicycle (score over S₀ = {(0, 0, 0, 0, ψ₀)}; 500 s under the low-rank solver, 50 s under the other readings)",
                               "8683-8686", "bicycle_balance_online", experiments::result_fields().survived_fraction.name, kBalance, "survived", true, 0.9, false, kFullBicycle});
}
Claim claim_bicycle_riding(const LedgerContext& c) {
  return performance_claim(c, {"§5.9 goal", "the final policy rides the bicycle to the goal at (1000, 0) (Fig. 5.25; 500 s under the low-rank solver, 50 s under the other readings)",
                               "8745-8748", "bicycle_ride_online", experiments::result_fields().trajectory_goal.name, kGoal, "goal in", false, 0.5, true, kFullBicycle});
}

}  // namespace apibrm::theory
