// Named domain parameters as they come from a config's [domain] table or `--set domain.x=v`.
// Each domain's factory takes the ones it knows and rejects any other with a ConfigError.
//   requires: nothing of p (any map).
//   ensures:  each accessor returns p[key] of its type, the fallback when absent; anything else is a
//             ConfigError naming domain.<key>; reject_unknown returns only when every key is known.
#pragma once

#include <map>
#include <string>
#include <variant>
#include <vector>

namespace apibrm {

using ParamValue = std::variant<double, std::string, std::vector<double>>;
using DomainParams = std::map<std::string, ParamValue>;

// Typed access; a missing key yields `fallback`, a value of the wrong type throws ConfigError
// naming "domain.<key>".
double param_number(const DomainParams& p, const std::string& key, double fallback);
std::string param_string(const DomainParams& p, const std::string& key, const std::string& fallback);
std::vector<double> param_list(const DomainParams& p, const std::string& key, const std::vector<double>& fallback);
// A 0/1 switch: p[key] must be the number 0 or 1 (ConfigError naming domain.<key> otherwise).
bool param_flag(const DomainParams& p, const std::string& key, bool fallback);
// Throws ConfigError naming the first key of p that is not in `known`.
void reject_unknown(const DomainParams& p, const std::vector<std::string>& known, const std::string& domain);

}  // namespace apibrm
