// continuous_settings (config/evaluation_settings.h): the domain spec's defaults where a config is
// silent, the config's grids where it speaks, and errors that name the key.
#include <gtest/gtest.h>

#include <string>

#include "config/evaluation_settings.h"
#include "core/domains/registry.h"
#include "core/error.h"

namespace apibrm {
namespace {

Config pendulum() {
  Config c = Config::defaults();
  c.set("domain.name=inverted_pendulum");
  return c;
}

TEST(EvaluationSettings, DomainDefaults) {
  const auto d = make_domain("inverted_pendulum");
  const ContinuousSettings s = continuous_settings(pendulum(), *d);
  EXPECT_EQ(s.eval.initial_states.size(), 25u);  // 5 × 5 around upright
  EXPECT_EQ(s.eval.runs_per_state, 10);
  EXPECT_EQ(s.eval.max_steps, 3000);
  EXPECT_EQ(s.slice.size(), 41u * 41u);
  EXPECT_EQ(s.snapshots, (std::vector<double>{10, 50, 200}));
  EXPECT_EQ(s.trajectory_steps, 3000);
}

TEST(EvaluationSettings, ConfigOverrides) {
  Config c = pendulum();
  for (const char* kv : {"evaluation.grid_low=[0, 0]", "evaluation.grid_high=[0.1, 0]", "evaluation.grid_counts=[2, 1]",
                         "evaluation.runs=3", "evaluation.max_steps=40", "output.snapshot_times=[5, 1]",
                         "output.trajectory_steps=7"})
    c.set(kv);
  const ContinuousSettings s = continuous_settings(c, *make_domain("inverted_pendulum"));
  EXPECT_EQ(s.eval.initial_states.size(), 2u);
  EXPECT_EQ(s.eval.runs_per_state, 3);
  EXPECT_EQ(s.eval.max_steps, 40);
  EXPECT_EQ(s.snapshots, (std::vector<double>{1, 5}));  // sorted
  EXPECT_EQ(s.trajectory_steps, 7);
}

TEST(EvaluationSettings, ErrorsNameTheKey) {
  const auto d = make_domain("inverted_pendulum");
  for (const auto& [kv, key] : std::vector<std::pair<std::string, std::string>>{
           {"evaluation.grid_low=[0]", "evaluation.grid_low"}, {"output.slice_low=[0]", "output.slice_low"},
           {"output.trajectory_start=[0]", "output.trajectory_start"}, {"evaluation.runs=-1", "evaluation.runs"},
           {"output.snapshot_times=[-1]", "output.snapshot_times"}}) {
    Config c = pendulum();
    c.set(kv);
    try {
      continuous_settings(c, *d);
      FAIL() << kv;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace apibrm
