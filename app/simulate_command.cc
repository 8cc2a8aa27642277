#include "app/command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/domains/registry.h"
#include "core/error.h"
#include "config/config.h"
#include "core/text.h"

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

int simulate(const Args& args) {
  const std::string name = args.positional();
  if (name.empty())
    throw ConfigError("simulate: missing domain (usage: apibrm simulate DOMAIN --state x,y,... --actions i,j,... [--seed N] [--set param=value])");
  const std::vector<double> state = args.given("--state") ? parse_list("--state", args.text("--state")) : std::vector<double>{};
  const std::vector<double> actions = args.given("--actions") ? parse_list("--actions", args.text("--actions")) : std::vector<double>{};
  const long seed = args.integer("--seed");
  if (seed < 0) throw ConfigError("--seed " + args.text("--seed") + ": must be an integer >= 0");
  Config params = Config::defaults();  // only its domain.* part is used
  for (std::string kv : args.all("--set")) params.set(kv.rfind("domain.", 0) == 0 ? kv : "domain." + kv);
  if (state.empty()) throw ConfigError("simulate: --state is required");
  if (actions.empty()) throw ConfigError("simulate: --actions is required");
  const auto domain = make_domain(name, params.domain_params());
  if (static_cast<int>(state.size()) != domain->state_dim())
    throw ConfigError("--state: " + name + " has " + std::to_string(domain->state_dim()) + " state variables (" + [&] {
      std::string s;
      for (const auto& n : domain->state_names()) s += (s.empty() ? "" : ",") + n;
      return s;
    }() + "), got " + std::to_string(state.size()));
  for (double a : actions)
    if (a != std::floor(a) || a < 0 || a >= domain->num_actions())
      throw ConfigError("--actions: " + fmt(a) + " is not an action index in 0.." + std::to_string(domain->num_actions() - 1));
  // Compute everything, then print: bad input never leaves a partial table on stdout.
  std::ostringstream out;
  out << "step";
  for (const auto& n : domain->state_names()) out << "," << n;
  out << ",action,reward,terminal\n";
  Rng rng(static_cast<std::uint64_t>(seed));
  State s = Eigen::Map<const Vector>(state.data(), static_cast<Index>(state.size()));
  size_t k = 0;
  bool terminal = false;
  for (; k < actions.size() && !terminal; ++k) {
    const StepResult r = domain->step(s, static_cast<Action>(actions[k]), rng);
    out << k;
    for (Index i = 0; i < s.size(); ++i) out << "," << fmt(s(i));
    out << "," << static_cast<int>(actions[k]) << "," << fmt(r.reward) << "," << (r.terminal ? 1 : 0) << "\n";
    s = r.next_state;
    terminal = r.terminal;
  }
  out << k;
  for (Index i = 0; i < s.size(); ++i) out << "," << fmt(s(i));
  out << ",,," << (terminal ? 1 : 0) << "\n";
  std::cout << out.str();
  return 0;
}

const RegisterCommand registered({
    "simulate",
    "step a domain's generative model by hand: a CSV of states, actions, rewards on stdout",
    "DOMAIN",
    {{"--state", "X,Y,...", "", "the initial state, one value per state variable (required)"},
     {"--actions", "I,J,...", "", "the action indices to apply in order (required); stops at a terminal state"},
     {"--seed", "N", "1", "the seed of the domain's noise"},
     {"--set", "PARAM=VALUE", "", "a domain parameter (domain. may be left out: --set noise=0)", true}},
    "Columns: step, the state variables, action, reward, terminal; one row per step and a last row with the final "
    "state. DOMAIN is a registered domain name (docs/REFERENCE.md, 'Domains').",
    simulate,
});

}  // namespace

}  // namespace apibrm::app
