#include "experiments/check_command.h"

#include "core/error.h"
#include "experiments/check_common.h"

namespace apibrm::experiments {

int check_command(const std::vector<std::string>& args) {
  if (args.empty()) throw ConfigError("check: missing NAME (known: mixing, mixing-calibration, bound, rate, capacity, concentrability, claims)");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "mixing") return check_mixing(rest);
  if (args[0] == "mixing-calibration") return check_mixing_calibration(rest);
  if (args[0] == "bound") return check_bound(rest);
  if (args[0] == "rate") return check_rate(rest);
  if (args[0] == "capacity") return check_capacity(rest);
  if (args[0] == "concentrability") return check_concentrability(rest);
  if (args[0] == "claims") return check_claims(rest);
  throw ConfigError("check " + args[0] + ": unknown check (known: mixing, mixing-calibration, bound, rate, capacity, concentrability, claims)");
}

}  // namespace apibrm::experiments
