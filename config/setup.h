// What a run is built from: the validated domain, state-action map z = (φ(s), ψ(a)) and base
// kernel of a config (docs/ARCHITECTURE.md, "Data flow of a run").
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "config/config.h"
#include "core/kernels/base_kernel.h"
#include "core/mdp/domain.h"
#include "core/rl/bellman_samples.h"

namespace apibrm {

struct Setup {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<StateActionMap> map;
  std::unique_ptr<BaseKernel> kernel;
  long seed = 0;
};

// Validates domain.*, kernel.* and experiment.seed; ConfigError names the key.
Setup make_setup(const Config& config);

// kernel.type: the base kernel (core/kernels/base_kernel.h); ConfigError naming the key otherwise.
enum class KernelType { rbf, periodic };
KernelType parse_kernel_type(const std::string& s);
// The base kernel of kernel.* on z of dim components, the first state_dim of them φ(s);
// ConfigError naming the key (kernel.sigma, kernel.weights, kernel.b, kernel.terms).
// law_variance > 0: the periodic kernel with law points of that variance (sampling.next_state).
BaseKernel make_base_kernel(const Config& config, int state_dim, int dim, double law_variance = 0.0);

// sampling.next_state = "expectation": the variance of the domain's next-state law (the map and the
// kernel get law points), after its checks (kernel.type = "periodic", a domain with
// next_state_law, sampling.next_state_draws = 1, api.iterations = 1: ConfigError naming the key);
// 0 for "sampled".
double next_state_law_variance(const Config& config, const Domain& domain);

// One line for a run's summary: "RBF, sigma 1" or "periodic, b 2 (closed form)".
std::string describe_kernel(const Config& config);

// kernel.sigma_reading (docs/DEVIATIONS.md): "weight" w_i = σ (thesis line 7914) or "bandwidth" w_i = 1/σ.
enum class SigmaReading { weight, bandwidth };
SigmaReading parse_sigma_reading(const std::string& s);  // ConfigError naming kernel.sigma_reading

// sampling.behaviour: the offline data's behaviour policy (only "uniform", §5.5).
enum class Behaviour { uniform };
Behaviour parse_behaviour(const std::string& s);  // ConfigError naming sampling.behaviour

// api.formulation: "auto" (std::nullopt) or a Formulation; ConfigError naming the key otherwise.
std::optional<Formulation> parse_formulation_choice(const std::string& s);
// sampling.next_state_draws, validated (ConfigError naming it outside [1, 1000]).
int next_state_draws(const Config& config);

// api.formulation with "auto" resolved: merged_sa (§3.11) on finite domains and with
// sampling.next_state_draws > 1 (so that the draws of one (s, a) are averaged), per_transition otherwise.
Formulation formulation_of(const Config& config, bool finite);

}  // namespace apibrm
