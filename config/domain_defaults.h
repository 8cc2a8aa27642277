// Per-domain defaults of the evaluation and output settings of continuous runs (thesis §5.6–5.9),
// used where a config leaves evaluation.* / output.* empty or 0. The thesis does not print its
// evaluation grids except for the bicycle (ψ₀ ∈ [−π, π], the rest 0) and, through Ernst et al.
// 2005, the car on the hill (289 states); the other grids are our choice, documented in README
// and docs/DEVIATIONS.md (E1).
#pragma once

#include <string>
#include <vector>

namespace apibrm {

struct GridSpec {
  std::vector<double> low, high, counts;  // one entry per state variable
};

struct DomainDefaults {
  GridSpec evaluation;                    // initial states of the score
  long runs = 10;                         // Monte-Carlo episodes per initial state
  long max_steps = 3000;                  // episode cap of the score (§5.6–5.9)
  GridSpec slice;                         // the 2-D slice of policy_grid_T.csv, q_grid.csv, v_grid.csv
  std::vector<double> trajectory_start;   // trajectory.csv's initial state
  long trajectory_steps = 3000;
};

// Defaults for a registered continuous domain (by registry name); ConfigError for others.
DomainDefaults domain_defaults(const std::string& domain_name);

}  // namespace apibrm
