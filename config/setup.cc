#include "config/setup.h"

#include "core/names.h"
#include "core/domains/registry.h"
#include "core/error.h"

namespace apibrm {

Setup make_setup(const Config& config) {
  Setup s;
  s.seed = config.integer("experiment.seed");
  require(s.seed >= 0, "experiment.seed", static_cast<double>(s.seed), ">= 0");
  s.domain = make_domain(config.string("domain.name"), config.domain_params());
  s.map = std::make_unique<StateActionMap>(*s.domain, parse_action_encoding(config.string("kernel.action_encoding")));
  const std::vector<double>& weights = config.list("kernel.weights");
  const SigmaReading reading = parse_sigma_reading(config.string("kernel.sigma_reading"));
  const double sigma = config.number("kernel.sigma");
  require(sigma > 0.0 && std::isfinite(sigma), "kernel.sigma", sigma, "> 0 and finite");
  s.kernel = std::make_unique<StateActionRbf>(
      weights.empty() ? StateActionRbf::isotropic(s.map->dim(), reading == SigmaReading::weight ? sigma : 1.0 / sigma)
                      : StateActionRbf(Eigen::Map<const Vector>(weights.data(), static_cast<Index>(weights.size()))));
  if (s.kernel->dim() != s.map->dim())
    throw ConfigError("kernel.weights: has " + std::to_string(s.kernel->dim()) + " entries but z = (phi(s), psi(a)) has " +
                      std::to_string(s.map->dim()) + " components");
  return s;
}

namespace {
constexpr NameTable<SigmaReading, 2> kSigmaReadings{{{SigmaReading::weight, "weight", "w_i = sigma, line 7914"}, {SigmaReading::bandwidth, "bandwidth", "w_i = 1/sigma"}}};
constexpr NameTable<Behaviour, 1> kBehaviours{{{Behaviour::uniform, "uniform"}}};
}  // namespace

SigmaReading parse_sigma_reading(const std::string& s) { return parse_name(kSigmaReadings, s, "kernel.sigma_reading"); }

Behaviour parse_behaviour(const std::string& s) { return parse_name(kBehaviours, s, "sampling.behaviour"); }

std::optional<Formulation> parse_formulation_choice(const std::string& s) {
  if (s == "auto") return std::nullopt;
  try {
    return parse_formulation(s);
  } catch (const ConfigError&) {
    throw ConfigError("api.formulation = \"" + s + "\": must be \"auto\", \"merged_sa\" or \"per_transition\"");
  }
}

Formulation formulation_of(const Config& config, bool finite) {
  const std::optional<Formulation> form = parse_formulation_choice(config.string("api.formulation"));
  return form ? *form : finite ? Formulation::merged_sa : Formulation::per_transition;
}

}  // namespace apibrm
