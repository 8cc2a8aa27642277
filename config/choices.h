// Every enumerated choice of a config parsed once, when a command reads the config (app/config_flags.h),
// so that a misspelt value is exit 2 naming its key on every command, not a silent default later:
// experiment.method (config/learner_options.h), experiment.algorithm (config/baseline_options.h), and
// the readings and forms of config/setup.h (kernel.sigma_reading, kernel.action_encoding,
// api.formulation, sampling.behaviour), lspi.basis (config/baseline_options.h), and the choices of
// the option tables (config/option_fields.h): api.solver, online.solver, online.landmarks,
// svr.bias_coefficient, api.terminal, api.next_state_policy.
#pragma once

#include "config/config.h"

namespace apibrm {

// ConfigError naming the first key whose value is not one of its choices.
void check_choices(const Config& c);

}  // namespace apibrm
