// experiments/sweep_plan, sweep_table, sweep_selection: the grid, the cells, the tables and the
// selection on known answers (the processes themselves: tests/experiments/sweep_test.sh).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/text.h"
#include "experiments/sweep_table.h"

namespace apibrm::experiments {
namespace {

TEST(SweepGrid, SplitsAtTopLevelCommasOnly) {
  const GridAxis a = parse_grid("svr.C=1, 10,100");
  EXPECT_EQ(a.key, "svr.C");
  EXPECT_EQ(a.values, (std::vector<std::string>{"1", "10", "100"}));
  const GridAxis b = parse_grid("output.snapshot_times=[1,5],[2, 3]");
  EXPECT_EQ(b.values, (std::vector<std::string>{"[1,5]", "[2, 3]"}));
  const GridAxis c = parse_grid("experiment.name=\"a,b\",'c'");
  EXPECT_EQ(c.values, (std::vector<std::string>{"\"a,b\"", "'c'"}));
}

TEST(SweepGrid, RefusesMalformedAxes) {
  EXPECT_THROW(parse_grid("svr.C"), ConfigError);
  EXPECT_THROW(parse_grid("=1,2"), ConfigError);
  EXPECT_THROW(parse_grid("svr.C=1,,2"), ConfigError);
  EXPECT_THROW(parse_grid("svr.C=1,1"), ConfigError);
  EXPECT_THROW(grid_cells({parse_grid("svr.C=1"), parse_grid("svr.C=2")}), ConfigError);
}

TEST(SweepGrid, CartesianProductFirstAxisSlowest) {
  const std::vector<Cell> cells = grid_cells({parse_grid("kernel.sigma=0.5,1"), parse_grid("svr.C=1,10,100")});
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].name, "kernel.sigma=0.5+svr.C=1");
  EXPECT_EQ(cells[2].name, "kernel.sigma=0.5+svr.C=100");
  EXPECT_EQ(cells[3].name, "kernel.sigma=1+svr.C=1");
  EXPECT_EQ(cells[5].sets(), (std::vector<std::string>{"kernel.sigma=1", "svr.C=100"}));
  // Quotes leave the folder name; no grid is one cell, the config as given.
  EXPECT_EQ(grid_cells({parse_grid("svr.bias_coefficient=\"absorbing\"")})[0].name, "svr.bias_coefficient=absorbing");
  EXPECT_EQ(grid_cells({}).size(), 1u);
  EXPECT_EQ(grid_cells({})[0].name, "base");
}

TEST(SweepPlan, RunsResolveToTheConfigAnApibrmRunWouldUse) {
  SweepRequest q;
  q.base_sets = {"api.iterations=3"};
  q.screen_sets = {"svr.epsilon=0.1"};
  q.cells = grid_cells({parse_grid("svr.C=1,10")});
  q.seeds = {1, 2};
  const std::vector<RunSpec> runs = screening_runs(q);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].folder, "screen/svr.C=1/seed-2");
  EXPECT_EQ(runs[1].sets, (std::vector<std::string>{"api.iterations=3", "svr.C=1", "svr.epsilon=0.1"}));
  Config c = Config::defaults();
  for (const char* s : {"api.iterations=3", "svr.C=1", "svr.epsilon=0.1", "experiment.seed=2"}) c.set(s);
  EXPECT_EQ(runs[1].config_hash, c.hash());
  const RunSpec confirm = make_run(q, Phase::confirm, 1, 11);
  EXPECT_EQ(confirm.folder, "confirm/svr.C=10/seed-11");
  EXPECT_EQ(confirm.sets, (std::vector<std::string>{"api.iterations=3", "svr.C=10"}));  // no screening set
  // A value out of range is refused before anything runs, naming the key.
  q.cells = grid_cells({parse_grid("svr.C=-1")});
  try {
    screening_runs(q);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("svr.C"), std::string::npos) << e.what();
  }
}

TEST(SweepSelection, ParsesMetricDirectionAndConstraints) {
  const Selection s = parse_selection("survived_fraction,support_fraction_last<0.05,score>=-1");
  EXPECT_EQ(s.metric, "survived_fraction");
  EXPECT_TRUE(s.maximize);
  ASSERT_EQ(s.constraints.size(), 2u);
  EXPECT_TRUE(s.constraints[0].holds(0.04));
  EXPECT_FALSE(s.constraints[0].holds(0.05));
  EXPECT_TRUE(s.constraints[1].holds(-1.0));
  EXPECT_FALSE(s.constraints[1].holds(std::nan("")));
  EXPECT_EQ(s.constraints[1].text(), "score>=-1");
  EXPECT_FALSE(parse_selection("loss:min").maximize);
  EXPECT_THROW(parse_selection("loss:up"), ConfigError);
  EXPECT_THROW(parse_selection("loss,support<"), ConfigError);
  EXPECT_THROW(parse_selection("<0.5"), ConfigError);
}

