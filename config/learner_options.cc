#include "config/learner_options.h"

#include "config/setup.h"
#include "core/error.h"

namespace apibrm {

ApiBrmOptions api_options(const Config& c, bool finite) {
  ApiBrmOptions o;
  o.iterations = static_cast<int>(c.integer("api.iterations"));
  o.C = c.number("svr.C");
  o.epsilon = c.number("svr.epsilon");
  o.use_bias = c.boolean("svr.bias");
  o.formulation = formulation_of(c, finite);
  o.next_state_policy = parse_next_state_policy(c.string("api.next_state_policy"));
  o.next_state_epsilon = c.number("api.next_state_epsilon");
  o.smo.tolerance = c.number("svr.tolerance");
  o.smo.shrinking = c.boolean("svr.shrinking");
  const double mb = c.number("svr.cache_mb");
  require(mb >= 1.0 && mb <= 1.0e6, "svr.cache_mb", mb, "in [1, 1e6]");
  o.smo.cache_bytes = static_cast<std::size_t>(mb * 1024.0 * 1024.0);
  o.smo.max_iterations = c.integer("svr.max_iterations");
  o.solver = parse_solver(c.string("api.solver"));
  o.refactor_every = c.integer("svr.refactor_every");
  o.validate();
  return o;
}

OnlineOptions online_options(const Config& c, bool finite) {
  OnlineOptions o;
  const std::string method = c.string("experiment.method");
  o.method = method == "growth" ? OnlineMethod::growth : OnlineMethod::online;
  o.steps = c.integer("online.steps");
  o.episode_length = c.integer("online.episode_length");
  o.policy_period = c.integer("online.policy_period");
  o.explore_start = c.number("online.explore_start");
  o.explore_end = c.number("online.explore_end");
  o.explore_end_step = c.integer("online.explore_end_step");
  o.growth_period = c.integer("online.growth_period");
  o.initial_episodes = c.integer("online.initial_episodes");
  o.repair_every = c.integer("online.repair_every");
  o.refactor_every = c.integer("svr.refactor_every");
  o.C = c.number("svr.C");
  o.epsilon = c.number("svr.epsilon");
  o.use_bias = c.boolean("svr.bias");
  o.formulation = formulation_of(c, finite);
  if (c.string("api.next_state_policy") != "greedy")
    throw ConfigError("api.next_state_policy = \"" + c.string("api.next_state_policy") +
                      "\": online runs freeze the greedy next-state policy (\"greedy\")");
  o.validate();
  return o;
}

}  // namespace apibrm
