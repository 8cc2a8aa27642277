#include "experiments/run_output.h"

#include "core/rl/result_columns.h"
#include "core/text.h"
#include "experiments/run_folder.h"
#include "experiments/run_results.h"
#include "experiments/run_tables.h"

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
  manifest[result_docs().config_hash.name] = config.hash();
  manifest[result_docs().seed.name] = seed;
  manifest["compiler"] = std::string(__VERSION__);
  manifest["results"] = results;
  manifest["timings"] = timings;
  manifest[timing_fields().peak_memory_kb.name] = peak_memory_kb();
  manifest["files"] = nlohmann::json::array();
  for (const auto& [name, content] : out.files) manifest["files"].push_back(name);
  out.files["manifest.json"] = manifest.dump(2) + "\n";
  out.results = results;
}

std::string q_values_csv(const Domain& domain, const Matrix& q_hat, const Matrix& q_pi_hat, const Matrix& q_star,
                         const DeterministicPolicy& pi_hat, const DeterministicPolicy& pi_star) {
  std::string out = q_values_table().header();
  for (Index s = 0; s < q_hat.rows(); ++s)
    for (Index a = 0; a < q_hat.cols(); ++a)
      out += q_values_table().row({domain.state_of_index(s)(0), a, q_hat(s, a), q_pi_hat(s, a), q_star(s, a),
                                   pi_hat[static_cast<size_t>(s)], pi_star[static_cast<size_t>(s)]});
  return out;
}

}  // namespace apibrm::experiments
