// Chapter 5's comparative claims, judged per reading (docs/RESULTS.md §6): API-BRMε against a
// baseline on the same config and the same seeds, so on the same data where the data are offline.
//   API-BRMε's rows:  the readings matrix, RECORDED/readings/READING/CONFIG.seeds.csv; a config the
//                     matrix does not hold takes, for the defaults only, the api_brm rows of the
//                     comparison (apibrm compare runs the binary's defaults, the matrix's "defaults").
//   the baseline's:   apibrm compare's table, RECORDED/comparisons/CONFIG.comparison.csv (a
//                     baseline does not depend on API-BRMε's readings).
// The statistic is paired by seed, d_s = API-BRMε's − the baseline's (the other way round when
// lower is better). "API-BRMε does better" holds when the 95 % t interval of the mean of d lies
// above 0, fails when it lies below, and is undecided when it straddles 0. Beside it, as Agarwal et
// al. (2021) report RL results: the probability that a seed of API-BRMε does better than one of the
// baseline, with a stratified bootstrap interval, and the interquartile mean where a few seeds
// dominate a mean. At a tuned cell confirmed sequentially (apibrm sweep --confirm-looks) the seeds
// the pair has were set by the threshold claim's looks, so the difference is judged at the same
// looks with a Bonferroni t interval (level 1 − α/K at each of the K looks: valid whichever look
// the threshold claim stopped at) and the row says at which look it was decided; so is a reading
// continued sequentially (READING/CONFIG.sequential.json, readings_sequential.py).
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>

#include "claims/ledger.h"
#include "claims/reading_study.h"
#include "claims/recorded.h"
#include "claims/tuned.h"
#include "core/rl/result_columns.h"
#include "experiments/run_results.h"
#include "theory_checks/seed_statistics.h"

