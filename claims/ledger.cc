#include "claims/ledger.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "config/learner_options.h"
#include "core/rl/api_brm.h"
#include "core/rl/sampling.h"
#include "core/rl/tabulate.h"
#include "core/text.h"
#include "theory_checks/bellman_residual.h"
#include "claims/reading_study.h"
#include "theory_checks/interpolant.h"
#include "theory_checks/slopes.h"

namespace apibrm::theory {

std::string num(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

LedgerContext::LedgerContext(Config base_config, std::string recorded_dir)
    : base(std::move(base_config)), recorded(std::move(recorded_dir)), run(chain_run(base, K, "batch")),
      q_star(run.mdp.policy_iteration().q) {}

// The chain-walk sweep of `apibrm check rate --c-rule lambda --alpha 0.5`, small version: the
// log-log slope of the mean exact residual of the first evaluation over n = 100..6400.
double LedgerContext::rate_slope() const {
  if (rate_slope_) return *rate_slope_;
  const TabularMdp& mdp = run.mdp;
  const Index ns = mdp.num_states();
  const int na = mdp.num_actions();
  const double alpha = 0.5;
  const TabularPolicy& pi0 = run.pi.front();
  const double h_norm2 = interpolant_norm2(run.setup, mdp.evaluate(pi0));
  std::vector<double> ns_list, br_mean;
  for (long n = 100; n <= 6400; n *= 2) {
    const double lambda = std::pow(1.0 / (static_cast<double>(n) * h_norm2), 1.0 / (1.0 + 2.0 * alpha));
    Config c = base;
    c.set("svr.C=" + fmt(1.0 / (2.0 * static_cast<double>(n) * lambda)));
    c.set("api.iterations=1");
    double sum = 0;
    const int reps = 10;
    for (int r = 0; r < reps; ++r) {
      Rng rng(static_cast<std::uint64_t>(1000 * n + r + 1));
      const Dataset d = collect_transitions(*run.setup.domain, UniformPolicy(na), n, static_cast<int>(base.integer("sampling.steps")), rng);
      const ApiBrmResult res = offline_api_brm(d, *run.setup.map, *run.setup.kernel, mdp.gamma(), api_options(c, true));
      Matrix nu = Matrix::Zero(ns, na);
      for (const Transition& t : d) nu(run.setup.domain->tabular_index(t.state), t.action) += 1.0 / static_cast<double>(n);
      sum += bellman_residual(mdp, tabulate(*res.iterations.front().q, *run.setup.domain, ns), pi0, nu).l2;
    }
    ns_list.push_back(static_cast<double>(n));
    br_mean.push_back(sum / reps);
  }
  rate_slope_ = loglog_slope(ns_list, br_mean, 0);
  return *rate_slope_;
}

const std::vector<ClaimRow>& claim_rows() {
  static const std::vector<ClaimRow> rows = {
      {"thm_2_1", claim_thm_2_1},
      {"eq_3_26", claim_eq_3_26},
      {"thm_3_2", claim_thm_3_2},
      {"eq_3_39", claim_eq_3_39},
      {"table_3_1", claim_table_3_1},
      {"incremental_batch", claim_incremental_batch},
      {"thm_4_3", claim_thm_4_3},
      {"thm_4_2", claim_thm_4_2},
      {"eq_4_17_4_20", claim_eq_4_17_4_20},
      {"pendulum_balancing", claim_pendulum_balancing, false},
      {"cart_pole_balancing", claim_cart_pole_balancing, false},
      {"car_top", claim_car_top, false},
      {"bicycle_balancing", claim_bicycle_balancing, false},
      {"bicycle_riding", claim_bicycle_riding, false},
      {"cmp_pendulum_q_learning", claim_cmp_pendulum_q_learning, false},
      {"cmp_pendulum_lspi", claim_cmp_pendulum_lspi, false},
      {"cmp_car_online_lspi", claim_cmp_car_online_lspi, false},
      {"cmp_car_offline_lspi", claim_cmp_car_offline_lspi, false},
      {"cmp_computation", claim_cmp_computation, false},
      {"sparsity_pendulum", claim_sparsity_pendulum, false},
      {"sparsity_cart_pole", claim_sparsity_cart_pole, false},
      {"sparsity_car", claim_sparsity_car, false},
      {"sparsity_bicycle_balance", claim_sparsity_bicycle_balance, false},
      {"sparsity_bicycle_ride", claim_sparsity_bicycle_ride, false},
  };
  return rows;
}

std::vector<Claim> run_ledger(const LedgerContext& context) {
  std::vector<Claim> out;
  for (const ClaimRow& row : claim_rows()) out.push_back(row.compute(context));
  return out;
}

void judge_exact_rows_by_reading(std::vector<Claim>& claims, const LedgerContext& context) {
  for (const auto& [reading, switches] : study_reading_switches(context.recorded)) {
    Config c = context.base;
    for (const std::string& kv : split(switches, ' ')) {
      const size_t eq = kv.find('=');
      if (eq != std::string::npos) c.set(kv.substr(0, eq) + "=\"" + kv.substr(eq + 1) + "\"");
    }
    const LedgerContext under(c, context.recorded);
    const std::vector<ClaimRow>& rows = claim_rows();
    for (size_t i = 0; i < rows.size() && i < claims.size(); ++i) {
      if (!rows[i].exact) continue;
      const Claim r = rows[i].compute(under);
      claims[i].by_reading.push_back({reading, r.verdict, ""});
    }
  }
  for (size_t i = 0; i < claims.size() && i < claim_rows().size(); ++i) {
    if (!claim_rows()[i].exact) continue;
    std::string differ;
    for (const ReadingVerdict& r : claims[i].by_reading)
      if (r.verdict != claims[i].verdict) differ += (differ.empty() ? "" : ", ") + r.reading + " " + to_string(r.verdict);
    if (!differ.empty()) claims[i].numbers += " (other readings: " + differ + ")";
  }
}

namespace {

// A markdown table cell: a '|' inside it (|S ∪ E|) is escaped so that it does not end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out.push_back('\\');
    out.push_back(ch);
  }
  return out;
}

// The grid-search columns of the second table, in the order the claims name them.
std::vector<std::string> tuned_columns(const std::vector<Claim>& claims) {
  std::vector<std::string> out;
  for (const Claim& c : claims)
    for (const ReadingVerdict& t : c.tuned)
      if (std::find(out.begin(), out.end(), t.reading) == out.end()) out.push_back(t.reading);
  return out;
}

// A row's readings, then its verdict in each grid-search column ("not run" where it has none).
std::vector<ReadingVerdict> with_tuned(const Claim& c, const std::vector<std::string>& columns) {
  std::vector<ReadingVerdict> out = c.by_reading;
  for (const std::string& col : columns) {
    ReadingVerdict v{col, Verdict::not_run, ""};
    for (const ReadingVerdict& t : c.tuned)
      if (t.reading == col) v = t;
    out.push_back(v);
  }
  return out;
}

// The second table of claims.md: every Chapter 5 claim under every reading, side by side.
std::string readings_markdown(const std::vector<Claim>& claims, const std::string& recorded) {
  const Claim* first = nullptr;
  for (const Claim& c : claims)
    if (!c.by_reading.empty()) first = first ? first : &c;
  if (!first) return "";
  std::ostringstream md;
  md << "\n## Every claim under each reading\n\nEach cell is the verdict under one reading of the thesis. The exact rows are "
     << "recomputed on chain walk with the reading's switches; the Chapter 5 rows give the mean and 95 % "
     << "interval over the seeds (`undecided`: the interval contains the threshold). The readings vary one switch at a time "
     << "from the defaults, plus all-thesis and all-deviation; their switches are listed in `" << recorded
     << "/readings/readings.csv` and docs/RESULTS.md §5. The reference column is the reference controller of `apibrm "
     << "reference` on the same grids, runs and caps; for a comparative row (§5.6 vs, §5.8 vs, §6) it is the baseline "
     << "of `apibrm compare` on the same seeds. The `tuned` columns give the verdict at the cell of the grid search over (σ, C, ε) "
     << "(experiments/scripts/parameter_study.py, docs/RESULTS.md §7) chosen on seeds 1-3 and confirmed on seeds 11-20: for a "
     << "performance claim the cell chosen by its metric, for a sparsity claim the one chosen under the sparsity constraint.\n\n"
     << "| claim | reference controller or baseline |";
  const std::vector<std::string> tuned = tuned_columns(claims);
  for (const ReadingVerdict& r : first->by_reading) md << " " << r.reading << " |";
  for (const std::string& t : tuned) md << " " << t << " |";
  md << "\n|---|---|";
  for (size_t i = 0; i < first->by_reading.size() + tuned.size(); ++i) md << "---|";
  md << "\n";
  for (const Claim& c : claims) {
    if (c.by_reading.empty()) continue;
    md << "| " << cell(c.id + ": " + c.statement) << " (line " << c.where << ") | " << (c.reference.empty() ? "-" : cell(c.reference)) << " |";
    for (const ReadingVerdict& r : with_tuned(c, tuned)) {
      if (r.verdict == Verdict::not_run) {
        md << " not run |";
        continue;
      }
      md << " **" << cell(to_string(r.verdict)) << "**";
      if (!r.numbers.empty()) md << " " << cell(r.numbers);
      md << " |";
    }
    md << "\n";
  }
  return md.str();
}


}  // namespace

