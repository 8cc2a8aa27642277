// What both learners (offline Algorithm 1, online Algorithm 3) need to evaluate a policy by
// minimising the ε-insensitive Bellman residual: the box bound C, the SVR problem's settings, the
// formulation of the samples and the exact incremental solver's settings. Each default is written
// here once; the config schema reads it (config/option_fields.cc).
//   requires: nothing at construction (the defaults are valid).
//   ensures:  validate() returns only for C > 0 and valid solver settings, else a ConfigError
//             naming the key.
#pragma once

#include "core/rl/bellman_samples.h"
#include "core/svr/settings.h"

namespace apibrm {

struct PolicyEvaluationSettings {
  double C = 1.0;  // box bound per transition, C_t = count·C (λ = 1/(2nC), §3.5)
  svr::ProblemSettings problem;                       // ε and the bias switch
  Formulation formulation = Formulation::merged_sa;   // §3.11 on finite domains
  svr::IncrementalSettings incremental;               // api.solver = incremental, and online runs
  BellmanReadings readings;                           // the bias coefficient and the terminal treatment
  void validate() const;                              // ConfigError naming svr.C, svr.epsilon, ...
};

}  // namespace apibrm
