#include "experiments/simulate_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/domains/registry.h"
#include "core/error.h"
#include "experiments/common.h"
#include "experiments/config.h"

namespace apibrm::experiments {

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
}  // namespace

int simulate_command(const std::vector<std::string>& args) {
  if (args.empty() || args[0].empty() || args[0][0] == '-')
    throw ConfigError("simulate: missing domain (usage: apibrm simulate DOMAIN --state x,y,... --actions i,j,... [--seed N] [--set param=value])");
  const std::string name = args[0];
  std::vector<double> state, actions;
  long seed = 1;
  Config params = Config::defaults();  // only its domain.* part is used
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw ConfigError(a + ": missing value");
      return args[++i];
    };
    if (a == "--state") state = parse_list("--state", value());
    else if (a == "--actions") actions = parse_list("--actions", value());
    else if (a == "--seed") {
      const std::string v = value();
      char* end = nullptr;
      seed = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || seed < 0) throw ConfigError("--seed " + v + ": must be an integer >= 0");
    } else if (a == "--set") {
      std::string kv = value();
      if (kv.rfind("domain.", 0) != 0) kv = "domain." + kv;
      params.set(kv);
    } else {
      throw ConfigError(a + ": unknown option of 'apibrm simulate' (known: --state, --actions, --seed, --set)");
    }
  }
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

}  // namespace apibrm::experiments
