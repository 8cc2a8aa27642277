// The claims ledger (`apibrm check claims`, docs/CLAIMS.md): the thesis' checkable statements, each
// a small function in its own file of claims/, listed in one table (ledger.cc).
// Exact rows run on the 8-state chain walk of §5.5 (the default config, seed 1, 10 policy
// iterations); the Chapter 5 rows read the recorded readings matrix (CSV files under `recorded`)
// and give a verdict per reading, with the reference controllers' numbers beside them.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/names.h"
#include "core/table.h"
#include "theory_checks/finite_run.h"

namespace apibrm::theory {

// A verdict, as claims.md and claims.csv spell it.
enum class Verdict {
  holds,
  holds_for_margin_only,  // a sparsity claim that holds for the margin vectors |S| only
  fails,
  undecided,      // the interval straddles the threshold
  not_run,        // no recorded data for this reading or column
  not_checkable,  // no finite measurement can decide it
};
inline constexpr NameTable<Verdict, 6> kVerdicts{{{Verdict::holds, "holds"},
                                                 {Verdict::holds_for_margin_only, "holds for |S| only"},
                                                 {Verdict::fails, "fails"},
                                                 {Verdict::undecided, "undecided"},
                                                 {Verdict::not_run, "not run"},
                                                 {Verdict::not_checkable, "not checkable"}}};
inline std::string to_string(Verdict v) { return name_of(kVerdicts, v); }
inline std::ostream& operator<<(std::ostream& os, Verdict v) { return os << name_of(kVerdicts, v); }

// A Chapter 5 claim's verdict under one reading of the readings matrix (docs/RESULTS.md §5).
struct ReadingVerdict {
  std::string reading;
  Verdict verdict = Verdict::not_run;
  std::string numbers;
};

struct Claim {
  std::string id, statement, where, computation;  // where: thesis line numbers
  Verdict verdict = Verdict::not_run;
  std::string numbers;
  std::vector<ReadingVerdict> by_reading{};  // Chapter 5 rows: one verdict per reading
  std::string reference{};                   // Chapter 5 rows: the reference controller's numbers
  std::vector<ReadingVerdict> tuned{};       // Chapter 5 rows: the verdict at the grid search's confirmed cell(s)
  // Thm 4.2, eqs. 4.17/4.20, Thm 4.3: the verdict on the circle testbed (recorded/circle), one per
  // reading of the loss (one sampled next state, the exact expectation).
  std::vector<ReadingVerdict> testbed{};
  // Chapter 5's performance rows: the value a statistic of a config's runs must reach (the value the
  // sweeps' sequential confirmation decides against: `check claims --thresholds`).
  struct Threshold {
    std::string config, statistic;
    double value = 0.0;
    bool binary = false;  // a 0/1 outcome per seed
  };
  std::optional<Threshold> threshold{};
  // Chapter 5's comparative rows: the config, statistic and baseline the paired difference is of
  // (what readings_sequential.py continues: `check claims --comparisons`).
  struct Comparison {
    std::string config, statistic, baseline;
    bool higher_is_better = true;
  };
  std::optional<Comparison> comparison{};
};

// What every row reads: the defaults, the chain-walk run with K = 10, Q*, the recorded studies.
struct LedgerContext {
  LedgerContext(Config base, std::string recorded);
  Config base;
  std::string recorded;  // folder of the recorded seed studies (docs/results)
  int K = 10;
  FiniteRun run;
  Matrix q_star;
  // The chain-walk slope of the λ_n sweep (Theorem 4.2), computed once for the two rows that use it.
  double rate_slope() const;

 private:
  mutable std::optional<double> rate_slope_;
};

struct ClaimRow {
  std::string name;
  std::function<Claim(const LedgerContext&)> compute;
  bool exact = true;  // computed here on chain walk (false: the Chapter 5 rows read recorded studies)
};

// The table, in the order of the ledger.
const std::vector<ClaimRow>& claim_rows();
std::vector<Claim> run_ledger(const LedgerContext& context);
// The exact rows again under every reading of the recorded readings matrix (its switches applied
// to the base config), as each exact claim's by_reading; nothing when no matrix is recorded.
void judge_exact_rows_by_reading(std::vector<Claim>& claims, const LedgerContext& context);

// claims.md (docs/CLAIMS.md), claims.csv and the summary lines of `apibrm check claims`.
std::string ledger_markdown(const std::vector<Claim>& claims, const std::string& recorded, const std::string& version);
// claims.csv and claims_by_reading.csv, described once (core/table.h); their shared columns'
// docs (check claims' manifest rows and the readings study's readings.csv use them too).
struct LedgerDocs {
  ColumnDoc claim, statement, verdict, numbers, reading;
};
const LedgerDocs& ledger_docs();
const Table<Claim>& ledger_table();
TableDoc ledger_readings_doc();
std::string ledger_csv(const std::vector<Claim>& claims);
std::string ledger_readings_csv(const std::vector<Claim>& claims);  // claims_by_reading.csv: one row per (claim, reading)
std::string ledger_text(const std::vector<Claim>& claims);

// The rows (one file each).
Claim claim_thm_2_1(const LedgerContext& c);          // thm_2_1.cc
Claim claim_eq_3_26(const LedgerContext& c);          // eq_3_26.cc
Claim claim_thm_3_2(const LedgerContext& c);          // thm_3_2.cc
Claim claim_eq_3_39(const LedgerContext& c);          // eq_3_39.cc
Claim claim_table_3_1(const LedgerContext& c);        // table_3_1.cc
Claim claim_incremental_batch(const LedgerContext& c);  // incremental_batch.cc
Claim claim_thm_4_3(const LedgerContext& c);          // thm_4_3.cc
Claim claim_thm_4_2(const LedgerContext& c);          // thm_4_2.cc
Claim claim_eq_4_17_4_20(const LedgerContext& c);     // eq_4_17_4_20.cc
Claim claim_sparsity_pendulum(const LedgerContext& c);        // sparsity.cc
Claim claim_sparsity_cart_pole(const LedgerContext& c);       // sparsity.cc
Claim claim_sparsity_car(const LedgerContext& c);             // sparsity.cc
Claim claim_sparsity_bicycle_balance(const LedgerContext& c); // sparsity.cc
Claim claim_sparsity_bicycle_ride(const LedgerContext& c);    // sparsity.cc
Claim claim_pendulum_balancing(const LedgerContext& c);       // chapter5.cc
Claim claim_cart_pole_balancing(const LedgerContext& c);      // chapter5.cc
Claim claim_car_top(const LedgerContext& c);                  // chapter5.cc
Claim claim_cmp_pendulum_q_learning(const LedgerContext& c);  // comparisons.cc
Claim claim_cmp_pendulum_lspi(const LedgerContext& c);        // comparisons.cc
Claim claim_cmp_car_online_lspi(const LedgerContext& c);      // comparisons.cc
Claim claim_cmp_car_offline_lspi(const LedgerContext& c);     // comparisons.cc
Claim claim_cmp_computation(const LedgerContext& c);          // comparisons.cc
Claim claim_bicycle_balancing(const LedgerContext& c);        // chapter5.cc
Claim claim_bicycle_riding(const LedgerContext& c);           // chapter5.cc

// Number formatting of the ledger's prose (%.*g).
std::string num(double v, int digits = 4);

}  // namespace apibrm::theory
