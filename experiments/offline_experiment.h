// `apibrm run` for experiment.method = "offline": thesis Method-1 (§5.4) with Algorithm 1.
// Collects D_n with the random behaviour policy, runs offline API-BRMε for api.iterations policy
// iterations, and for finite domains compares Q̂ with the exact Q^π̂ and Q* of the TabularMdp.
// Everything is computed before anything is written; the files then appear atomically.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/config.h"

namespace apibrm::experiments {

struct RunOutput {
  std::map<std::string, std::string> files;  // name → content (CSV tables, manifest.json)
  std::string summary;                       // the human-readable result summary
  nlohmann::json results;                    // headline numbers (also inside manifest.json)
};

// Validates the config (ConfigError naming the key) and runs the experiment.
RunOutput run_offline_experiment(const Config& config);

}  // namespace apibrm::experiments