namespace {
// "reading: **verdict** (numbers); …" (markdown) or "reading: verdict; …" (claims.csv); "-" without a testbed verdict.
std::string testbed_cell(const Claim& c, bool markdown) {
  if (c.testbed.empty()) return "-";
  std::string out;
  for (const ReadingVerdict& r : c.testbed) {
    out += (out.empty() ? "" : "; ") + r.reading + ": ";
    out += markdown ? "**" + to_string(r.verdict) + "** (" + r.numbers + ")" : to_string(r.verdict);
  }
  return out;
}
}  // namespace

std::string ledger_markdown(const std::vector<Claim>& claims, const std::string& recorded, const std::string& version) {
  std::ostringstream md;
  md << "# Claims ledger\n\nGenerated by `apibrm check claims` (apibrm " << version << "); do not edit by hand. Each row is a "
     << "checkable statement of the thesis (line numbers of `api-brm-thesis.txt`), the computation that checks it, and the "
     << "verdict. Exact claims run on the 8-state chain walk of §5.5 (default config, seed 1); the Chapter 5 rows read the "
     << "recorded readings matrix in `" << recorded << "/readings`: their verdict here is the defaults' (the thesis as "
     << "printed, terminal states absorbing), and the second table gives it under every reading."
     << " The testbed column judges Chapter 4's rate rows on the circle, where the theorems' assumptions hold by construction "
     << "(`" << recorded << "/circle`), under each reading of the loss."
     << "\n\n| claim | statement | thesis lines | computation | verdict | numbers | testbed (circle) |\n|---|---|---|---|---|---|---|\n";
  for (const Claim& c : claims)
    md << "| " << cell(c.id) << " | " << cell(c.statement) << " | " << c.where << " | " << cell(c.computation) << " | **"
       << cell(to_string(c.verdict)) << "** | " << cell(c.numbers) << " | " << cell(testbed_cell(c, true)) << " |\n";
  md << readings_markdown(claims, recorded);
  return md.str();
}

