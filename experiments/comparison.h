// `apibrm compare`: several learners on one config, on the same data and scored the same way
// (docs/REFERENCE.md, "Baselines"). The seeds run side by side on threads() threads (parallel.h),
// every run inside one seed on one thread; the outputs do not depend on the thread count.
//   - For each seed, every offline learner (lspi, lsbrm, fqi_extra_trees, and api_brm when the
//     config is offline) learns from the same data: Method-1's episodes of that seed, or the
//     config's sampling.transitions. The comparison checks that every offline run wrote the same
//     transitions.csv and keeps one copy per seed (data/seed-S.transitions.csv).
//   - On an online config lspi runs online LSPI; q_learning always runs online; lsbrm and
//     fqi_extra_trees run offline on the config's sampling.* data; api_brm runs the config's
//     method with the seed.
//   - Every run's files are kept under runs/ALGORITHM-seedS/; comparison.csv has one row per run;
//     summary.md the means with 95 % intervals per algorithm (Student t; Clopper-Pearson for the
//     finite domains' "optimal policy found").
// Everything is computed before anything is written (the caller commits one RunFolder).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "config/baseline_options.h"
#include "config/config.h"
#include "core/table.h"
#include "experiments/run_output.h"

namespace apibrm::experiments {

struct ComparisonRequest {
  Config config;                        // the shared config (experiment.algorithm is set per run)
  std::vector<Algorithm> algorithms;  // in the order of the tables
  std::vector<long> seeds;
};

// "api_brm,lspi" → the algorithms, each parsed once; ConfigError naming --algorithms for an unknown
// one, one named twice, or none.
std::vector<Algorithm> parse_algorithms(const std::string& text);
// "1-10", "3", "1,4,7-9" → seeds; ConfigError naming --seeds otherwise.
std::vector<long> parse_seeds(const std::string& text);

// One run of a comparison: comparison.csv's row.
struct ComparisonRow {
  Algorithm algorithm;
  std::string method;
  long seed = 0;
  nlohmann::json results;  // the run's manifest results (run_results.h)
  double learning_s = 0;
};
const Table<ComparisonRow>& comparison_table();

// progress(line) is called once per finished run (from one thread at a time).
RunOutput run_comparison(const ComparisonRequest& request, const std::function<void(const std::string&)>& progress);

}  // namespace apibrm::experiments