namespace apibrm::theory {

namespace {

namespace fs = std::filesystem;

struct Comparative {
  std::string id, statement, where, config, baseline, statistic, label;
  bool higher_is_better;
  bool defaults_only;  // the statistic exists in the comparison only (learning time)
};

using BySeed = std::map<long, double>;

BySeed column(const fs::path& file, const std::string& statistic, const std::string& algorithm = "") {
  BySeed out;
  for (const auto& row : read_table(file)) {
    if (!algorithm.empty() && row.at(experiments::result_fields().algorithm.name) != algorithm) continue;
    const auto it = row.find(statistic);
    if (it == row.end() || it->second.empty()) continue;
    out[std::stol(row.at(result_docs().seed.name))] = std::stod(it->second);
  }
  return out;
}

std::vector<double> values_of(const BySeed& m) {
  std::vector<double> v;
  for (const auto& [seed, x] : m) v.push_back(x);
  return v;
}

// The mean's text, and the interquartile mean beside it where a few seeds dominate the mean: where
// trimming the ⌊n/4⌋ lowest and highest seeds moves it by more than half its interval's half-width.
std::string with_iqm(const std::vector<double>& v) {
  const Estimate e = estimate_of(v);
  if (v.size() < 4) return e.text();
  const double iqm = interquartile_mean(v);
  return std::abs(iqm - e.mean) > 0.5 * (e.high - e.mean) ? e.text() + ", IQM " + num(iqm, 3) : e.text();
}

// rliable's probability of improvement over the seeds (unpaired: every seed of one against every
// seed of the other), with its stratified bootstrap interval (theory_checks/seed_statistics.h).
std::string improvement_text(const std::vector<double>& ours, const std::vector<double>& theirs, const Comparative& p) {
  if (ours.size() < 2 || theirs.size() < 2) return "";
  const BootstrapEstimate e = p.higher_is_better ? probability_of_improvement_interval(ours, theirs, 2000, 1)
                                                 : probability_of_improvement_interval(theirs, ours, 2000, 1);
  return ", P(API-BRMε better) " + num(e.value, 2) + " [" + num(e.low, 2) + ", " + num(e.high, 2) + "]";
}

// The paired difference judged at the looks of a sequential plan, Bonferroni-corrected: the verdict
// and the words that say where it was decided.
std::pair<Verdict, std::string> sequential_difference(const std::vector<double>& d, SequentialPlan plan) {
  plan.correction = LookCorrection::bonferroni;
  const SequentialVerdict v = confirm_sequentially(plan, d, 0.0);
  const Look& last = v.looks.back();
  const std::string at = num(last.mean, 3) + " [" + num(last.low, 3) + ", " + num(last.high, 3) + "] at " + std::to_string(last.seeds) + " seeds";
  const std::string of = " of " + std::to_string(plan.looks.size()) + " (Bonferroni t over the confirmation's looks)";
  if (v.decision != Side::undecided)
    return {v.decision == Side::above ? Verdict::holds : Verdict::fails, "; the difference decided at look " + std::to_string(v.decided_at) + of + ", " + at};
  if (v.pending) return {Verdict::undecided, "; the difference's sequential confirmation is pending after look " + std::to_string(last.look) + of + ", " + at};
  return {Verdict::undecided, "; the difference undecided at the cap, look " + std::to_string(last.look) + of + ", " + at};
}

ReadingVerdict paired(const std::string& reading, const BySeed& ours, const BySeed& theirs, const Comparative& p,
                      const std::optional<SequentialPlan>& plan = std::nullopt) {
  std::vector<double> d, a, b;
  for (const auto& [seed, x] : ours)
    if (theirs.count(seed)) {
      d.push_back(p.higher_is_better ? x - theirs.at(seed) : theirs.at(seed) - x);
      a.push_back(x);
      b.push_back(theirs.at(seed));
    }
  if (d.empty()) return {reading, Verdict::not_run, "not run"};
  const Estimate e = estimate_of(d);
  Verdict verdict = e.low > 0 ? Verdict::holds : e.high < 0 ? Verdict::fails : Verdict::undecided;
  std::string looks;
  if (plan && d.size() >= static_cast<size_t>(plan->looks.front())) std::tie(verdict, looks) = sequential_difference(d, *plan);
  return {reading, verdict,
          p.label + " API-BRMε " + with_iqm(a) + " against " + p.baseline + " " + with_iqm(b) + ", paired difference " + e.text() +
              improvement_text(a, b, p) + looks};
}

// API-BRMε at the grid search's cell, on its confirmation seeds, against the baseline run on the
// same seeds (parameter_study.py's apibrm compare), paired by seed.
ReadingVerdict tuned_comparison(const LedgerContext& ctx, const Comparative& p, const TunedSetup& t) {
  if (p.defaults_only) return {t.column, Verdict::not_run, ""};
  const auto cell = tuned_cell(ctx.recorded, t.setup, false, p.statistic);
  if (!cell || cell->cell.empty()) return {t.column, Verdict::not_run, ""};
  BySeed ours;
  for (size_t i = 0; i < cell->values.size(); ++i) ours[cell->seeds[i]] = cell->values[i];
  ReadingVerdict v =
      paired(t.column, ours, column(tuned_baselines_file(ctx.recorded, t.setup), p.statistic, p.baseline), p, tuned_plan(ctx.recorded, t.setup));
  if (v.verdict != Verdict::not_run) v.numbers = "at " + cell_text(cell->cell) + ": " + v.numbers;
  return v;
}

Claim comparative_claim(const LedgerContext& ctx, const Comparative& p) {
  const fs::path table = fs::path(ctx.recorded) / "comparisons" / (p.config + ".comparison.csv");
  const BySeed theirs = column(table, p.statistic, p.baseline);
  Claim c{p.id, p.statement, p.where,
          "API-BRMε (readings matrix of `" + p.config + "`) against " + p.baseline + " (apibrm compare, " + table.filename().string() +
              "), " + p.label + " paired by seed, 95 % t interval of the difference" + (p.higher_is_better ? "" : " (lower is better)"),
          Verdict::not_run, "", {}, p.baseline + " " + estimate_of(values_of(theirs)).text()};
  c.comparison = Claim::Comparison{p.config, p.statistic, p.baseline, p.higher_is_better};
  if (theirs.empty()) {
    c.verdict = Verdict::not_checkable;
    c.numbers = "no recorded comparison at " + table.string() + " (apibrm compare, docs/RESULTS.md §6)";
    return c;
  }
  judge_by_reading(c, ctx.recorded, [&](const std::string& reading) {
    const fs::path study = fs::path(ctx.recorded) / "readings" / reading / (p.config + ".seeds.csv");
    BySeed ours = p.defaults_only ? BySeed{} : column(study, p.statistic);
    if (ours.empty() && reading == "defaults") ours = column(table, p.statistic, "api_brm");
    return paired(reading, ours, theirs, p, recorded_plan(ctx.recorded, reading, p.config));
  });
  for (const TunedSetup& t : tuned_setups(p.config)) c.tuned.push_back(tuned_comparison(ctx, p, t));
  if (c.verdict == Verdict::not_run) {
    c.verdict = Verdict::not_checkable;
    c.numbers = "no API-BRMε rows recorded for " + p.config + " under the defaults (readings matrix or comparison); " + c.numbers;
  }
  return c;
}

}  // namespace

Claim claim_cmp_pendulum_q_learning(const LedgerContext& c) {
  return comparative_claim(c, {"§5.6 vs Q-learning", "online API-BRMε scores better on the pendulum than Q-learning, which needs a discretisation and cannot estimate unvisited states",
                               "8137-8141", "inverted_pendulum_online", "q_learning", experiments::result_fields().score.name, experiments::result_fields().score.name, true, false});
}
Claim claim_cmp_pendulum_lspi(const LedgerContext& c) {
  return comparative_claim(c, {"§5.6 vs LSPI", "API-BRMε generalises better than LSPI on Lagoudakis & Parr's pendulum data (Fig. 5.4; conclusions)",
                               "8105-8118, 8789-8790", "inverted_pendulum_lagoudakis_parr", "lspi", experiments::result_fields().score.name, experiments::result_fields().score.name, true, false});
}
Claim claim_cmp_car_online_lspi(const LedgerContext& c) {
  return comparative_claim(c, {"§5.8 vs online LSPI", "online API-BRMε scores better on the car on the hill than online LSPI (Figs. 5.14-5.15)",
                               "8417-8450", "car_on_hill_online", "lspi", experiments::result_fields().score.name, experiments::result_fields().score.name, true, false});
}
Claim claim_cmp_car_offline_lspi(const LedgerContext& c) {
  return comparative_claim(c, {"§5.8 vs offline LSPI", "API-BRMε scores better on the car on the hill than offline LSPI on the same 10 000 i.i.d. samples (Figs. 5.14-5.15)",
                               "8417-8436", "car_on_hill_iid", "lspi", experiments::result_fields().score.name, experiments::result_fields().score.name, true, false});
}
Claim claim_cmp_computation(const LedgerContext& c) {
  return comparative_claim(c, {"§6 computation", "API-BRMε's computation is lower than that of other methods (learning time against LSPI on the same pendulum data)",
                               "8789-8790", "inverted_pendulum_lagoudakis_parr", "lspi", experiments::timing_fields().learning_s.name, "learning time (s)", false, true});
}

}  // namespace apibrm::theory