const LedgerDocs& ledger_docs() {
  static const LedgerDocs d{{"claim", "", "the claim's id (a section of the thesis, or a theorem)"},
                            {"statement", "", "what the thesis states"},
                            {"verdict", "", "holds, fails, holds for |S| only, undecided, not checkable or not run"},
                            {"numbers", "", "the measurements the verdict rests on"},
                            {"reading", "", "the reading of the readings matrix (reference: the reference controller)"}};
  return d;
}

namespace {

// claims_by_reading.csv's row: a claim under one reading ("reference": the reference controller's numbers).
struct ReadingRow {
  const Claim& claim;
  std::string reading;
  const ReadingVerdict* verdict = nullptr;  // none: the reference row
};
}  // namespace

const Table<Claim>& ledger_table() {
  const LedgerDocs& d = ledger_docs();
  static const Table<Claim> t{"claims.csv",
                              "apibrm check claims: one row per statement of the thesis.",
                              {bound<Claim>(d.claim, [](const Claim& c) { return c.id; }),
                               {"thesis_lines", "", "where the thesis states it (line numbers of the text)", [](const Claim& c) { return Cell{c.where}; }},
                               bound<Claim>(d.verdict, [](const Claim& c) { return std::string(to_string(c.verdict)); }),
                               bound<Claim>(d.numbers, [](const Claim& c) { return c.numbers; }),
                               {"testbed", "", "the verdict on the circle testbed per reading of the loss (\"-\": not a testbed row)",
                                [](const Claim& c) { return Cell{testbed_cell(c, false)}; }}}};
  return t;
}

const Table<ReadingRow>& readings_table() {
  using R = ReadingRow;
  const LedgerDocs& d = ledger_docs();
  static const Table<R> t{"claims_by_reading.csv",
                          "apibrm check claims: the Chapter 5 claims under every reading of the readings matrix, after a "
                          "reference row (the reference controller's numbers), then at the grid search's confirmed cells.",
                          {bound<R>(d.claim, [](const R& r) { return r.claim.id; }),
                           bound<R>(d.statement, [](const R& r) { return r.claim.statement; }),
                           bound<R>(d.reading, [](const R& r) { return r.reading; }),
                           {d.verdict.name, d.verdict.unit, d.verdict.meaning,
                            [](const R& r) { return r.verdict ? Cell{std::string(to_string(r.verdict->verdict))} : Cell{}; }},
                           bound<R>(d.numbers, [](const R& r) { return r.verdict ? r.verdict->numbers : r.claim.reference; })}};
  return t;
}

TableDoc ledger_readings_doc() { return readings_table().doc(); }

std::string ledger_readings_csv(const std::vector<Claim>& claims) {
  std::string csv = readings_table().header();
  for (const Claim& c : claims) {
    if (c.by_reading.empty()) continue;
    csv += readings_table().row({c, "reference", nullptr});
    std::vector<ReadingVerdict> rows = c.by_reading;
    rows.insert(rows.end(), c.tuned.begin(), c.tuned.end());
    for (const ReadingVerdict& r : rows) csv += readings_table().row({c, r.reading, &r});
  }
  return csv;
}

std::string ledger_csv(const std::vector<Claim>& claims) {
  std::string csv = ledger_table().header();
  for (const Claim& c : claims) csv += ledger_table().row(c);
  return csv;
}

std::string ledger_text(const std::vector<Claim>& claims) {
  std::ostringstream text;
  text << "apibrm check claims: " << claims.size() << " statements of the thesis\n";
  std::map<std::string, int> tally;
  for (const Claim& c : claims) {
    text << "  [" << to_string(c.verdict) << "] " << c.id << " (line " << c.where << "): " << c.statement << "\n      " << c.numbers << "\n";
    ++tally[to_string(c.verdict)];
  }
  text << "  result:";
  for (const auto& [v, n] : tally) text << " " << n << " " << v << ";";
  text << "\n";
  return text.str();
}

}  // namespace apibrm::theory
