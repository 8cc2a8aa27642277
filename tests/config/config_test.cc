// Config files and --set: defaults equal the thesis' chain-walk set-up; unknown keys, wrong types
// and TOML syntax errors are errors that name the key or the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <unistd.h>
#include <fstream>

#include "core/error.h"
#include "config/config.h"

namespace apibrm {
namespace {

namespace fs = std::filesystem;

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

fs::path write_temp(const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("apibrm_cfg_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(p) << text;
  return p;
}

TEST(Config, DefaultsAreTheThesisChainWalk) {
  const Config c = Config::defaults();
  EXPECT_EQ(c.string("domain.name"), "chain_walk");
  EXPECT_EQ(c.integer("sampling.episodes"), 50);
  EXPECT_EQ(c.integer("sampling.steps"), 20);
  EXPECT_EQ(c.integer("api.iterations"), 4);
  EXPECT_DOUBLE_EQ(c.number("kernel.sigma"), 1.0);
  EXPECT_DOUBLE_EQ(c.number("svr.C"), 1.0);
  EXPECT_DOUBLE_EQ(c.number("svr.epsilon"), 0.01);
}

TEST(Config, SetParsesTomlValuesAndBareWords) {
  Config c = Config::defaults();
  c.set("svr.C=10");
  c.set("api.formulation=per_transition");
  c.set("svr.bias=false");
  c.set("domain.reward_states=[1, 20]");
  EXPECT_DOUBLE_EQ(c.number("svr.C"), 10.0);
  EXPECT_EQ(c.string("api.formulation"), "per_transition");
  EXPECT_FALSE(c.boolean("svr.bias"));
  EXPECT_EQ(std::get<std::vector<double>>(c.domain_params().at("reward_states")), (std::vector<double>{1, 20}));
}

TEST(Config, ErrorsNameTheKey) {
  Config c = Config::defaults();
  EXPECT_NE(message([&] { c.set("svr.CC=1"); }).find("svr.CC: unknown configuration key"), std::string::npos);
  EXPECT_NE(message([&] { c.set("svr.C=abc"); }).find("svr.C: must be a number"), std::string::npos);
  EXPECT_NE(message([&] { c.set("api.iterations=2.5"); }).find("api.iterations: must be an integer"), std::string::npos);
  EXPECT_NE(message([&] { c.set("svr.C"); }).find("expected key=value"), std::string::npos);
  const fs::path p = write_temp("[svr]\nC = 1\nepsilonn = 0.1\n");
  EXPECT_NE(message([&] { Config::from_file(p.string()); }).find("svr.epsilonn: unknown configuration key"), std::string::npos);
  std::ofstream(p) << "[svr]\nC = \"big\"\n";
  const std::string wrong = message([&] { Config::from_file(p.string()); });
  EXPECT_NE(wrong.find("svr.C: must be a number"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find(":2"), std::string::npos) << wrong;
  std::ofstream(p) << "[svr]\nC = = 1\n";
  EXPECT_NE(message([&] { Config::from_file(p.string()); }).find(":2: TOML syntax error"), std::string::npos);
  fs::remove(p);
  EXPECT_THROW(Config::from_file("/nonexistent.toml"), InputError);
}

TEST(Config, ShippedConfigParsesToTheDefaults) {
  const Config c = Config::from_file(APIBRM_SOURCE_DIR "/experiments/configs/chain_walk_8.toml");
  EXPECT_EQ(c.string("api.formulation"), "merged_sa");
  EXPECT_DOUBLE_EQ(c.number("svr.C"), Config::defaults().number("svr.C"));
  EXPECT_EQ(c.integer("sampling.episodes"), Config::defaults().integer("sampling.episodes"));
}

// config_hash names the computation: a key only one solver reads (svr.delta: api.solver = primal)
// is left out for the others, so the hashes recorded by the grid-search study (docs/results/sweeps)
// still name their runs and a sweep resumes across versions that only added such keys.
TEST(Config, HashLeavesOutKeysTheChosenSolverDoesNotRead) {
  Config c = Config::from_file(APIBRM_SOURCE_DIR "/experiments/configs/inverted_pendulum_online.toml");
  for (const char* kv : {"kernel.sigma=0.25", "svr.C=1", "svr.epsilon=0.001", "evaluation.every=0", "experiment.seed=1"})
    c.set(kv);
  EXPECT_EQ(c.hash(), "33afd20193958ccb") << "docs/results/sweeps/pendulum/sweep.csv, its first row";
  const std::string before = c.hash();
  c.set("svr.delta=0.5");
  EXPECT_EQ(c.hash(), before) << "svr.delta is not read by the batch solver";
  Config p = Config::defaults();
  p.set("api.solver=primal");
  const std::string primal = p.hash();
  p.set("svr.delta=0.5");
  EXPECT_NE(p.hash(), primal) << "the primal solver reads svr.delta";
  // The low-rank online solver reads svr.delta, online.rank and online.rank_tolerance; no other does.
  for (const char* key : {"svr.delta=0.5", "online.rank=50", "online.rank_tolerance=0.01", "online.landmarks=\"reselect\""}) {
    Config exact = Config::from_file(APIBRM_SOURCE_DIR "/experiments/configs/inverted_pendulum_online.toml");
    const std::string plain = exact.hash();
    exact.set(key);
    EXPECT_EQ(exact.hash(), plain) << key << " is not read by the exact online solver";
    Config low = Config::from_file(APIBRM_SOURCE_DIR "/experiments/configs/inverted_pendulum_online.toml");
    low.set("online.solver=\"low_rank\"");
    const std::string chosen = low.hash();
    low.set(key);
    EXPECT_NE(low.hash(), chosen) << key << " is read by the low-rank solver";
  }
  // The default landmark rule is the rule of the runs recorded before online.landmarks existed.
  Config low = Config::from_file(APIBRM_SOURCE_DIR "/experiments/configs/inverted_pendulum_online.toml");
  low.set("online.solver=\"low_rank\"");
  const std::string before_key = low.hash();
  low.set("online.landmarks=\"arrival\"");
  EXPECT_EQ(low.hash(), before_key);
}

}  // namespace
}  // namespace apibrm
