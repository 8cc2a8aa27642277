#include "app/command.h"

#include <cmath>
#include <memory>
#include <optional>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/domains/registry.h"
#include "core/rl/policy.h"
#include "experiments/saved_q.h"
#include "core/error.h"
#include "config/config.h"
#include "core/text.h"
#include "experiments/continuous_tables.h"

namespace apibrm::app {

namespace {
std::vector<double> parse_list(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw ConfigError(flag + " " + text + ": '" + item + "' is not a finite number");
    out.push_back(v);
  }
  if (out.empty()) throw ConfigError(flag + ": needs a comma-separated list");
  return out;
}

// The actions to apply: the --actions list, or (--model) the greedy policy of a saved Q̂ for --steps steps.
struct ActionSource {
  std::vector<double> list;
  std::optional<experiments::SavedQ> model;
  std::unique_ptr<GreedyPolicy> greedy;
  size_t steps = 0;
  Action at(size_t k, const Domain& d, const State& s) const {
    return greedy ? greedy->action(d.acting_state(s)) : static_cast<Action>(list[k]);
  }
};

ActionSource action_source(const Args& args, const Domain& domain) {
  ActionSource src;
  if (args.given("--model") == args.given("--actions")) throw ConfigError("simulate: give either --actions or --model (with --steps)");
  if (args.given("--actions")) {
    src.list = parse_list("--actions", args.text("--actions"));
    for (double a : src.list)
      if (a != std::floor(a) || a < 0 || a >= domain.num_actions())
        throw ConfigError("--actions: " + fmt(a) + " is not an action index in 0.." + std::to_string(domain.num_actions() - 1));
    src.steps = src.list.size();
    return src;
  }
  if (!args.given("--steps")) throw ConfigError("--steps: simulate --model needs the number of steps");
  const long steps = args.integer("--steps");
  require_option(steps >= 1, "steps", static_cast<double>(steps), ">= 1");
  src.steps = static_cast<size_t>(steps);
  src.model = experiments::read_saved_q(args.text("--model"));
  if (src.model->config.string("domain.name") != domain.name())
    throw ConfigError("--model " + args.text("--model") + ": a model of " + src.model->config.string("domain.name") + ", not " + domain.name());
  src.greedy = std::make_unique<GreedyPolicy>(src.model->q, domain.num_actions());
  return src;
}

int simulate(const Args& args) {
  const std::string name = args.positional();
  if (name.empty())
    throw ConfigError("simulate: missing domain (usage: apibrm simulate DOMAIN --state x,y,... --actions i,j,... [--seed N] [--set param=value])");
  const std::vector<double> state = args.given("--state") ? parse_list("--state", args.text("--state")) : std::vector<double>{};
  const long seed = args.integer("--seed");
  if (seed < 0) throw ConfigError("--seed " + args.text("--seed") + ": must be an integer >= 0");
  Config params = Config::defaults();  // only its domain.* part is used
  for (std::string kv : args.all("--set")) params.set(kv.rfind("domain.", 0) == 0 ? kv : "domain." + kv);
  if (state.empty()) throw ConfigError("simulate: --state is required");
  if (!args.given("--actions") && !args.given("--model")) throw ConfigError("simulate: --actions is required");
  const auto domain = make_domain(name, params.domain_params());
  if (static_cast<int>(state.size()) != domain->state_dim())
    throw ConfigError("--state: " + name + " has " + std::to_string(domain->state_dim()) + " state variables (" + [&] {
      std::string s;
      for (const auto& n : domain->state_names()) s += (s.empty() ? "" : ",") + n;
      return s;
    }() + "), got " + std::to_string(state.size()));
  const ActionSource actions = action_source(args, *domain);
  // Compute everything, then print: bad input never leaves a partial table on stdout.
  const Table<experiments::SimulateRow> table = experiments::simulate_table(domain->state_names());
  std::string out = table.header();
  Rng rng(static_cast<std::uint64_t>(seed));
  State s = Eigen::Map<const Vector>(state.data(), static_cast<Index>(state.size()));
  long k = 0;
  bool terminal = false;
  for (; static_cast<size_t>(k) < actions.steps && !terminal; ++k) {
    const Action a = actions.at(static_cast<size_t>(k), *domain, s);
    const StepResult r = domain->step(s, a, rng);
    out += table.row({k, s, false, a, r.reward, r.terminal});
    s = r.next_state;
    terminal = r.terminal;
  }
  out += table.row({k, s, true, 0, 0.0, terminal});
  std::cout << out;
  return 0;
}

const RegisterCommand registered({
    "simulate",
    "step a domain's generative model by hand: a CSV of states, actions, rewards on stdout",
    "DOMAIN",
    {{"--state", "X,Y,...", "", "the initial state, one value per state variable (required)"},
     {"--actions", "I,J,...", "", "the action indices to apply in order (or --model); stops at a terminal state"},
     {"--model", "MODEL", "", "instead of --actions: the greedy policy of a saved model.json of this domain"},
     {"--steps", "N", "", "with --model: the number of steps"},
     {"--seed", "N", "1", "the seed of the domain's noise"},
     {"--set", "PARAM=VALUE", "", "a domain parameter (domain. may be left out: --set noise=0)", true}},
    "Columns: step, the state variables, action, reward, terminal; one row per step and a last row with the final "
    "state. DOMAIN is a registered domain name (docs/REFERENCE.md, 'Domains').",
    simulate,
});

}  // namespace

}  // namespace apibrm::app
