// The claims ledger (claims/): one row per table entry with distinct names, every
// verdict one of the five, thesis lines on every row, the Chapter 5 rows not checkable without a
// recorded readings matrix and judged per reading from a planted one (holds, undecided, holds for
// |S| only, not run), with the second table of claims.md and claims_by_reading.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "claims/ledger.h"
#include "claims/reading_study.h"
#include "claims/tuned.h"
#include "theory_checks/bound_table.h"
#include "theory_checks/rate_tables.h"
#include "theory_checks/truth_tables.h"

namespace apibrm::theory {
namespace {

TEST(Claims, TableAndVerdicts) {
  std::set<std::string> names;
  for (const ClaimRow& r : claim_rows()) EXPECT_TRUE(names.insert(r.name).second) << r.name;
  EXPECT_EQ(claim_rows().size(), 24u);
  const LedgerContext context(Config::defaults(), "/nonexistent");
  const std::vector<Claim> claims = run_ledger(context);
  ASSERT_EQ(claims.size(), 24u);
  const std::set<std::string> verdicts = {"holds", "fails", "not checkable", "holds for |S| only", "undecided"};
  for (const Claim& c : claims) {
    EXPECT_TRUE(verdicts.count(to_string(c.verdict))) << c.id << ": " << c.verdict;
    EXPECT_FALSE(c.where.empty()) << c.id;
    EXPECT_FALSE(c.numbers.empty()) << c.id;
  }
  EXPECT_EQ(claims[0].id, "Thm 2.1");
  EXPECT_EQ(to_string(claims[0].verdict), "holds");
  EXPECT_EQ(to_string(claims[3].verdict), "fails");  // eq. 3.39 (DEVIATIONS T6)
  for (size_t i = 9; i < 24; ++i) EXPECT_EQ(to_string(claims[i].verdict), "not checkable") << claims[i].statement;
  EXPECT_NE(ledger_markdown(claims, "/nonexistent", "x").find("| Thm 2.1 |"), std::string::npos);
  const std::string csv = ledger_csv(claims);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 25);
  // Theorem 4.2's pendulum numbers name their bias form, both of them (the recorded sweeps).
  const LedgerContext recorded(Config::defaults(), std::string(APIBRM_SOURCE_DIR) + "/docs/results");
  const Claim thm42 = claim_thm_4_2(recorded);
  EXPECT_NE(thm42.numbers.find("under the absorbing bias form (K1): the λ_n rule, slope -0.0945 [-0.101, -0.0881]"), std::string::npos)
      << thm42.numbers;
  EXPECT_NE(thm42.numbers.find("under the printed bias form (the default), fixed C 0.0578 [0.0418, 0.0701]"), std::string::npos) << thm42.numbers;
}

TEST(Claims, ChapterFiveFromAPlantedReadingsMatrix) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("claims_test_" + std::to_string(getpid()));
  const std::filesystem::path m = dir / "readings";
  for (const char* sub : {"defaults", "bias_absorbing", "reference"}) std::filesystem::create_directories(m / sub);
  std::ofstream(m / "readings.csv") << "reading,switches\ndefaults,a=1\nbias_absorbing,a=2\n";
  const std::string header = "seed,support_fraction_last,margin_fraction_last,survived_fraction\n";
  std::ofstream(m / "defaults" / "inverted_pendulum_online.seeds.csv") << header << "1,0.03,0.01,0.95\n2,0.035,0.01,0.97\n3,0.04,0.01,0.99\n";
  std::ofstream(m / "bias_absorbing" / "inverted_pendulum_online.seeds.csv") << header << "1,0.4,0.01,0.1\n2,0.5,0.01,0.9\n";
  std::ofstream(m / "reference" / "inverted_pendulum_online.seeds.csv") << "seed,survived_fraction\n1,1\n2,1\n";
  const LedgerContext context(Config::defaults(), dir.string());
  const Claim sparse = claim_sparsity_pendulum(context);
  ASSERT_EQ(sparse.by_reading.size(), 2u);
  EXPECT_EQ(to_string(sparse.verdict), "holds");  // 3.5 % ± 1.2 % < 5 %
  EXPECT_EQ(to_string(sparse.by_reading[1].verdict), "holds for |S| only");  // 45 % > 5 % > 1 %
  const Claim balance = claim_pendulum_balancing(context);
  EXPECT_EQ(to_string(balance.verdict), "holds");                      // 0.97 ± 0.05 ≥ 0.9 × 1
  EXPECT_EQ(to_string(balance.by_reading[1].verdict), "undecided");    // 0.5 ± 5.1 contains 0.9
  // Mixed outcomes are said as such: one seed at 0.9, one at 0.1.
  EXPECT_NE(balance.by_reading[1].numbers.find("at or above the threshold on 1 of 2 seeds [0.013, 0.99], 0.9 on those"), std::string::npos)
      << balance.by_reading[1].numbers;
  EXPECT_EQ(balance.by_reading[0].numbers.find("at or above the threshold"), std::string::npos);  // every seed above
  EXPECT_EQ(to_string(claim_car_top(context).by_reading[0].verdict), "not run");
  // A 0/1 outcome per seed gets the exact binomial interval: 0 of 5 is [0, 0.52], undecided
  // against 1/2; 0 of 10 is [0, 0.31], fails.
  std::ofstream(m / "defaults" / "car_on_hill_online.seeds.csv") << "seed,trajectory_goal\n1,0\n2,0\n3,0\n4,0\n5,0\n";
  const Claim car5 = claim_car_top(context);
  EXPECT_EQ(to_string(car5.verdict), "undecided");
  EXPECT_NE(car5.by_reading[0].numbers.find("0/5 [0, 0.52]"), std::string::npos) << car5.by_reading[0].numbers;
  std::ofstream(m / "defaults" / "car_on_hill_online.seeds.csv") << "seed,trajectory_goal\n1,0\n2,0\n3,0\n4,0\n5,0\n6,0\n7,0\n8,0\n9,0\n10,0\n";
  EXPECT_EQ(to_string(claim_car_top(context).verdict), "fails");
  // A reading continued sequentially is judged at its plan's looks: 10 goals in 10 decide at look 1
  // of the betting sequence; 5 in 10 with a second look to come are pending, not undecided at a cap.
  std::ofstream(m / "defaults" / "car_on_hill_online.sequential.json") << R"({"looks": [10, 20], "correction": "betting", "metric_range": [0, 1]})";
  std::ofstream(m / "defaults" / "car_on_hill_online.seeds.csv") << "seed,trajectory_goal\n1,1\n2,1\n3,1\n4,1\n5,1\n6,1\n7,1\n8,1\n9,1\n10,1\n";
  const Claim car_seq = claim_car_top(context);
  EXPECT_EQ(to_string(car_seq.verdict), "holds") << car_seq.by_reading[0].numbers;
  EXPECT_NE(car_seq.by_reading[0].numbers.find("decided at look 1 of the sequential confirmation"), std::string::npos) << car_seq.by_reading[0].numbers;
  std::ofstream(m / "defaults" / "car_on_hill_online.seeds.csv") << "seed,trajectory_goal\n1,1\n2,0\n3,1\n4,0\n5,1\n6,0\n7,1\n8,0\n9,1\n10,0\n";
  const Claim car_open = claim_car_top(context);
  EXPECT_EQ(to_string(car_open.verdict), "undecided") << car_open.by_reading[0].numbers;
  EXPECT_NE(car_open.by_reading[0].numbers.find("the sequential confirmation is pending"), std::string::npos) << car_open.by_reading[0].numbers;
  std::filesystem::remove(m / "defaults" / "car_on_hill_online.sequential.json");
  EXPECT_EQ(to_string(claim_cart_pole_balancing(context).verdict), "not checkable");  // no reference recorded
  // A comparative claim pairs API-BRMε's seeds (the matrix) with the baseline's (the comparison).
  EXPECT_EQ(to_string(claim_cmp_pendulum_q_learning(context).verdict), "not checkable");  // no comparison recorded
  std::filesystem::create_directories(dir / "comparisons");
  std::ofstream(dir / "comparisons" / "inverted_pendulum_online.comparison.csv")
      << "algorithm,method,seed,score\nq_learning,online,1,-0.5\nq_learning,online,2,-0.6\nq_learning,online,3,-0.4\n";
  std::ofstream(m / "defaults" / "inverted_pendulum_online.seeds.csv")
      << "seed,support_fraction_last,margin_fraction_last,survived_fraction,score\n1,0.03,0.01,0.95,-0.2\n2,0.035,0.01,0.97,-0.25\n3,0.04,0.01,0.99,-0.15\n";
  const Claim q = claim_cmp_pendulum_q_learning(context);
  EXPECT_EQ(to_string(q.verdict), "holds") << q.numbers;                  // differences 0.3, 0.35, 0.25
  EXPECT_NE(q.by_reading[0].numbers.find("P(API-BRMε better) 1 [1, 1]"), std::string::npos) << q.by_reading[0].numbers;  // every seed above every other
  EXPECT_EQ(to_string(q.by_reading[1].verdict), "not run") << q.numbers;   // bias_absorbing has no score column
  ASSERT_TRUE(q.comparison.has_value());  // what readings_sequential.py continues
  EXPECT_EQ(q.comparison->baseline, "q_learning");
  // A reading continued sequentially judges its paired difference at the plan's looks (Bonferroni t).
  std::ofstream(m / "defaults" / "inverted_pendulum_online.sequential.json") << R"({"looks": [2, 3], "correction": "betting"})";
  const Claim q_seq = claim_cmp_pendulum_q_learning(context);
  EXPECT_NE(q_seq.by_reading[0].numbers.find("the difference decided at look 2 of 2"), std::string::npos) << q_seq.by_reading[0].numbers;
  std::filesystem::remove(m / "defaults" / "inverted_pendulum_online.sequential.json");
  const std::vector<Claim> rows = {sparse, balance};
  const std::string md = ledger_markdown(rows, dir.string(), "x");
  EXPECT_NE(md.find("## Every claim under each reading"), std::string::npos);
  EXPECT_NE(md.find("| claim | reference controller or baseline | defaults | bias_absorbing |"), std::string::npos);
  EXPECT_NE(md.find("\\|S\\|/n"), std::string::npos);  // pipes inside a cell are escaped
  const std::string csv = ledger_readings_csv(rows);
  // header, then per claim the reference, 2 readings and the 2 grid-search columns (not run)
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 5);
  ASSERT_EQ(balance.tuned.size(), 2u);
  EXPECT_EQ(to_string(balance.tuned[0].verdict), "not run");
  // A planted grid search: the claim's metric chose cell A, the sparsity constraint cell B.
  std::filesystem::create_directories(dir / "sweeps" / "pendulum");
  std::ofstream(dir / "sweeps" / "pendulum" / "selection.csv")
      << "selection,role,quantity,cell\nsurvived_fraction,metric,survived_fraction,kernel.sigma=1+svr.C=10\n"
      << "\"survived_fraction,support_fraction_last<0.05\",metric,survived_fraction,kernel.sigma=0.5+svr.C=10\n"
      << "\"survived_fraction,support_fraction_last<0.05\",constraint,support_fraction_last<0.05,kernel.sigma=0.5+svr.C=10\n";
  std::ofstream(dir / "sweeps" / "pendulum" / "sweep.csv")
      << "phase,seed,status,folder,survived_fraction,support_fraction_last,margin_fraction_last,score\n"
      << "screen,1,ok,screen/kernel.sigma=1+svr.C=10/seed-1,1,0.5,0.1,0\n"
      << "confirm,11,ok,confirm/kernel.sigma=1+svr.C=10/seed-11,0.95,0.5,0.1,-0.2\nconfirm,12,ok,confirm/kernel.sigma=1+svr.C=10/seed-12,0.97,0.6,0.1,-0.25\n"
      << "confirm,13,ok,confirm/kernel.sigma=1+svr.C=10/seed-13,0.99,0.6,0.1,-0.15\nconfirm,14,failed,confirm/kernel.sigma=1+svr.C=10/seed-14,,,,\n"
      << "confirm,11,ok,confirm/kernel.sigma=0.5+svr.C=10/seed-11,0.2,0.01,0.01,-0.9\nconfirm,12,ok,confirm/kernel.sigma=0.5+svr.C=10/seed-12,0.4,0.02,0.01,-0.9\n"
      << "confirm,13,ok,confirm/kernel.sigma=0.5+svr.C=10/seed-13,0.3,0.015,0.01,-0.9\n";
  const Claim tuned_balance = claim_pendulum_balancing(context);
  // 0.97 ± 0.05 ≥ 0.9 on the 3 finished seeds; the sparse cell 0.3 ± 0.25 < 0.9.
  EXPECT_EQ(to_string(tuned_balance.tuned[0].verdict), "holds") << tuned_balance.tuned[0].numbers;
  EXPECT_NE(tuned_balance.tuned[0].numbers.find("at σ 1, C 10: survived 0.97 ± 0.05 (n = 3)"), std::string::npos) << tuned_balance.tuned[0].numbers;
  EXPECT_NE(tuned_balance.tuned[0].numbers.find("under the sparsity claim, at σ 0.5, C 10: fails"), std::string::npos) << tuned_balance.tuned[0].numbers;
  EXPECT_EQ(to_string(tuned_balance.tuned[1].verdict), "not run");  // no absorbing sweep recorded
  const Claim tuned_sparse = claim_sparsity_pendulum(context);
  // The sparse cell: |S ∪ E|/n 0.015 ± 0.012 lies below 5 %.
  EXPECT_EQ(to_string(tuned_sparse.tuned[0].verdict), "holds") << tuned_sparse.tuned[0].numbers;
  // A sparse cell without a support vector on any seed is degenerate, not sparse.
  std::filesystem::create_directories(dir / "sweeps" / "pendulum_absorbing");
  std::ofstream(dir / "sweeps" / "pendulum_absorbing" / "selection.csv")
      << "selection,role,quantity,cell\n\"survived_fraction,support_fraction_last<0.05\",metric,survived_fraction,kernel.sigma=0.25+svr.C=1\n";
  std::ofstream(dir / "sweeps" / "pendulum_absorbing" / "sweep.csv")
      << "phase,seed,status,folder,survived_fraction,support_fraction_last,margin_fraction_last\n"
      << "confirm,11,ok,confirm/kernel.sigma=0.25+svr.C=1/seed-11,0,0,0\nconfirm,12,ok,confirm/kernel.sigma=0.25+svr.C=1/seed-12,0,0,0\n";
  const Claim degenerate = claim_sparsity_pendulum(context);
  EXPECT_EQ(to_string(degenerate.tuned[1].verdict), "not checkable") << degenerate.tuned[1].numbers;
  EXPECT_NE(degenerate.tuned[1].numbers.find("degenerate: the chosen cell σ 0.25, C 1 has no support vector on any of its 2"), std::string::npos)
      << degenerate.tuned[1].numbers;
  std::filesystem::remove_all(dir / "sweeps" / "pendulum_absorbing");
  // The comparative claim at the tuned cell pairs its confirmation seeds with the baselines' run on
  // the same seeds (differences 0.3, 0.35, 0.25), the absorbing set-up sharing the defaults' file.
  EXPECT_EQ(to_string(claim_cmp_pendulum_q_learning(context).tuned[0].verdict), "not run");  // no baselines on seeds 11-20
  std::ofstream(dir / "sweeps" / "pendulum" / "baselines.comparison.csv")
      << "algorithm,method,seed,score\nq_learning,online,11,-0.5\nq_learning,online,12,-0.6\nq_learning,online,13,-0.4\n";
  const Claim tuned_q = claim_cmp_pendulum_q_learning(context);
  EXPECT_EQ(to_string(tuned_q.tuned[0].verdict), "holds") << tuned_q.tuned[0].numbers;
  EXPECT_NE(tuned_q.tuned[0].numbers.find("at σ 1, C 10: score API-BRMε"), std::string::npos) << tuned_q.tuned[0].numbers;
  // Confirmed sequentially (sweep.json's looks 2, 3): the difference is judged at the looks with a
  // Bonferroni t (α/2 each): at 2 seeds 0.325 ± 0.63 straddles 0, at 3 seeds 0.3 ± 0.18 does not.
  std::ofstream(dir / "sweeps" / "pendulum" / "sweep.json")
      << R"({"confirm_looks": [2, 3], "error_rate": 0.05, "correction": "betting", "metric_range": [0, 1]})";
  const Claim seq_q = claim_cmp_pendulum_q_learning(context);
  EXPECT_EQ(to_string(seq_q.tuned[0].verdict), "holds") << seq_q.tuned[0].numbers;
  EXPECT_NE(seq_q.tuned[0].numbers.find("the difference decided at look 2 of 2 (Bonferroni t over the confirmation's looks), 0.3 [0.12"),
            std::string::npos)
      << seq_q.tuned[0].numbers;
  // Looks 2, 4 with 3 seeds paired: the first look cannot decide and the second is not reached.
  std::ofstream(dir / "sweeps" / "pendulum" / "sweep.json") << R"({"confirm_looks": [2, 4]})";
  const Claim open_q = claim_cmp_pendulum_q_learning(context);
  EXPECT_EQ(to_string(open_q.tuned[0].verdict), "undecided") << open_q.tuned[0].numbers;
  EXPECT_NE(open_q.tuned[0].numbers.find("the difference's sequential confirmation is pending after look 1 of 2"), std::string::npos) << open_q.tuned[0].numbers;
  std::filesystem::remove(dir / "sweeps" / "pendulum" / "sweep.json");
  EXPECT_EQ(tuned_baselines_file("R", "pendulum_absorbing"), "R/sweeps/pendulum/baselines.comparison.csv");
  std::ofstream(dir / "sweeps" / "pendulum" / "selection.csv")
      << "selection,role,quantity,cell\nsurvived_fraction,metric,survived_fraction,kernel.sigma=1+svr.C=10\n"
      << "\"survived_fraction,support_fraction_last<0.05\",metric,survived_fraction,\n";
  EXPECT_EQ(to_string(claim_sparsity_pendulum(context).tuned[0].verdict), "fails");  // no eligible cell
  EXPECT_EQ(to_string(claim_pendulum_balancing(context).tuned[0].verdict), "holds");
  // A sequential confirmation (sweep --confirm-looks): the verdict is the deciding look's, not the
  // 95 % interval over the seeds; undecided at the cap says what the cap could detect.
  const std::string seq_header = "selection,role,quantity,cell,decision,decided_at,look_n,look_low,look_high,cap_half_width,seeds_needed\n";
  std::ofstream(dir / "sweeps" / "pendulum" / "selection.csv")
      << seq_header << "survived_fraction,metric,survived_fraction,kernel.sigma=1+svr.C=10,below,2,20,0.5,0.8,,\n";
  const Claim decided = claim_pendulum_balancing(context);
  EXPECT_EQ(to_string(decided.tuned[0].verdict), "fails") << decided.tuned[0].numbers;
  EXPECT_NE(decided.tuned[0].numbers.find("decided at look 2 of the sequential confirmation, [0.5, 0.8] at 20 seeds"), std::string::npos)
      << decided.tuned[0].numbers;
  std::ofstream(dir / "sweeps" / "pendulum" / "selection.csv")
      << seq_header << "survived_fraction,metric,survived_fraction,kernel.sigma=1+svr.C=10,undecided,,40,0.85,0.95,0.05,120\n";
  const Claim capped = claim_pendulum_balancing(context);
  EXPECT_EQ(to_string(capped.tuned[0].verdict), "undecided") << capped.tuned[0].numbers;
  EXPECT_NE(capped.tuned[0].numbers.find("it could detect an effect of 0.05, a decision at this mean would need about 120 seeds"), std::string::npos)
      << capped.tuned[0].numbers;
  ASSERT_TRUE(decided.threshold.has_value());  // what parameter_study.py --sequential decides against
  EXPECT_EQ(decided.threshold->config, "inverted_pendulum_online");
  EXPECT_DOUBLE_EQ(decided.threshold->value, 0.9);  // 0.9 × the reference's 1
  // The exact rows are recomputed under each recorded reading (its switches applied to chain walk).
  std::ofstream(m / "readings.csv") << "reading,switches\ndefaults,api.formulation=auto\nper,api.formulation=per_transition\n";
  std::vector<Claim> all = run_ledger(context);
  judge_exact_rows_by_reading(all, context);
  ASSERT_EQ(all[0].by_reading.size(), 2u);  // Thm 2.1
  EXPECT_EQ(all[0].by_reading[0].verdict, all[0].verdict);
  EXPECT_EQ(all[0].by_reading[1].reading, "per");
  std::filesystem::remove_all(dir);
}

