// A domain described once: its registry name, citation, parameters {name, default, unit,
// meaning}, factory, and the evaluation and output defaults of continuous runs. Each domain's own
// .cc defines its spec function (e.g. chain_walk_spec()); core/CMakeLists.txt lists the domains,
// one `apibrm_domain(FOLDER SPEC...)` line each, and generates the table of specs from that list
// (a generated table instead of static self-registration, which a static library would drop).
// The registry (registry.h), the unknown-parameter check, the README / REFERENCE domain tables
// and the evaluation defaults all read these specs.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

struct ParameterSpec {
  std::string name;
  std::string fallback;  // the default as text ("9.8"); "" when unset means something else (see meaning)
  std::string unit;      // "m", "s", "N", "" for dimensionless
  std::string meaning;
};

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
