// Chapter 5's sparsity claims (thesis lines 8152-8153, 8241-8242, 8520-8522, 8690-8692,
// 8735-8737): the support vectors stay below 5 % or 10 % of the samples, judged per reading of the
// recorded readings matrix (experiments/scripts/readings_study.py). Support vectors are |S ∪ E|
// (β ≠ 0); where only the margin vectors |S| satisfy the claim the verdict says so (DEVIATIONS E7).
// The bicycle's are judged under the exact readings at 50 s: the low-rank reading's column (500 s)
// counts the samples off the flat part of a fit on 200 landmarks, not the exact dual's support.
#include "claims/ledger.h"
#include "claims/reading_study.h"
#include "claims/tuned.h"
#include "experiments/run_results.h"

namespace apibrm::theory {

namespace {
struct Sparsity {
  std::string domain, config, where;
  double claim;
};

ReadingVerdict sparsity_verdict(const LedgerContext& ctx, const Sparsity& st, const std::string& reading) {
  const Estimate sv = recorded_estimate(ctx.recorded, reading, st.config, experiments::result_fields().support_fraction_last.name);
  const Estimate margin = recorded_estimate(ctx.recorded, reading, st.config, experiments::result_fields().margin_fraction_last.name);
  Verdict verdict = threshold_verdict(sv, st.claim, false);
  if (verdict != Verdict::holds && threshold_verdict(margin, st.claim, false) == Verdict::holds) verdict = Verdict::holds_for_margin_only;
  return {reading, verdict, sv.seeds == 0 ? "not run" : sv.text() + ", |S|/n " + num(margin.mean, 3)};
}

// At the cell the grid search chose under the sparsity constraint, on its confirmation seeds.
ReadingVerdict tuned_sparsity(const LedgerContext& ctx, const Sparsity& st, const TunedSetup& t) {
  const auto sv = tuned_cell(ctx.recorded, t.setup, true, experiments::result_fields().support_fraction_last.name);
  if (!sv) return {t.column, Verdict::not_run, ""};
  if (sv->cell.empty()) return {t.column, Verdict::fails, "no cell of the grid is below " + num(100 * st.claim) + " % on the screening seeds"};
  const Estimate e = estimate_of(sv->values);
  if (e.seeds > 0 && e.high == 0.0)  // no support vector on any confirmation seed: Q̂ is its bias term alone
    return {t.column, Verdict::not_checkable,
            "degenerate: the chosen cell " + cell_text(sv->cell) + " has no support vector on any of its " + std::to_string(e.seeds) +
                " confirmation seeds (Q̂ is the bias alone), so it is not a sparse solution; parameter_study.py's sparse selection "
                "now requires n_support_last >= 1"};
  const Estimate margin = estimate_of(tuned_cell(ctx.recorded, t.setup, true, experiments::result_fields().margin_fraction_last.name)->values);
  Verdict verdict = threshold_verdict(e, st.claim, false);
  if (verdict != Verdict::holds && threshold_verdict(margin, st.claim, false) == Verdict::holds) verdict = Verdict::holds_for_margin_only;
  // What the sparse cell learns beside its sparsity: a cell with no support vector is sparse and
  // learns nothing (the absorbing pendulum at ε = 0.1).
  const Estimate learned = estimate_of(tuned_cell(ctx.recorded, t.setup, true, sv->metric)->values);
  return {t.column, verdict,
          "at " + cell_text(sv->cell) + ": " + e.text() + ", |S|/n " + num(margin.mean, 3) + "; there " + sv->metric + " " + learned.text()};
}

Claim sparsity_claim(const LedgerContext& ctx, const Sparsity& st) {
  Claim c{"§5 sparsity", "the support vectors stay below " + num(100 * st.claim) + " % of the samples (" + st.domain + ")", st.where,
          "the readings matrix of `" + st.config +
              "` (experiments/scripts/readings_study.py): final |S ∪ E|/n (β ≠ 0), mean ± 95 % CI over the seeds, and |S|/n "
              "(margin vectors only, DEVIATIONS E7)",
          Verdict::not_run, "", {}, "no support vectors (a controller)"};
  judge_by_reading(c, ctx.recorded, [&](const std::string& reading) { return sparsity_verdict(ctx, st, reading); });
  for (const TunedSetup& t : tuned_setups(st.config)) c.tuned.push_back(tuned_sparsity(ctx, st, t));
  return c;
}
}  // namespace

Claim claim_sparsity_pendulum(const LedgerContext& c) {
  return sparsity_claim(c, {"inverted pendulum", "inverted_pendulum_online", "8152-8153", 0.05});
}
Claim claim_sparsity_cart_pole(const LedgerContext& c) {
  return sparsity_claim(c, {"cart-pole", "cart_pole_online", "8241-8242", 0.10});
}
Claim claim_sparsity_car(const LedgerContext& c) {
  return sparsity_claim(c, {"car on the hill", "car_on_hill_online", "8520-8522", 0.10});
}
Claim claim_sparsity_bicycle_balance(const LedgerContext& c) {
  return sparsity_claim(c, {"bicycle balancing, 50 s of the thesis' 500 s under the exact readings", "bicycle_balance_online", "8690-8692", 0.05});
}
Claim claim_sparsity_bicycle_ride(const LedgerContext& c) {
  return sparsity_claim(c, {"bicycle riding, 50 s of the thesis' 500 s under the exact readings", "bicycle_ride_online", "8735-8737", 0.05});
}

}  // namespace apibrm::theory