// The bicycle's claims are judged at 500 s under the low-rank reading once it is recorded; a
// reading run on some configs only is not applied to the exact rows.
TEST(Claims, TheBicycleIsJudgedAtItsFullLengthUnderTheLowRankReading) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("claims_bicycle_" + std::to_string(getpid()));
  const std::filesystem::path m = dir / "readings";
  for (const char* sub : {"defaults", "low_rank_500s", "reference"}) std::filesystem::create_directories(m / sub);
  // online.rank as a string would be a type error if it reached a config.
  std::ofstream(m / "readings.csv") << "reading,switches,configs\ndefaults,api.formulation=auto,\n"
                                    << "low_rank_500s,online.rank=200,bicycle_balance_online bicycle_ride_online\n";
  const std::string header = "seed,survived_fraction,trajectory_goal\n";
  std::ofstream(m / "defaults" / "bicycle_balance_online.seeds.csv") << header << "1,0,0\n2,0,0\n3,0,0\n";
  std::ofstream(m / "reference" / "bicycle_balance_online.seeds.csv") << "seed,survived_fraction\n1,1\n2,1\n3,1\n";
  const LedgerContext context(Config::defaults(), dir.string());
  const Claim at50 = claim_bicycle_balancing(context);
  EXPECT_EQ(to_string(at50.verdict), "fails");  // the low-rank reading is not recorded: the defaults judge
  ASSERT_EQ(at50.by_reading.size(), 2u);
  EXPECT_EQ(to_string(at50.by_reading[1].verdict), "not run");
  std::ofstream(m / "low_rank_500s" / "bicycle_balance_online.seeds.csv") << header << "1,0.95,0\n2,0.97,0\n3,0.99,0\n";
  const Claim at500 = claim_bicycle_balancing(context);
  EXPECT_EQ(to_string(at500.verdict), "holds") << at500.numbers;  // 0.97 ± 0.05 ≥ 0.9 × 1
  EXPECT_EQ(at500.numbers.rfind("judged at 500 s under the low-rank solver (low_rank_500s): survived 0.97", 0), 0u) << at500.numbers;
  EXPECT_NE(at500.numbers.find("defaults: survived 0 "), std::string::npos) << at500.numbers;
  EXPECT_EQ(at500.numbers.find("rests on the low-rank solver"), std::string::npos);  // no agreement recorded: nothing said
  // What the 500 s verdict rests on: the low-rank solver's agreement with the exact one, and the exact
  // solver's verdict at σ × ¼.
  const std::filesystem::path agree = dir / "low_rank_agreement";
  for (const char* sub : {"bicycle", "bicycle_sigma_quarter", "bicycle_sigma_quarter_exact"}) std::filesystem::create_directories(agree / sub);
  std::ofstream(agree / "bicycle" / "sweep.csv") << "phase,seed,status,rank_last,exact_agreement_last\nscreen,1,ok,200,0.012\nscreen,1,ok,800,0.02\n";
  std::ofstream(agree / "bicycle_sigma_quarter" / "sweep.csv")
      << "phase,seed,status,exact_agreement_last\nscreen,1,ok,0.86\nconfirm,11,ok,0.996\nconfirm,12,ok,1\n";
  std::ofstream(agree / "bicycle_sigma_quarter_exact" / "sweep.csv") << "phase,seed,status,survived_fraction\nscreen,11,ok,0\nscreen,12,ok,0\n";
  const Claim rests = claim_bicycle_balancing(context);
  EXPECT_NE(rests.numbers.find("the exact solver's on a fraction of the evaluation states at the thesis' σ of 1.2 % (m = 200), 2 % (m = 800)"),
            std::string::npos) << rests.numbers;
  EXPECT_NE(rests.numbers.find("the exact solver at σ × ¼ (500 s, where its low-rank run agrees on 99.6-100 %): survived 0 ± 0 (n = 2), fails"),
            std::string::npos) << rests.numbers;
  EXPECT_EQ(to_string(claim_bicycle_riding(context).verdict), "not run");  // neither reading has the riding file
  EXPECT_EQ(study_reading_switches(dir.string()).size(), 1u);
  std::vector<Claim> all = run_ledger(context);
  judge_exact_rows_by_reading(all, context);
  ASSERT_EQ(all[0].by_reading.size(), 1u);  // Thm 2.1 under the defaults only
  std::filesystem::remove_all(dir);
}

