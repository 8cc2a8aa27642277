#include "config/setup.h"

#include <sstream>

#include "core/domains/registry.h"
#include "core/error.h"
#include "core/names.h"

namespace apibrm {

namespace {
constexpr NameTable<KernelType, 2> kKernelTypes{{{KernelType::rbf, "rbf", "§5.4"}, {KernelType::periodic, "periodic", "the circle testbed"}}};
}  // namespace

KernelType parse_kernel_type(const std::string& s) { return parse_name(kKernelTypes, s, "kernel.type"); }

BaseKernel make_base_kernel(const Config& config, int state_dim, int dim, double law_variance) {
  if (parse_kernel_type(config.string("kernel.type")) == KernelType::periodic) {
    const long terms = config.integer("kernel.terms");
    require(terms >= 1 && terms <= 1000000, "kernel.terms", static_cast<double>(terms), "an integer in [1, 1e6]");
    return StateActionPeriodic(state_dim, dim, PeriodicKernel(config.number("kernel.b"), static_cast<int>(terms)), law_variance);
  }
  const std::vector<double>& weights = config.list("kernel.weights");
  const SigmaReading reading = parse_sigma_reading(config.string("kernel.sigma_reading"));
  const double sigma = config.number("kernel.sigma");
  require(sigma > 0.0 && std::isfinite(sigma), "kernel.sigma", sigma, "> 0 and finite");
  StateActionRbf rbf = weights.empty() ? StateActionRbf::isotropic(dim, reading == SigmaReading::weight ? sigma : 1.0 / sigma)
                                       : StateActionRbf(Eigen::Map<const Vector>(weights.data(), static_cast<Index>(weights.size())));
  if (rbf.dim() != dim)
    throw ConfigError("kernel.weights: has " + std::to_string(rbf.dim()) + " entries but z = (phi(s), psi(a)) has " +
                      std::to_string(dim) + " components");
  return rbf;
}

std::string describe_kernel(const Config& config) {
  std::ostringstream out;
  if (parse_kernel_type(config.string("kernel.type")) == KernelType::rbf) {
    out << "RBF, sigma " << config.number("kernel.sigma");
  } else {
    const PeriodicKernel k(config.number("kernel.b"), static_cast<int>(config.integer("kernel.terms")));
    out << "periodic, b " << k.b();
    if (k.closed_form()) out << " (closed form)";
    else out << " (" << k.terms() << " terms, error <= " << k.truncation_bound() << ", tabulated to " << k.interpolation_bound() << ")";
  }
  return out.str();
}

Setup make_setup(const Config& config) {
  Setup s;
  s.seed = config.integer("experiment.seed");
  require(s.seed >= 0, "experiment.seed", static_cast<double>(s.seed), ">= 0");
  s.domain = make_domain(config.string("domain.name"), config.domain_params());
  const double law_variance = next_state_law_variance(config, *s.domain);
  s.map = std::make_unique<StateActionMap>(*s.domain, parse_action_encoding(config.string("kernel.action_encoding")), law_variance > 0.0);
  s.kernel = std::make_unique<BaseKernel>(make_base_kernel(config, s.map->state_dim(), s.map->dim(), law_variance));
  return s;
}

double next_state_law_variance(const Config& config, const Domain& domain) {
  if (parse_next_state_term(config.string("sampling.next_state")) == NextStateTerm::sampled) return 0.0;
  const std::string key = "sampling.next_state = \"expectation\": ";
  if (parse_kernel_type(config.string("kernel.type")) != KernelType::periodic)
    throw ConfigError(key + "needs kernel.type = \"periodic\" (the kernel whose mean embedding of the step noise is known)");
  const auto law = domain.next_state_law(State::Zero(domain.state_dim()), 0);
  if (!law) throw ConfigError(key + "domain \"" + domain.name() + "\" has no closed-form next-state law (the circle has)");
  if (next_state_draws(config) != 1) throw ConfigError(key + "sampling.next_state_draws must be 1 (the expectation replaces the draws)");
  if (config.integer("api.iterations") != 1)
    throw ConfigError(key + "api.iterations must be 1 (from iteration 2 the next-state policy depends on the state)");
  return law->variance;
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

int next_state_draws(const Config& config) {
  const long m = config.integer("sampling.next_state_draws");
  require(m >= 1 && m <= 1000, "sampling.next_state_draws", static_cast<double>(m), "an integer in [1, 1000]");
  return static_cast<int>(m);
}

Formulation formulation_of(const Config& config, bool finite) {
  const std::optional<Formulation> form = parse_formulation_choice(config.string("api.formulation"));
  return form ? *form : finite || next_state_draws(config) > 1 ? Formulation::merged_sa : Formulation::per_transition;
}

}  // namespace apibrm
