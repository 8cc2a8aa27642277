// The field tables (config/option_fields.cc): every key once, with a meaning; the schema's default
// is the struct's default; a value set in a config reaches its member; a check names its key.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "config/config.h"
#include "config/learner_options.h"
#include "config/option_fields.h"
#include "core/error.h"

namespace apibrm {
namespace {

TEST(OptionFields, EveryKeyOnceWithAMeaning) {
  std::set<std::string> seen;
  for (const KeySpec& k : config_keys()) {
    EXPECT_TRUE(seen.insert(k.key).second) << k.key << " twice";
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    EXPECT_NE(k.key.find('.'), std::string::npos) << k.key;
  }
  EXPECT_EQ(seen.size(), config_keys().size());
  const nlohmann::json defaults = Config::defaults().to_json();
  size_t n = 0;
  for (const auto& [section, keys] : defaults.items()) n += keys.size();
  EXPECT_EQ(n, config_keys().size());  // the defaults are exactly the schema
}

TEST(OptionFields, DefaultsAreTheStructs) {
  const ApiBrmOptions api = api_options(Config::defaults(), true);
  const ApiBrmOptions plain;
  EXPECT_EQ(api.iterations, plain.iterations);
  EXPECT_EQ(api.evaluation.C, plain.evaluation.C);
  EXPECT_EQ(api.evaluation.problem.epsilon, plain.evaluation.problem.epsilon);
  EXPECT_EQ(api.evaluation.incremental.refactor_every, plain.evaluation.incremental.refactor_every);
  EXPECT_EQ(api.smo.cache_bytes, plain.smo.cache_bytes);
  EXPECT_EQ(api.smo.tolerance, plain.smo.tolerance);
  Config online = Config::defaults();
  online.set("experiment.method=online");
  const OnlineOptions o = online_options(online, true), op;
  EXPECT_EQ(o.steps, op.steps);
  EXPECT_EQ(o.explore_end_step, op.explore_end_step);
  EXPECT_EQ(o.evaluation.incremental.refactor_every, op.evaluation.incremental.refactor_every);
}

TEST(OptionFields, ValuesReachTheirMembers) {
  Config c = Config::defaults();
  for (const char* s : {"api.iterations=7", "svr.C=2.5", "svr.epsilon=0.03", "svr.bias=false", "svr.refactor_every=31",
                        "svr.cache_mb=3", "svr.tolerance=1e-5", "svr.shrinking=false", "api.solver=incremental",
                        "api.next_state_policy=epsilon_greedy", "api.next_state_epsilon=0.2", "svr.max_iterations=99"})
    c.set(s);
  const ApiBrmOptions o = api_options(c, false);
  EXPECT_EQ(o.iterations, 7);
  EXPECT_EQ(o.evaluation.C, 2.5);
  EXPECT_EQ(o.evaluation.problem.epsilon, 0.03);
  EXPECT_FALSE(o.evaluation.problem.use_bias);
  EXPECT_EQ(o.evaluation.incremental.refactor_every, 31);
  EXPECT_EQ(o.evaluation.formulation, Formulation::per_transition);  // auto on a continuous domain
  EXPECT_EQ(o.smo.cache_bytes, 3u << 20);
  EXPECT_EQ(o.smo.tolerance, 1e-5);
  EXPECT_FALSE(o.smo.shrinking);
  EXPECT_EQ(o.smo.max_iterations, 99);
  EXPECT_EQ(o.solver, PolicyEvaluationSolver::incremental);
  EXPECT_EQ(o.evaluation.readings.next_state, NextStatePolicy::epsilon_greedy);
  EXPECT_EQ(o.evaluation.readings.next_state_epsilon, 0.2);
  Config on = Config::defaults();
  for (const char* s : {"online.steps=321", "online.policy_period=3", "online.growth_period=9", "online.explore_end=0.05"})
    on.set(s);
  const OnlineOptions oo = online_options(on, true);
  EXPECT_EQ(oo.steps, 321);
  EXPECT_EQ(oo.policy_period, 3);
  EXPECT_EQ(oo.growth_period, 9);
  EXPECT_EQ(oo.explore_end, 0.05);
}

TEST(OptionFields, ChecksNameTheirKey) {
  for (const auto& [assignment, key] : std::vector<std::pair<std::string, std::string>>{
           {"svr.cache_mb=0.5", "svr.cache_mb"}, {"svr.C=-1", "svr.C"}, {"api.iterations=0", "api.iterations"},
           {"svr.refactor_every=0", "svr.refactor_every"}, {"api.solver=magic", "api.solver"}}) {
    Config c = Config::defaults();
    c.set(assignment);
    try {
      api_options(c, true);
      FAIL() << assignment;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(OptionFields, TomlText) {
  EXPECT_EQ(toml_text(ConfigValue(true)), "true");
  EXPECT_EQ(toml_text(ConfigValue(0.01)), "0.01");
  EXPECT_EQ(toml_text(ConfigValue(std::string("auto"))), "\"auto\"");
  EXPECT_EQ(toml_text(ConfigValue(std::vector<double>{10, 50, 200})), "[10, 50, 200]");
}

}  // namespace
}  // namespace apibrm