// The testbed column of Theorem 4.2 (claims/thm_4_2.cc) from a recorded circle study: a floor that
// does not fall with N and a measured mean on it fail the one-sample reading; local slopes of an
// _ex cell steeper than the printed exponent hold the expectation reading, one slower is undecided;
// nothing recorded is "not run".
TEST(Claims, Thm42TestbedVerdictsReadTheCircleStudy) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("claims_circle_" + std::to_string(getpid()));
  const fs::path circle = dir / "circle";
  fs::create_directories(circle / "floor");
  fs::create_directories(circle / "b2_q2_d1");
  fs::create_directories(circle / "b2_q2_ex");
  const auto write = [](const fs::path& f, const std::string& text) { std::ofstream(f) << text; };
  const std::string res = rate_columns().residual.name;
  write(circle / "floor" / "floor_n100.csv", truth_floor_table().header() + "one sample,100,0.1,1,0.10,0.3\nexpectation,100,0.1,1,0.01,0.02\n");
  write(circle / "floor" / "floor_n100000.csv", truth_floor_table().header() + "one sample,100000,0.003,1,0.08,0.3\n");
  write(circle / "b2_q2_d1" / "rate.csv", rate_table().header() + "100,0,1,0.01,0.15,0,1,0.3,1,50\n6400,0,1,0.01,0.085,0,1,0.3,1,50\n6400,1,1,0.01,0.087,0,1,0.3,1,50\n");
  const auto ex = [&](double last_high) {
    write(circle / "b2_q2_ex" / "rate.csv", rate_table().header() + "800,0,1,1e-05,0.01,0,1,0.01,1,50\n1600,0,1,1e-05,0.002,0,1,0.01,1,50\n");
    write(circle / "b2_q2_ex" / "rate_fit.csv", rate_fit_table().header() + res + ",1,-2,-2.1,-1.9,0,4.2,-0.5,-0.25,-0.333,0.01,\n");
    write(circle / "b2_q2_ex" / "rate_local.csv", rate_local_table().header() + res + ",1,200,400,0.1,-0.2,0.4\n" + res +
                                                      ",1,400,800,-2,-2.2,-1.8\n" + res + ",1,800,1600,-1," + std::to_string(last_high - 0.3) + "," +
                                                      std::to_string(last_high) + "\n");
  };
  ex(-0.7);
  const LedgerContext context(Config::defaults(), dir.string());
  Claim c = claim_thm_4_2(context);
  ASSERT_EQ(c.testbed.size(), 2u);
  EXPECT_EQ(to_string(c.testbed[0].verdict), "fails") << c.testbed[0].numbers;  // 0.08 > 0.1·(1000)^{−½}, mean 0.086 ≥ 0.9·0.08
  EXPECT_NE(c.testbed[0].numbers.find("measured mean 0.086 at n = 6400"), std::string::npos) << c.testbed[0].numbers;
  EXPECT_EQ(to_string(c.testbed[1].verdict), "holds") << c.testbed[1].numbers;  // the 200-400 slope is before n = 400
  EXPECT_NE(c.testbed[1].numbers.find("b2_q2_ex (unconfirmed"), std::string::npos) << c.testbed[1].numbers;
  ex(-0.4);  // the last local slope's interval reaches above −0.5
  c = claim_thm_4_2(context);
  EXPECT_EQ(to_string(c.testbed[1].verdict), "undecided") << c.testbed[1].numbers;
  fs::copy(circle / "b2_q2_ex", circle / "b2_q2_ex_s2");  // a confirmation on fresh seeds is judged instead
  ex(-0.7);
  c = claim_thm_4_2(context);
  EXPECT_EQ(to_string(c.testbed[1].verdict), "undecided") << c.testbed[1].numbers;
  EXPECT_NE(c.testbed[1].numbers.find("b2_q2_ex_s2 (confirms b2_q2_ex on fresh seeds)"), std::string::npos) << c.testbed[1].numbers;
  fs::create_directories(circle / "b2_q2_d1_lr");  // the low-rank cell reaching a larger n gives the measured mean
  write(circle / "b2_q2_d1_lr" / "rate.csv", rate_table().header() + "100,0,1,0.01,0.15,0,1,0.3,1,50\n102400,0,1,0.01,0.084,0,1,0.3,1,50\n");
  c = claim_thm_4_2(context);
  EXPECT_NE(c.testbed[0].numbers.find("measured mean 0.084 at n = 102400"), std::string::npos) << c.testbed[0].numbers;
  fs::remove_all(circle);
  c = claim_thm_4_2(context);
  EXPECT_EQ(to_string(c.testbed[0].verdict), "not run");
  EXPECT_EQ(to_string(c.testbed[1].verdict), "not run");
  fs::remove_all(dir);
}

