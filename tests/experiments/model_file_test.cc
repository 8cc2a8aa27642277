// model.json (experiments/model_file.h): a saved Q̂ read back gives the same values everywhere, and
// models of another format version, with an edited config or of a mismatched domain are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "experiments/model_file.h"
#include "experiments/offline_experiment.h"

namespace apibrm::experiments {
namespace {

namespace fs = std::filesystem;

fs::path save(const std::string& name, const std::string& content) {
  const fs::path p = fs::temp_directory_path() / ("model_file_test_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(p) << content;
  return p;
}

Config pendulum() {
  Config c = Config::defaults();
  for (const char* kv : {"domain.name=inverted_pendulum", "sampling.episodes=10", "sampling.steps=30", "evaluation.runs=1",
                         "evaluation.max_steps=10", "output.trajectory_steps=5", "kernel.sigma=0.7"})
    c.set(kv);
  return c;
}

TEST(ModelFile, RoundTripGivesTheSameQ) {
  const Config c = pendulum();
  const RunOutput run = run_offline_experiment(c);
  const fs::path p = save("model.json", run.files.at("model.json"));
  const SavedModel m = read_model(p.string());
  EXPECT_EQ(m.config.hash(), c.hash());
  EXPECT_EQ(m.seed, 1);
  EXPECT_EQ(m.evaluation_point, 0);
  // Against the Q̂ of a second identical run: same values at random states.
  const SavedModel again = read_model(save("again.json", run_offline_experiment(c).files.at("model.json")).string());
  Rng rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20; ++i) {
    const State s = (State(2) << u(rng), 3 * u(rng)).finished();
    EXPECT_TRUE(m.q->values(s).isApprox(again.q->values(s), 1e-15));
  }
  EXPECT_GT(m.q->num_points(), 0);
  fs::remove(p);
}

TEST(ModelFile, RefusesWhatItCannotUse) {
  nlohmann::json m = nlohmann::json::parse(run_offline_experiment(pendulum()).files.at("model.json"));
  auto refused = [](const nlohmann::json& j, const std::string& what) {
    const fs::path p = save("bad.json", j.dump());
    try {
      read_model(p.string());
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    fs::remove(p);
  };
  nlohmann::json v = m;
  v["format_version"] = 99;
  refused(v, "format version 99");
  nlohmann::json edited = m;
  edited["config"]["svr"]["C"] = 123.0;
  refused(edited, "config hash");
  nlohmann::json other = m;
  other["domain"] = "car_on_hill";
  refused(other, "domain");
  nlohmann::json short_point = m;
  short_point["points"][0] = {0.1};
  refused(short_point, "point 0");
  refused(nlohmann::json{{"format", "something"}}, "not an apibrm model");
  EXPECT_THROW(read_model("/nonexistent/model.json"), InputError);
}

}  // namespace
}  // namespace apibrm::experiments
