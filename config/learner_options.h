// The learners' option structs read from a config: Algorithm 1 (offline, api.* and svr.*) and
// Algorithm 3 (online / growth, online.* and svr.*). ConfigError names the key of a bad value.
#pragma once

#include "config/config.h"
#include "core/rl/api_brm.h"
#include "core/rl/online_api_brm.h"

namespace apibrm {

// experiment.method, the data regime of §5.4: "offline" (Method-1), "online" (Method-2) or
// "growth" (Method-3). Parsed here once; every layer switches on the enum.
enum class Method { offline, online, growth };
Method parse_method(const std::string& name);  // ConfigError naming experiment.method otherwise
std::string to_string(Method m);
Method experiment_method(const Config& c);
ApiBrmOptions api_options(const Config& c, bool finite);
OnlineOptions online_options(const Config& c, bool finite);

}  // namespace apibrm