// Thm 4.3's testbed column reads the recorded circle bound runs by their manifests' reading: holds
// within both forms at every K; undecided when a run's loss is above the FMS form (C_PI along the
// run's policies is below the theorem's sup); not run without runs.
TEST(Claims, Thm43TestbedVerdictsReadTheCircleBoundRuns) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("claims_bound_" + std::to_string(getpid()));
  const fs::path bound = dir / "circle" / "bound";
  const auto write = [](const fs::path& f, const std::string& text) { std::ofstream(f) << text; };
  const auto plant = [&](const std::string& name, const std::string& next_state, double loss) {
    fs::create_directories(bound / name);
    write(bound / name / "manifest.json",
          R"({"config": {"domain": {"gamma": 0.5, "name": "circle"}, "sampling": {"next_state": ")" + next_state + R"("}}})");
    write(bound / name / "bound.csv", bound_table().header() + "1,0.1,0.05,2,0,1,1,3,1,1,1,1,1,1\n2," + std::to_string(loss) +
                                          ",0.05,2,0,1,1,3,1,1,1,1,1,1\n");
  };
  plant("a", "sampled", 0.5);
  plant("b", "expectation", 2.5);  // above the FMS form (2), below the thesis' (3)
  const LedgerContext context(Config::defaults(), dir.string());
  Claim c = claim_thm_4_3(context);
  ASSERT_EQ(c.testbed.size(), 2u);
  EXPECT_EQ(to_string(c.testbed[0].verdict), "holds") << c.testbed[0].numbers;
  EXPECT_NE(c.testbed[0].numbers.find("a (γ = 0.5, von Mises κ = 0, K = 1..2): largest loss/bound 0.25"), std::string::npos) << c.testbed[0].numbers;
  EXPECT_EQ(to_string(c.testbed[1].verdict), "undecided") << c.testbed[1].numbers;
  fs::remove_all(bound / "a");
  c = claim_thm_4_3(context);
  EXPECT_EQ(to_string(c.testbed[0].verdict), "not run");
  fs::remove_all(dir);
}

