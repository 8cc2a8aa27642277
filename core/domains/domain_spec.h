// A domain described once: its registry name, citation, parameters {name, default, unit,
// meaning}, factory, and the evaluation and output defaults of continuous runs. Each domain's own
// .cc defines its spec function (e.g. chain_walk_spec()); core/CMakeLists.txt lists the domains,
// one `apibrm_domain(FOLDER SPEC...)` line each, and generates the table of specs from that list
// (a generated table instead of static self-registration, which a static library would drop).
// The registry (registry.h), the unknown-parameter check, the docs/REFERENCE.md domain tables
// and the evaluation defaults all read these specs.
//   requires: a table's names unique, each member a double of O.
//   ensures:  read_number_parameters changes only the members p names (a non-number is a
//             ConfigError naming domain.<name>); number_parameter_specs lists the table in order.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/domains/params.h"
#include "core/mdp/domain.h"
#include "core/text.h"

namespace apibrm {

struct ParameterSpec {
  std::string name;
  std::string fallback;  // the default as text ("9.8"); "" when unset means something else (see meaning)
  std::string unit;      // "m", "s", "N", "" for dimensionless
  std::string meaning;
};

// A numeric member of a domain's Options as a parameter. One table per domain serves both its
// from_params (read_number_parameters) and its spec (number_parameter_specs), so that the name is
// written once and the default once (in Options).
template <class O>
struct NumberParameter {
  const char* name;
  double O::*member;
  const char* unit;
  const char* meaning;
};

// Sets o.*member from p[name] where p has it (a number; ConfigError naming domain.<name> otherwise).
template <class O>
void read_number_parameters(const DomainParams& p, O& o, const std::vector<NumberParameter<O>>& table) {
  for (const auto& e : table) o.*e.member = param_number(p, e.name, o.*e.member);
}

// The specs of the table, each default read from `defaults` (12 significant digits).
template <class O>
std::vector<ParameterSpec> number_parameter_specs(const std::vector<NumberParameter<O>>& table, const O& defaults = O{}) {
  std::vector<ParameterSpec> out;
  for (const auto& e : table) out.push_back({e.name, fmt(defaults.*e.member), e.unit, e.meaning});
  return out;
}

struct GridDefaults {
  std::vector<double> low, high, counts;  // one entry per state variable
};

// Where a config leaves evaluation.* / output.* empty or 0 (continuous domains).
struct OutputDefaults {
  GridDefaults evaluation;                // initial states of the score
  long runs = 10;                         // Monte-Carlo episodes per initial state
  long max_steps = 3000;                  // episode cap of the score
  GridDefaults slice;                     // the 2-D slice of policy_grid_T.csv, q_grid.csv, v_grid.csv
  std::vector<double> trajectory_start;   // trajectory.csv's initial state
  long trajectory_steps = 3000;
};

struct DomainSpec {
  std::string name;
  std::string citation;  // thesis section and sources
  std::vector<ParameterSpec> parameters;
  std::function<std::unique_ptr<Domain>(const DomainParams&)> factory;
  std::optional<OutputDefaults> outputs;  // continuous domains only
};

// Every registered domain, by name.
const std::vector<DomainSpec>& domain_specs();
// ConfigError "domain.name = ...: unknown domain (known: ...)".
const DomainSpec& domain_spec(const std::string& name);

}  // namespace apibrm
