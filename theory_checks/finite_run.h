// Offline API-BRMε on a finite domain with everything the exact checks need (check bound, the
// claims ledger): the data D_n `apibrm run` collects, Q̂_1..Q̂_K tabulated, the policies
// π_0..π_{K−1} they evaluate (π_0 = greedy(Q̂_0 ≡ 0), DEVIATIONS A1), and ν, the data's distribution.
// requires: a config whose domain is finite (ConfigError otherwise); K ≥ 1; solver an api.solver name.
// ensures:  q, pi and status of K entries each; nu a distribution over the N·|A| pairs; the data
//           are `apibrm run`'s for the same config and seed.
#pragma once

#include <string>
#include <vector>

#include "config/config.h"
#include "config/setup.h"
#include "core/svr/solution.h"
#include "core/mdp/tabular_mdp.h"
#include "core/mdp/transition.h"

namespace apibrm::theory {

struct FiniteRun {
  Setup setup;
  TabularMdp mdp;
  Dataset data;
  std::vector<Matrix> q;          // Q̂_{k+1} tabulated, k = 0..K−1
  std::vector<TabularPolicy> pi;  // π_k
  std::vector<svr::Status> status;  // the solver's status of each evaluation
  Vector nu;                      // the data's state-action distribution (index s·|A| + a)
};

// The run of `config` as it is (ConfigError when its domain is not finite).
FiniteRun finite_run(const Config& config);
// `base` with api.iterations = K and api.solver = solver.
FiniteRun chain_run(const Config& base, int K, const std::string& solver);

}  // namespace apibrm::theory
