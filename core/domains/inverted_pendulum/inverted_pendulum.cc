#include "core/domains/inverted_pendulum/inverted_pendulum.h"

#include <cmath>
#include <cstdio>

#include "core/domains/domain_spec.h"
#include "core/error.h"
#include <numbers>

namespace apibrm {

namespace {
using O = InvertedPendulum::Options;
const std::vector<NumberParameter<O>>& numbers() {
  static const std::vector<NumberParameter<O>> t = {
      {"g", &O::g, "m/s²", "gravity"},
      {"pole_mass", &O::pole_mass, "kg", "the pole's mass m"},
      {"cart_mass", &O::cart_mass, "kg", "the cart's mass M"},
      {"length", &O::length, "m", "the pole's length l"},
      {"force", &O::force, "N", "the force of actions 0 and 2 (−force, +force; action 1 is 0 N)"},
      {"noise", &O::noise, "N", "the uniform force noise U(−noise, noise)"},
      {"dt", &O::dt, "s", "the control step"},
      {"substep", &O::substep, "s", "the integrator's step"},
      {"gamma", &O::gamma, "", "the discount factor"},
      {"max_speed", &O::max_speed, "rad/s", "θ̇ is saturated to [−max_speed, max_speed] (4π)"},
      {"theta_max", &O::theta_max, "rad", "terminal (reward −1) when |θ| > theta_max (π/2)"},
      {"init_range", &O::init_range, "rad, rad/s", "initial θ, θ̇ ~ U(−init_range, init_range)"},
  };
  return t;
}
}  // namespace

InvertedPendulum::Options InvertedPendulum::Options::from_params(const DomainParams& p) {
  Options o;
  read_number_parameters(p, o, numbers());
  o.integrator = parse_integrator(param_string(p, "integrator", "euler"));
  if (p.count("init_theta") || p.count("init_theta_dot")) {
    o.fixed_initial = true;
    o.init_theta = param_number(p, "init_theta", 0.0);
    o.init_theta_dot = param_number(p, "init_theta_dot", 0.0);
  }
  o.validate();
  return o;
}

void InvertedPendulum::Options::validate() const {
  for (auto [name, v] : {std::pair{"g", g}, {"pole_mass", pole_mass}, {"cart_mass", cart_mass}, {"length", length},
                         {"dt", dt}, {"substep", substep}, {"max_speed", max_speed}, {"theta_max", theta_max}})
    require(v > 0 && std::isfinite(v), std::string("domain.") + name, v, "> 0 and finite");
  require(noise >= 0 && std::isfinite(noise), "domain.noise", noise, ">= 0");
  require(init_range >= 0, "domain.init_range", init_range, ">= 0");
  require(substep <= dt, "domain.substep", substep, "<= domain.dt");
  require(gamma >= 0 && gamma < 1, "domain.gamma", gamma, "in [0, 1)");
}

InvertedPendulum::InvertedPendulum(Options o) : o_(o) { o_.validate(); }

std::vector<std::string> InvertedPendulum::action_names() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%gN", o_.force);
  return {std::string("-") + buf, "0N", std::string("+") + buf};
}

double InvertedPendulum::angular_acceleration(double theta, double theta_dot, double u) const {
  const double alpha = 1.0 / (o_.pole_mass + o_.cart_mass), m = o_.pole_mass, l = o_.length;
  const double num = o_.g * std::sin(theta) - alpha * m * l * theta_dot * theta_dot * std::sin(2 * theta) / 2 -
                     alpha * std::cos(theta) * u;
  const double den = 4.0 * l / 3.0 - alpha * m * l * std::cos(theta) * std::cos(theta);
  return num / den;
}

State InvertedPendulum::initial_state(Rng& rng) const {
  State s(2);
  if (o_.fixed_initial) {
    s << o_.init_theta, o_.init_theta_dot;
  } else {
    std::uniform_real_distribution<double> u(-o_.init_range, o_.init_range);
    s(0) = u(rng);
    s(1) = u(rng);
  }
  return s;
}

StepResult InvertedPendulum::transition(const State& s, Action a, Rng& rng) const {
  check_step_input(s, a);
  if (is_terminal(s)) return absorbing(s);
  StepResult out;
  const double u = o_.force * (a - 1) + uniform_noise(o_.noise, rng);
  OdeState x{s(0), s(1)};
  integrate([&](const OdeState& y, OdeState& d) { d[0] = y[1]; d[1] = angular_acceleration(y[0], y[1], u); }, x, o_.dt,
            o_.substep, o_.integrator, [&](OdeState& y) { y[1] = std::clamp(y[1], -o_.max_speed, o_.max_speed); });
  out.next_state = State(2);
  out.next_state << x[0], x[1];
  out.terminal = std::abs(x[0]) > o_.theta_max;
  out.reward = out.terminal ? -1.0 : 0.0;
  return out;
}


DomainSpec inverted_pendulum_spec() {
  constexpr double pi = std::numbers::pi;
  // 5 × 5 initial states around upright; the score balances up to 300 s (3000 steps), §5.6 (DEVIATIONS E1).
  OutputDefaults d{{{-0.5, -0.5}, {0.5, 0.5}, {5, 5}}, 10, 3000, {{-pi / 2, -6.0}, {pi / 2, 6.0}, {41, 41}}, {0.2, 0.0}, 3000};
  std::vector<ParameterSpec> parameters = number_parameter_specs(numbers());
  parameters.push_back({"integrator", "euler", "", "euler, rk4 or adaptive (Boost.Odeint)"});
  parameters.push_back({"init_theta", "", "rad", "a fixed initial θ (with init_theta_dot; unset: random)"});
  parameters.push_back({"init_theta_dot", "", "rad/s", "a fixed initial θ̇ (with init_theta; unset: random)"});
  return {"inverted_pendulum",
          "thesis §5.6, eq. 5.1, Table 5.1; Lagoudakis & Parr 2003; Wang et al. 1996",
          parameters,
          [](const DomainParams& p) -> std::unique_ptr<Domain> {
            return std::make_unique<InvertedPendulum>(InvertedPendulum::Options::from_params(p));
          },
          d};
}

}  // namespace apibrm
