// experiments/saved_q.h: the model file of every learner read back gives the run's own evaluation.csv
// again (LSPI's and Q-learning's linear_model.json with the basis rebuilt from the config, fitted
// Q iteration's fqi_model.json with the trees re-grown from transitions.csv, API-BRMε's model.json),
// and what cannot be the recorded model is refused with the file named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "config/evaluation_settings.h"
#include "core/error.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "experiments/baseline_experiment.h"
#include "experiments/baseline_online_experiment.h"
#include "experiments/continuous_outputs.h"
#include "experiments/offline_experiment.h"
#include "experiments/saved_q.h"

namespace apibrm::experiments {
namespace {

namespace fs = std::filesystem;

// A run's files in a fresh folder; returns the folder.
fs::path save(const RunOutput& run, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("saved_q_test_" + std::to_string(getpid()) + "_" + name);
  fs::create_directories(dir);
  for (const auto& [file, content] : run.files) std::ofstream(dir / file) << content;
  return dir;
}

Config pendulum(const std::string& algorithm, const std::string& method) {
  Config c = Config::defaults();
  for (const std::string& kv : std::vector<std::string>{"domain.name=inverted_pendulum", "sampling.episodes=40", "sampling.steps=20", "evaluation.runs=1",
                               "evaluation.max_steps=40", "output.trajectory_steps=5", "online.steps=400", "fqi.iterations=5",
                               "fqi.trees=5", "experiment.algorithm=\"" + algorithm + "\"", "experiment.method=\"" + method + "\""})
    c.set(kv);
  return c;
}

std::string re_evaluated(const SavedQ& m) {
  const Domain& domain = *m.setup.domain;
  const ContinuousSettings cs = continuous_settings(m.config, domain);
  const EvaluationResult ev = evaluate_policy(domain, GreedyPolicy(m.q, domain.num_actions()), cs.eval,
                                              {static_cast<std::uint64_t>(m.seed), m.evaluation_point});
  return evaluation_csv(domain, ev);
}

TEST(SavedQ, EveryModelFileReproducesItsRunsEvaluation) {
  struct Case {
    std::string algorithm, method, file;
  };
  for (const Case& k : {Case{"lspi", "offline", "linear_model.json"}, Case{"lsbrm", "offline", "linear_model.json"},
                        Case{"fqi_extra_trees", "offline", "fqi_model.json"}, Case{"lspi", "online", "linear_model.json"},
                        Case{"q_learning", "online", "linear_model.json"}, Case{"api_brm", "offline", "model.json"}}) {
    const Config c = pendulum(k.algorithm, k.method);
    const RunOutput run = k.algorithm == "api_brm" ? run_offline_experiment(c)
                          : k.method == "online" ? run_baseline_online_experiment(c)
                                                 : run_baseline_experiment(c);
    const fs::path dir = save(run, k.algorithm + "_" + k.method);
    const SavedQ m = read_saved_q((dir / k.file).string());
    EXPECT_EQ(m.algorithm, k.algorithm);
    EXPECT_EQ(m.config.hash(), c.hash());
    EXPECT_EQ(re_evaluated(m), run.files.at("evaluation.csv")) << k.algorithm << " " << k.method;
    fs::remove_all(dir);
  }
}

// The message of the InputError read_saved_q throws on a file of this content (in a folder with dir's files).
std::string refusal(const fs::path& dir, const std::string& file, const nlohmann::json& content) {
  std::ofstream(dir / file) << content.dump();
  try {
    read_saved_q((dir / file).string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SavedQ, RefusesWhatCannotBeTheRecordedModel) {
  const RunOutput lspi = run_baseline_experiment(pendulum("lspi", "offline"));
  const RunOutput fqi = run_baseline_experiment(pendulum("fqi_extra_trees", "offline"));
  const fs::path dir = save(fqi, "refusals");
  const nlohmann::json linear = nlohmann::json::parse(lspi.files.at("linear_model.json"));
  const nlohmann::json trees = nlohmann::json::parse(fqi.files.at("fqi_model.json"));
  nlohmann::json w = linear;
  w["weights"].erase(0);
  EXPECT_NE(refusal(dir, "a.json", w).find("weights for a basis of"), std::string::npos);
  nlohmann::json basis = linear;
  basis["basis"] = "something else";
  EXPECT_NE(refusal(dir, "a.json", basis).find("the basis of its config"), std::string::npos);
  nlohmann::json edited = linear;
  edited["config"]["lspi"]["lambda"] = 7.0;
  EXPECT_NE(refusal(dir, "a.json", edited).find("config hash"), std::string::npos);
  nlohmann::json nodes = trees;
  nodes["nodes"] = 3;
  EXPECT_NE(refusal(dir, "a.json", nodes).find("nodes, the file records 3"), std::string::npos);
  EXPECT_NE(refusal(dir, "a.json", nlohmann::json{{"format", "x"}}).find("not an apibrm model"), std::string::npos);
  fs::remove(dir / "transitions.csv");
  EXPECT_NE(refusal(dir, "a.json", trees).find("does not exist"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace apibrm::experiments
