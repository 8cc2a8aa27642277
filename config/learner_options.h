// The learners' option structs read from a config: Algorithm 1 (offline, api.* and svr.*) and
// Algorithm 3 (online / growth, online.* and svr.*). ConfigError names the key of a bad value.
#pragma once

#include "config/config.h"
#include "core/rl/api_brm.h"
#include "core/rl/online_api_brm.h"

namespace apibrm {

// experiment.method: "offline" (Method-1), "online" (Method-2) or "growth" (Method-3); ConfigError otherwise.
const std::string& experiment_method(const Config& c);
ApiBrmOptions api_options(const Config& c, bool finite);
OnlineOptions online_options(const Config& c, bool finite);

}  // namespace apibrm
