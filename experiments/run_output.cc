#include "experiments/run_output.h"

#include "core/text.h"
#include "experiments/run_folder.h"

#ifndef APIBRM_VERSION
#define APIBRM_VERSION "unknown"
#endif

namespace apibrm::experiments {

void add_manifest(RunOutput& out, const Config& config, long seed, const nlohmann::json& results,
                  const nlohmann::json& timings) {
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "run";
  manifest["config"] = config.to_json();
  manifest["config_hash"] = config.hash();
  manifest["seed"] = seed;
  manifest["compiler"] = std::string(__VERSION__);
  manifest["results"] = results;
  manifest["timings"] = timings;
  manifest["peak_memory_kb"] = peak_memory_kb();
  manifest["files"] = nlohmann::json::array();
  for (const auto& [name, content] : out.files) manifest["files"].push_back(name);
  out.files["manifest.json"] = manifest.dump(2) + "\n";
  out.results = results;
}

std::string q_values_csv(const Domain& domain, const Matrix& q_hat, const Matrix& q_pi_hat, const Matrix& q_star,
                         const DeterministicPolicy& pi_hat, const DeterministicPolicy& pi_star) {
  std::string out = "state,action,q_learned,q_exact_learned_policy,q_exact_optimal,greedy_learned,greedy_optimal\n";
  for (Index s = 0; s < q_hat.rows(); ++s)
    for (Index a = 0; a < q_hat.cols(); ++a)
      out += fmt(domain.state_of_index(s)(0)) + "," + std::to_string(a) + "," + fmt(q_hat(s, a)) + "," + fmt(q_pi_hat(s, a)) +
             "," + fmt(q_star(s, a)) + "," + std::to_string(pi_hat[static_cast<size_t>(s)]) + "," +
             std::to_string(pi_star[static_cast<size_t>(s)]) + "\n";
  return out;
}

}  // namespace apibrm::experiments
