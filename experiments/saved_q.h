// Any saved Q that a run wrote, read back for `apibrm evaluate`, `apibrm simulate --model` and
// `apibrm check concentrability --model` (docs/REFERENCE.md, "Output files"):
//   model.json         API-BRMε's kernel expansion (model_file.h);
//   linear_model.json  LSPI, LSBRM, online LSPI and Q-learning: the basis is rebuilt from the
//                      file's config (linear_basis, config/baseline_options.h) and must describe
//                      itself as the file records it, with as many weights;
//   fqi_model.json     fitted Q iteration: the ensemble is re-grown from the transitions.csv in the
//                      same folder with the file's config and seed (the trees are deterministic given
//                      both, and a car run's ~10⁶ nodes would make a file of tens of MB), and must
//                      have the recorded number of nodes.
// InputError names the file and the reason (an unknown format, an edited config, a basis or an
// ensemble that is not the recorded one, no transitions.csv beside an fqi_model.json).
#pragma once

#include <memory>
#include <string>

#include "config/config.h"
#include "config/setup.h"
#include "core/rl/q_function.h"

namespace apibrm::experiments {

struct SavedQ {
  Config config;
  Setup setup;  // the domain of the config (and its kernel, unused by a baseline's Q)
  std::shared_ptr<const QFunction> q;
  std::string algorithm;  // experiment.algorithm of the run
  long seed = 0;
  long evaluation_point = 0;  // of the run's last evaluation (evaluate re-draws the same streams)
};

SavedQ read_saved_q(const std::string& path);

}  // namespace apibrm::experiments