// Eqs. 4.17/4.20's testbed column reads the circle's loss sweeps: not checkable (the horizon term),
// with the loss slope placed against both exponents and the last local slope's floor test.
TEST(Claims, Eq417420TestbedReadsTheCircleLossSweeps) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("claims_loss_" + std::to_string(getpid()));
  const fs::path cell = dir / "circle" / "loss_b2_q2_K4";
  fs::create_directories(cell);
  const auto write = [](const fs::path& f, const std::string& text) { std::ofstream(f) << text; };
  const std::string loss = rate_columns().loss.name;
  write(cell / "rate_fit.csv", rate_fit_table().header() + loss + ",1,-0.3,-0.45,-0.2,0,4.4,-0.25,-0.25,-0.333,0.5,100\n");
  write(cell / "rate_local.csv", rate_local_table().header() + loss + ",1,3200,6400,-0.1,-0.3,0.1\n");
  const LedgerContext context(Config::defaults(), dir.string());
  Claim c = claim_eq_4_17_4_20(context);
  ASSERT_EQ(c.testbed.size(), 2u);
  EXPECT_EQ(to_string(c.testbed[0].verdict), "not checkable") << c.testbed[0].numbers;
  EXPECT_NE(c.testbed[0].numbers.find("loss slope -0.3 [-0.45, -0.2] against -0.25 (4.17) and -0.5 (4.20): consistent with (4.17)"),
            std::string::npos) << c.testbed[0].numbers;
  EXPECT_NE(c.testbed[0].numbers.find("a floor is not excluded"), std::string::npos) << c.testbed[0].numbers;
  fs::remove_all(dir);
  c = claim_eq_4_17_4_20(context);
  EXPECT_EQ(to_string(c.testbed[0].verdict), "not run");
}

}  // namespace
}  // namespace apibrm::theory
