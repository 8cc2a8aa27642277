// experiments/baseline_experiment.h end to end: LSPI on the thesis' 8-state chain writes the files
// of an API-BRMε run and finds RRRRLLLL, as does fitted Q iteration with extra trees; the same seed gives the same files; and on Lagoudakis &
// Parr's pendulum data (1000 episodes of random actions, their 30-function basis) LSPI's greedy
// policy balances for 3000 steps from (0, 0) on at least 8 of 10 seeds (Lagoudakis & Parr 2003,
// thesis lines 8105-8118).
#include <gtest/gtest.h>

#include "experiments/baseline_experiment.h"
#include "experiments/baseline_online_experiment.h"

namespace apibrm::experiments {
namespace {

const std::string kPendulum = std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/offline/inverted_pendulum_lagoudakis_parr.toml";

TEST(BaselineExperiment, LspiOnTheChainWalkWritesTheRunFiles) {
  Config c = Config::defaults();
  c.set("experiment.algorithm=lspi");
  const RunOutput a = run_baseline_experiment(c), b = run_baseline_experiment(c);
  for (const char* f : {"q_values.csv", "iterations.csv", "transitions.csv", "linear_model.json", "manifest.json"})
    EXPECT_TRUE(a.files.count(f)) << f;
  EXPECT_EQ(a.results["learned_policy"], "RRRRLLLL");
  EXPECT_EQ(a.results["algorithm"], "lspi");
  for (const char* f : {"q_values.csv", "iterations.csv", "transitions.csv", "linear_model.json"}) EXPECT_EQ(a.files.at(f), b.files.at(f)) << f;
}

TEST(BaselineExperiment, FittedQOnTheChainWalk) {
  Config c = Config::defaults();
  c.set("experiment.algorithm=fqi_extra_trees");
  c.set("fqi.iterations=30");
  const RunOutput out = run_baseline_experiment(c);
  EXPECT_TRUE(out.files.count("fqi_model.json"));
  EXPECT_EQ(out.results["learned_policy"], "RRRRLLLL");
  EXPECT_GT(out.results["model_size"].get<long>(), 50);  // tree nodes
}

TEST(BaselineExperiment, OnlineLspiAndQLearningOnTheChainWalk) {
  for (const char* algorithm : {"lspi", "q_learning"}) {
    Config c = Config::from_file(std::string(APIBRM_SOURCE_DIR) + "/experiments/configs/chain_walk_8_online.toml");
    c.set(std::string("experiment.algorithm=") + algorithm);
    const RunOutput a = run_baseline_online_experiment(c), b = run_baseline_online_experiment(c);
    for (const char* f : {"q_values.csv", "learning_curve.csv", "linear_model.json", "manifest.json"}) EXPECT_TRUE(a.files.count(f)) << f;
    EXPECT_EQ(a.files.at("q_values.csv"), b.files.at("q_values.csv")) << algorithm;
    EXPECT_EQ(a.files.at("linear_model.json"), b.files.at("linear_model.json")) << algorithm;
  }
}

TEST(BaselineExperiment, LspiBalancesThePendulumFromRestOnEightOfTenSeeds) {
  int balanced = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    Config c = Config::from_file(kPendulum);
    c.set("experiment.algorithm=lspi");
    c.set("experiment.seed=" + std::to_string(seed));
    c.set("output.trajectory_start=[0, 0]");
    c.set("evaluation.runs=1");  // the score is not what this test reads
    const RunOutput out = run_baseline_experiment(c);
    EXPECT_TRUE(out.files.count("evaluation.csv"));
    balanced += out.results["trajectory_steps"].get<long>() == 3000;
  }
  EXPECT_GE(balanced, 8);
}

}  // namespace
}  // namespace apibrm::experiments
