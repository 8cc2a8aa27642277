#include "theory_checks/reference_controllers.h"

#include <map>
#include <numbers>
#include <sstream>

#include "core/names.h"
#include "core/domains/params.h"
#include "core/domains/registry.h"
#include "core/error.h"
#include "theory_checks/grid_value_iteration.h"
#include "theory_checks/lqr.h"

namespace apibrm::theory {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRideClip = 0.2;  // rad: the riding bicycle's heading error enters the lookahead clipped

// grid_vi: the raw state box (beyond it every next state is terminal or clamped) and its nodes.
struct GridDefaults {
  std::vector<double> lo, hi;
  std::vector<int> nodes;
};
// lqr: the regulated variables, their cost scales (Q = diag(1/scale²)) at the zero state.
struct LqrDefaults {
  std::vector<int> vars;
  std::vector<double> scales;
  std::vector<double> clip = {};  // per variable, 0: none
};
struct DomainDefaults {
  ReferenceKind kind;
  bool noisy;  // the domain's default noise is > 0
  GridDefaults grid;
  LqrDefaults lqr;
};

const std::map<std::string, DomainDefaults>& defaults() {
  static const std::map<std::string, DomainDefaults> t = {
      {"inverted_pendulum", {ReferenceKind::grid_vi, true, {{-kPi / 2, -6}, {kPi / 2, 6}, {121, 121}}, {{0, 1}, {kPi / 2, 3}}}},
      {"car_on_hill", {ReferenceKind::grid_vi, false, {{-1, -3}, {1, 3}, {201, 201}}, {{}, {}}}},
      {"cart_pole", {ReferenceKind::lqr, true, {{}, {}, {}}, {{0, 1, 2, 3}, {kPi / 15, kPi, 2.4, 1}}}},
      {"bicycle_balance", {ReferenceKind::lqr, true, {{}, {}, {}}, {{0, 1, 2, 3}, {kPi / 15, 1, 80 * kPi / 180, 2}}}},
      {"bicycle_ride", {ReferenceKind::lqr, true, {{}, {}, {}}, {{0, 1, 2, 3, 4}, {kPi / 15, 1, 80 * kPi / 180, 2, kPi}, {0, 0, 0, 0, kRideClip}}}},
  };
  return t;
}

std::string join(const std::vector<double>& v) {
  std::ostringstream o;
  for (size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  return o.str();
}

ReferenceController grid_reference(const Domain& domain, const GridDefaults& d, const ReferenceSettings& s, bool noisy, Rng& rng) {
  if (d.lo.empty()) throw ConfigError("--controller grid_vi: no grid is defined for " + domain.name() + " (use lqr)");
  GridSpec g{Eigen::Map<const Vector>(d.lo.data(), static_cast<Index>(d.lo.size())),
             Eigen::Map<const Vector>(d.hi.data(), static_cast<Index>(d.hi.size())), s.nodes.empty() ? d.nodes : s.nodes};
  if (g.nodes.size() != d.lo.size())
    throw ConfigError("--nodes: " + domain.name() + " needs " + std::to_string(d.lo.size()) + " counts, one per state variable");
  const int draws = s.draws > 0 ? s.draws : noisy ? 20 : 1;
  const GridValueIterationResult r = grid_value_iteration(domain, g, draws, rng);
  std::ostringstream desc;
  desc << "grid value iteration on";
  for (size_t i = 0; i < d.lo.size(); ++i)
    desc << (i ? " x " : " ") << domain.state_names()[i] << " in [" << d.lo[i] << ", " << d.hi[i] << "] (" << g.nodes[i] << " nodes)";
  desc << ", " << draws << " next-state draws per node and action";
  return {r.q, "grid_vi", desc.str(), r.iterations, r.last_change};
}

ReferenceController lqr_reference(const Config& config, const Domain& domain, const LqrDefaults& d, const ReferenceSettings& s) {
  if (d.vars.empty()) throw ConfigError("--controller lqr: no equilibrium is defined for " + domain.name() + " (use grid_vi)");
  require_option(s.lqr_r > 0, "lqr_r", s.lqr_r, "> 0");
  DomainParams params = config.domain_params();
  params["noise"] = 0.0;  // the model: the domain without its noise
  std::shared_ptr<const Domain> model = make_domain(config.string("domain.name"), params);
  const State x0 = State::Zero(domain.state_dim());
  Linearisation lin = linearise(*model, x0, d.vars);
  for (size_t i = 0; i < d.clip.size(); ++i)
    if (d.clip[i] > 0) lin.clip(static_cast<Index>(i)) = d.clip[i];
  Vector q(static_cast<Index>(d.scales.size()));
  for (size_t i = 0; i < d.scales.size(); ++i) q(static_cast<Index>(i)) = 1.0 / (d.scales[i] * d.scales[i]);
  const Matrix R = s.lqr_r * Matrix::Identity(domain.num_actions(), domain.num_actions());
  const RiccatiResult ric = discounted_riccati(lin.A, lin.B, q.asDiagonal(), R, 1.0);  // the infinite-horizon regulator
  std::ostringstream desc;
  desc << "LQR at the zero state on variables";
  for (int v : d.vars) desc << " " << domain.state_names()[static_cast<size_t>(v)];
  desc << ", cost scales [" << join(d.scales) << "]";
  if (!d.clip.empty()) desc << ", lookahead clips [" << join(d.clip) << "] (0: none)";
  desc << ", R = " << s.lqr_r << " I, one-step lookahead on the noise-free model";
  return {std::make_shared<LqrLookahead>(model, std::move(lin), ric.P), "lqr", desc.str(), ric.iterations, ric.last_change};
}

}  // namespace

namespace {
constexpr NameTable<ReferenceKind, 3> kReferenceKinds{{{ReferenceKind::automatic, "auto"}, {ReferenceKind::grid_vi, "grid_vi"}, {ReferenceKind::lqr, "lqr"}}};
}  // namespace

ReferenceKind parse_reference_kind(const std::string& name) { return parse_name(kReferenceKinds, name, "--controller"); }

ReferenceController make_reference(const Config& config, const ReferenceSettings& settings, Rng& rng) {
  const std::string name = config.string("domain.name");
  const auto it = defaults().find(name);
  if (it == defaults().end()) throw ConfigError("domain.name = \"" + name + "\": no reference controller (continuous Chapter 5 domains only)");
  const std::unique_ptr<Domain> domain = make_domain(name, config.domain_params());
  const ReferenceKind kind = settings.kind == ReferenceKind::automatic ? it->second.kind : settings.kind;
  const bool noisy = param_number(config.domain_params(), "noise", it->second.noisy ? 1.0 : 0.0) > 0;
  if (kind == ReferenceKind::grid_vi) return grid_reference(*domain, it->second.grid, settings, noisy, rng);
  return lqr_reference(config, *domain, it->second.lqr, settings);
}

}  // namespace apibrm::theory
