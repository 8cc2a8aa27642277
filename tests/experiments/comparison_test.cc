// experiments/comparison.h: the seed lists, one row per (algorithm, seed) with every run's files,
// one copy of each seed's data (every offline learner wrote the same transitions.csv, or the
// comparison would have thrown), the same comparison.csv but for learning_s on 1 and 2 threads,
// and refusals before any run.
#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"
#include "core/parallel.h"
#include "experiments/comparison.h"

namespace apibrm::experiments {
namespace {

TEST(Comparison, SeedLists) {
  EXPECT_EQ(parse_seeds("1-3"), (std::vector<long>{1, 2, 3}));
  EXPECT_EQ(parse_seeds("4,1,7-8"), (std::vector<long>{4, 1, 7, 8}));
  for (const char* bad : {"", "a", "3-1", "1,1", "-2", "1-"}) EXPECT_THROW(parse_seeds(bad), ConfigError) << bad;
}

// comparison.csv without its learning_s column (the only one that may change between runs).
std::string without_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    cells.erase(cells.begin() + 10);
    for (const std::string& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

TEST(Comparison, AlgorithmsAreParsedOnceInOrder) {
  EXPECT_EQ(parse_algorithms("lspi,api_brm"), (std::vector<Algorithm>{Algorithm::lspi, Algorithm::api_brm}));
  EXPECT_THROW(parse_algorithms("lspi,sarsa"), ConfigError);
  EXPECT_THROW(parse_algorithms("lspi,lspi"), ConfigError);
  EXPECT_THROW(parse_algorithms(""), ConfigError);
}

TEST(Comparison, SameDataSameRowsForEveryThreadCount) {
  const ComparisonRequest q{Config::defaults(), {Algorithm::api_brm, Algorithm::lspi, Algorithm::lsbrm, Algorithm::fqi_extra_trees}, {1, 2}};
  int lines = 0;
  set_threads(1);
  const RunOutput a = run_comparison(q, [&](const std::string&) { ++lines; });
  set_threads(2);
  const RunOutput b = run_comparison(q, [](const std::string&) {});
  set_threads(0);
  EXPECT_EQ(lines, 8);
  for (const char* f : {"comparison.csv", "summary.md", "manifest.json", "data/seed-1.transitions.csv", "data/seed-2.transitions.csv",
                        "runs/lspi-seed2/q_values.csv", "runs/fqi_extra_trees-seed1/fqi_model.json", "runs/api_brm-seed1/model.json"})
    EXPECT_TRUE(a.files.count(f)) << f;
  EXPECT_EQ(a.files.at("data/seed-1.transitions.csv"), a.files.at("runs/lspi-seed1/transitions.csv"));
  EXPECT_NE(a.files.at("data/seed-1.transitions.csv"), a.files.at("data/seed-2.transitions.csv"));
  EXPECT_EQ(without_times(a.files.at("comparison.csv")), without_times(b.files.at("comparison.csv")));
  ASSERT_EQ(a.files.size(), b.files.size());
  for (const auto& [name, content] : a.files) {  // the seeds ran side by side on 2 threads
    if (name.find("manifest.json") == std::string::npos && name != "comparison.csv" && name != "summary.md") {
      EXPECT_EQ(content, b.files.at(name)) << name;
    }
  }
  EXPECT_NE(a.files.at("comparison.csv").find("\nlsbrm,offline,1,1000,"), std::string::npos) << a.files.at("comparison.csv");
  EXPECT_NE(a.summary.find("| lspi | offline | 2/2"), std::string::npos) << a.summary;
}

TEST(Comparison, RefusesBeforeAnyRun) {
  int runs = 0;
  auto count = [&](const std::string&) { ++runs; };
  EXPECT_THROW(run_comparison({Config::defaults(), {Algorithm::lspi, Algorithm::lspi}, {1}}, count), ConfigError);
  EXPECT_THROW(run_comparison({Config::defaults(), {}, {1}}, count), ConfigError);
  EXPECT_EQ(runs, 0);
}

}  // namespace
}  // namespace apibrm::experiments