// Three cells of two screening seeds with known metrics.
struct Fixture {
  SweepRequest q;
  SweepTables t;
  Fixture() {
    q.cells = grid_cells({parse_grid("svr.C=1,10,100")});
    t.request = &q;
    t.axis_keys = {"svr.C"};
    const double score[3][2] = {{0.2, 0.4}, {0.9, 0.7}, {0.95, 0.85}};
    const double support[3][2] = {{0.01, 0.01}, {0.02, 0.04}, {0.5, 0.6}};
    for (size_t c = 0; c < 3; ++c)
      for (long s = 0; s < 2; ++s) {
        RunSpec r;
        r.cell = c;
        r.seed = s + 1;
        r.folder = "screen/" + q.cells[c].name + "/seed-" + std::to_string(s + 1);
        r.config_hash = "h" + std::to_string(c) + std::to_string(s);
        RunRecord rec;
        rec.status = RunStatus::ok;
        rec.results = {{"score", score[c][s]}, {"support_fraction_last", support[c][s]}, {"policy", "LR"}};
        rec.wall_s = 1.5;
        t.runs.push_back(r);
        t.records.push_back(rec);
      }
  }
};

TEST(SweepSelection, BestEligibleCellOnScreeningMeans) {
  Fixture f;
  const Selection best = parse_selection("score");
  EXPECT_EQ(*choose(f.t, best).cell, 2u);  // 0.9 mean
  const Selection sparse = parse_selection("score,support_fraction_last<0.05");
  const Chosen c = choose(f.t, sparse);
  EXPECT_EQ(*c.cell, 1u);  // 0.8 mean, support 0.03
  EXPECT_EQ(c.eligible, 2u);
  EXPECT_EQ(*choose(f.t, parse_selection("score:min")).cell, 0u);
  // A cell with an unfinished screening run is not eligible.
  f.t.records[5].status = RunStatus::failed;
  EXPECT_EQ(*choose(f.t, best).cell, 1u);
  EXPECT_FALSE(choose(f.t, parse_selection("score,support_fraction_last<0.001")).cell);
}

TEST(SweepSelection, TiesGoToTheTieBreakerThenTheFirstCell) {
  Fixture f;
  for (RunRecord& r : f.t.records) r.results["goal"] = 1.0;  // every cell reaches the goal
  EXPECT_EQ(*choose(f.t, parse_selection("goal")).cell, 0u);
  EXPECT_EQ(*choose(f.t, parse_selection("goal/score")).cell, 2u);
  EXPECT_EQ(*choose(f.t, parse_selection("goal/support_fraction_last:min")).cell, 0u);
  EXPECT_EQ(*choose(f.t, parse_selection("goal/score,support_fraction_last<0.05")).cell, 1u);
  EXPECT_EQ(parse_selection("goal/score:min").ties, (std::vector<std::pair<std::string, bool>>{{"score", false}}));
  EXPECT_THROW(parse_selection("goal/"), ConfigError);
}

TEST(SweepTables, SummaryHasTheMeanAndStudentInterval) {
  Fixture f;
  const std::string csv = f.t.summary_csv();
  // Cell C=10: mean 0.8, half-width t(0.975, 1) * s / sqrt(2) = 12.706 * 0.141421 / 1.414214 = 1.2706.
  std::istringstream in(csv);
  std::string head, line;
  std::getline(in, head);
  EXPECT_EQ(head, "phase,svr.C,runs,ok,failed,score_mean,score_low,score_high,support_fraction_last_mean,support_fraction_last_low,"
                  "support_fraction_last_high");
  std::getline(in, line);
  std::getline(in, line);
  const std::vector<std::string> cells = split_csv_line(line);
  ASSERT_EQ(cells.size(), 11u);
  EXPECT_EQ(cells[1], "10");
  EXPECT_NEAR(std::stod(cells[5]), 0.8, 1e-12);
  EXPECT_NEAR(std::stod(cells[7]) - 0.8, 12.706 * 0.1, 1e-3);
}

TEST(SweepTables, RecordedRowsRoundTripTheirResults) {
  Fixture f;
  // A timed-out run is a record too: on another machine it is kept, not made again (unless --retry-failed).
  f.t.records[5] = RunRecord{RunStatus::timeout, "timeout: killed after 900 s"};
  f.t.records[5].wall_s = 900.5;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "apibrm_sweep_test";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "sweep.csv") << f.t.sweep_csv(); }
  const auto rows = recorded_rows(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 6u);
  const auto& [hash, rec] = rows.at("screen/svr.C=10/seed-2");
  EXPECT_EQ(hash, "h11");
  EXPECT_EQ(rec.results, f.t.records[3].results);
  EXPECT_EQ(rec.wall_s, 1.5);
  const RunRecord& timeout = rows.at("screen/svr.C=100/seed-2").second;
  EXPECT_EQ(timeout.status, RunStatus::timeout);
  EXPECT_EQ(timeout.error, "timeout: killed after 900 s");
  EXPECT_TRUE(timeout.results.empty());
  // Rebuilt from the recorded rows, the table is the same text.
  SweepTables again = f.t;
  for (size_t i = 0; i < again.runs.size(); ++i) again.records[i] = rows.at(again.runs[i].folder).second;
  EXPECT_EQ(again.sweep_csv(), f.t.sweep_csv());
  std::filesystem::remove_all(dir);
}

TEST(RunStatus, OneNameTableParsesWhatItWrites) {
  for (const auto& n : kRunStatuses) EXPECT_EQ(parse_run_status(to_string(n.value), "x"), n.value);
  try {
    parse_run_status("done", "sweep.csv");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "sweep.csv = \"done\": must be \"pending\", \"ok\", \"failed\", \"timeout\" or \"skipped\"");
  }
  EXPECT_TRUE(did_not_finish(RunStatus::timeout));
  EXPECT_FALSE(did_not_finish(RunStatus::skipped));
}

}  // namespace
}  // namespace apibrm::experiments
