// What a run hands to the command line: its files (name → content), the summary a person reads,
// and the headline numbers; the manifest every run writes; q_values.csv of a finite domain.
#pragma once

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "core/mdp/domain.h"
#include "core/types.h"

namespace apibrm::experiments {

struct RunOutput {
  std::map<std::string, std::string> files;  // name → content (CSV tables, manifest.json)
  std::string summary;                       // the human-readable result summary
  nlohmann::json results;                    // headline numbers (also inside manifest.json)
};

// Adds manifest.json (resolved config, seed, version, compiler, results, timings, peak memory,
// file list) to out, and sets out.results.
void add_manifest(RunOutput& out, const Config& config, long seed, const nlohmann::json& results,
                  const nlohmann::json& timings);

// q_values.csv of a finite domain: Q̂, exact Q^π̂ of the learned greedy policy, Q*, both policies.
std::string q_values_csv(const Domain& domain, const Matrix& q_hat, const Matrix& q_pi_hat, const Matrix& q_star,
                         const DeterministicPolicy& pi_hat, const DeterministicPolicy& pi_star);

}  // namespace apibrm::experiments
