// model.json: a run's final Q̂ with everything needed to use it again — the expansion's points z_u,
// weights α_u and bias b (Q̂(s, a) = Σ_u α_u κ(z, z_u) + b), the kernel weights and action encoding,
// the domain and its parameters (in the resolved config), the config hash, the run's seed and the
// point of its last evaluation (so that `apibrm evaluate` re-draws the same episode streams).
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "config/setup.h"
#include "core/rl/baselines/linear_basis.h"
#include "core/rl/q_function.h"

namespace apibrm::experiments {

constexpr int kModelFormatVersion = 1;

std::string model_json(const Config& config, const KernelQFunction& q, long seed, long evaluation_point);
// linear_model.json of LSPI, LSBRM and Q-learning: the architecture (polynomial degrees, RBF centres
// and widths) and the weights, enough to rebuild Q = φᵀw (docs/REFERENCE.md, "Output files");
// read back by read_saved_q (saved_q.h), which rebuilds the basis from the config.
std::string linear_model_json(const Config& config, const std::string& algorithm, const LinearQFunction& q, long seed,
                              long evaluation_point);

struct SavedModel {
  Config config;
  Setup setup;  // the domain, map and kernel of the config (the Q̂ refers to them)
  std::shared_ptr<const KernelQFunction> q;
  long seed = 0;
  long evaluation_point = 0;
};

// InputError naming the file and the reason: not a model, another format version, points of the
// wrong dimension, kernel weights that are not the config's, a config hash that does not match.
SavedModel read_model(const std::string& path);

}  // namespace apibrm::experiments
