#include "core/domains/car_on_hill/car_on_hill.h"

#include <cmath>

#include "core/domains/domain_spec.h"
#include "core/error.h"

namespace apibrm {

namespace {
using O = CarOnHill::Options;
const std::vector<NumberParameter<O>>& numbers() {
  static const std::vector<NumberParameter<O>> t = {
      {"mass", &O::mass, "kg", "the car's mass m"},
      {"g", &O::g, "m/s²", "gravity"},
      {"force", &O::force, "N", "the force of actions 0 and 1 (−force, +force)"},
      {"noise", &O::noise, "N", "the uniform force noise U(−noise, noise) (0: deterministic, as Ernst)"},
      {"dt", &O::dt, "s", "the control step"},
      {"substep", &O::substep, "s", "the integrator's step"},
      {"gamma", &O::gamma, "", "the discount factor"},
      {"p_max", &O::p_max, "m", "the goal: p > p_max with |ṗ| ≤ v_max (reward +1); p < −p_max fails (reward −1)"},
      {"v_max", &O::v_max, "m/s", "|ṗ| > v_max fails (reward −1)"},
      {"init_p", &O::init_p, "m", "the initial position (the bottom of the valley)"},
      {"init_v", &O::init_v, "m/s", "the initial speed"},
      {"init_noise", &O::init_noise, "", "(init_p, init_v) + U(−init_noise, init_noise) per component (§5.8)"},
  };
  return t;
}
}  // namespace

CarOnHill::Options CarOnHill::Options::from_params(const DomainParams& p) {
  Options o;
  read_number_parameters(p, o, numbers());
  o.integrator = parse_integrator(param_string(p, "integrator", "euler"));
  o.random_initial = param_flag(p, "random_initial", false);
  o.validate();
  return o;
}

void CarOnHill::Options::validate() const {
  for (auto [name, v] : {std::pair{"mass", mass}, {"g", g}, {"dt", dt}, {"substep", substep}, {"p_max", p_max}, {"v_max", v_max}})
    require(v > 0 && std::isfinite(v), std::string("domain.") + name, v, "> 0 and finite");
  require(noise >= 0 && std::isfinite(noise), "domain.noise", noise, ">= 0");
  require(init_noise >= 0 && std::isfinite(init_noise), "domain.init_noise", init_noise, ">= 0");
  require(substep <= dt, "domain.substep", substep, "<= domain.dt");
  require(gamma >= 0 && gamma < 1, "domain.gamma", gamma, "in [0, 1)");
}

CarOnHill::CarOnHill(Options o) : o_(o) { o_.validate(); }

double CarOnHill::hill(double p) { return p < 0 ? p * p + p : p / std::sqrt(1 + 5 * p * p); }
double CarOnHill::hill_d1(double p) { return p < 0 ? 2 * p + 1 : 1.0 / std::pow(1 + 5 * p * p, 1.5); }
double CarOnHill::hill_d2(double p) { return p < 0 ? 2.0 : -15.0 * p / std::pow(1 + 5 * p * p, 2.5); }

double CarOnHill::acceleration(double p, double v, double u) const {
  const double h1 = hill_d1(p), h2 = hill_d2(p), den = 1 + h1 * h1;
  return u / (o_.mass * den) - o_.g * h1 / den - v * v * h1 * h2 / den;
}

bool CarOnHill::is_terminal(const State& s) const { return std::abs(s(0)) > o_.p_max || std::abs(s(1)) > o_.v_max; }

State CarOnHill::initial_state(Rng& rng) const {
  State s(2);
  if (o_.random_initial) {
    std::uniform_real_distribution<double> up(-o_.p_max, o_.p_max), uv(-o_.v_max, o_.v_max);
    s(0) = up(rng);
    s(1) = uv(rng);
  } else {
    s << o_.init_p, o_.init_v;
    if (o_.init_noise > 0) {
      std::uniform_real_distribution<double> u(-o_.init_noise, o_.init_noise);
      s(0) += u(rng);
      s(1) += u(rng);
    }
  }
  return s;
}

StepResult CarOnHill::transition(const State& s, Action a, Rng& rng) const {
  check_step_input(s, a);
  if (is_terminal(s)) return absorbing(s);
  StepResult out;
  const double u = o_.force * (a == 1 ? 1.0 : -1.0) + uniform_noise(o_.noise, rng);
  OdeState x{s(0), s(1)};
  integrate([&](const OdeState& y, OdeState& d) { d[0] = y[1]; d[1] = acceleration(y[0], y[1], u); }, x, o_.dt, o_.substep,
            o_.integrator, {});
  out.next_state = State(2);
  out.next_state << x[0], x[1];
  const bool fail = x[0] < -o_.p_max || std::abs(x[1]) > o_.v_max;
  const bool goal = x[0] > o_.p_max && std::abs(x[1]) <= o_.v_max;
  out.terminal = fail || goal;
  out.goal = goal;
  out.reward = fail ? -1.0 : (goal ? 1.0 : 0.0);
  return out;
}


DomainSpec car_on_hill_spec() {
  // Ernst et al. 2005: the 289 states (0.125 i, 0.375 j), i, j ∈ −8..8; deterministic (1 run).
  OutputDefaults d{{{-1, -3}, {1, 3}, {17, 17}}, 1, 300, {{-1, -3}, {1, 3}, {61, 61}}, {-0.5, 0.0}, 300};
  std::vector<ParameterSpec> parameters = number_parameter_specs(numbers());
  parameters.push_back({"integrator", "euler", "", "euler, rk4 or adaptive (Boost.Odeint)"});
  parameters.push_back({"random_initial", "0", "", "1: the initial state is uniform over [−1, 1] × [−3, 3]"});
  return {"car_on_hill",
          "thesis §5.8, eq. 5.3; Ernst, Geurts & Wehenkel 2005",
          parameters,
          [](const DomainParams& p) -> std::unique_ptr<Domain> { return std::make_unique<CarOnHill>(CarOnHill::Options::from_params(p)); },
          d};
}

}  // namespace apibrm
