#include "core/domains/cart_pole/cart_pole.h"

#include <cmath>

#include "core/domains/domain_spec.h"
#include "core/error.h"
#include <numbers>

namespace apibrm {

namespace {
using O = CartPole::Options;
const std::vector<NumberParameter<O>>& numbers() {
  static const std::vector<NumberParameter<O>> t = {
      {"g", &O::g, "m/s²", "gravity"},
      {"pole_mass", &O::pole_mass, "kg", "the pole's mass m_p"},
      {"cart_mass", &O::cart_mass, "kg", "the cart's mass m_c"},
      {"length", &O::length, "m", "the pole's half-length l"},
      {"mu_c", &O::mu_c, "", "the cart's friction on the track"},
      {"mu_p", &O::mu_p, "", "the pole's friction on the cart"},
      {"force", &O::force, "N", "the force of actions 0 and 1 (−force, +force)"},
      {"noise", &O::noise, "N", "the uniform force noise U(−noise, noise)"},
      {"dt", &O::dt, "s", "the control step"},
      {"substep", &O::substep, "s", "the integrator's step"},
      {"gamma", &O::gamma, "", "the discount factor (the text; Table 5.2 says 0.9)"},
      {"max_theta_dot", &O::max_theta_dot, "rad/s", "θ̇ is saturated to [−max_theta_dot, max_theta_dot] (π)"},
      {"max_x_dot", &O::max_x_dot, "m/s", "ẋ is saturated to [−max_x_dot, max_x_dot]"},
      {"theta_max", &O::theta_max, "rad", "terminal (reward −1) when |θ| > theta_max (π/15)"},
      {"x_max", &O::x_max, "m", "terminal (reward −1) when |x| > x_max"},
      {"init_range", &O::init_range, "", "every initial component ~ U(−init_range, init_range)"},
  };
  return t;
}
}  // namespace

CartPole::Options CartPole::Options::from_params(const DomainParams& p) {
  Options o;
  read_number_parameters(p, o, numbers());
  o.integrator = parse_integrator(param_string(p, "integrator", "euler"));
  const char* keys[] = {"init_theta", "init_theta_dot", "init_x", "init_x_dot"};
  for (int i = 0; i < 4; ++i)
    if (p.count(keys[i])) o.fixed_initial = true;
  if (o.fixed_initial)
    for (int i = 0; i < 4; ++i) o.init(i) = param_number(p, keys[i], 0.0);
  o.validate();
  return o;
}

void CartPole::Options::validate() const {
  for (auto [name, v] : {std::pair{"g", g}, {"pole_mass", pole_mass}, {"cart_mass", cart_mass}, {"length", length},
                         {"dt", dt}, {"substep", substep}, {"max_theta_dot", max_theta_dot}, {"max_x_dot", max_x_dot},
                         {"theta_max", theta_max}, {"x_max", x_max}})
    require(v > 0 && std::isfinite(v), std::string("domain.") + name, v, "> 0 and finite");
  require(mu_c >= 0, "domain.mu_c", mu_c, ">= 0");
  require(mu_p >= 0, "domain.mu_p", mu_p, ">= 0");
  require(noise >= 0 && std::isfinite(noise), "domain.noise", noise, ">= 0");
  require(init_range >= 0, "domain.init_range", init_range, ">= 0");
  require(substep <= dt, "domain.substep", substep, "<= domain.dt");
  require(gamma >= 0 && gamma < 1, "domain.gamma", gamma, "in [0, 1)");
}

CartPole::CartPole(Options o) : o_(std::move(o)) { o_.validate(); }

std::pair<double, double> CartPole::accelerations(double theta, double theta_dot, double x_dot, double force) const {
  const double mp = o_.pole_mass, mt = o_.pole_mass + o_.cart_mass, l = o_.length;
  const double sgn = (x_dot > 0) - (x_dot < 0);
  const double s = std::sin(theta), c = std::cos(theta);
  const double tmp = (-force - mp * l * theta_dot * theta_dot * s + o_.mu_c * sgn) / mt;
  const double theta_acc = (o_.g * s + c * tmp - o_.mu_p * theta_dot / (mp * l)) / (l * (4.0 / 3.0 - mp * c * c / mt));
  const double x_acc = (force + mp * l * (theta_dot * theta_dot * s - theta_acc * c) - o_.mu_c * sgn) / mt;
  return {theta_acc, x_acc};
}

bool CartPole::is_terminal(const State& s) const { return std::abs(s(0)) > o_.theta_max || std::abs(s(2)) > o_.x_max; }

State CartPole::initial_state(Rng& rng) const {
  if (o_.fixed_initial) return o_.init;
  std::uniform_real_distribution<double> u(-o_.init_range, o_.init_range);
  State s(4);
  for (int i = 0; i < 4; ++i) s(i) = u(rng);
  return s;
}

StepResult CartPole::transition(const State& s, Action a, Rng& rng) const {
  check_step_input(s, a);
  if (is_terminal(s)) return absorbing(s);
  StepResult out;
  const double f = o_.force * (a == 1 ? 1.0 : -1.0) + uniform_noise(o_.noise, rng);
  OdeState x{s(0), s(1), s(2), s(3)};
  integrate(
      [&](const OdeState& y, OdeState& d) {
        const auto [ta, xa] = accelerations(y[0], y[1], y[3], f);
        d[0] = y[1];
        d[1] = ta;
        d[2] = y[3];
        d[3] = xa;
      },
      x, o_.dt, o_.substep, o_.integrator,
      [&](OdeState& y) {
        y[1] = std::clamp(y[1], -o_.max_theta_dot, o_.max_theta_dot);
        y[3] = std::clamp(y[3], -o_.max_x_dot, o_.max_x_dot);
      });
  out.next_state = Eigen::Map<const Vector>(x.data(), 4);
  out.terminal = is_terminal(out.next_state);
  out.reward = out.terminal ? -1.0 : 0.0;
  return out;
}


DomainSpec cart_pole_spec() {
  constexpr double pi = std::numbers::pi;
  // θ ∈ {−0.1, 0, 0.1} × x ∈ {−1, 0, 1}, at rest; balancing up to 60 s (3000 steps), §5.7 (DEVIATIONS E1).
  OutputDefaults d{{{-0.1, 0, -1, 0}, {0.1, 0, 1, 0}, {3, 1, 3, 1}}, 10, 3000,
                   {{-pi / 15, -pi, 0, 0}, {pi / 15, pi, 0, 0}, {41, 41, 1, 1}}, {0.05, 0, 0, 0}, 3000};
  std::vector<ParameterSpec> parameters = number_parameter_specs(numbers());
  parameters.push_back({"integrator", "euler", "", "euler, rk4 or adaptive (Boost.Odeint)"});
  parameters.push_back({"init_theta", "", "rad", "a fixed initial state: any of init_theta, init_theta_dot, init_x, init_x_dot (others 0)"});
  parameters.push_back({"init_theta_dot", "", "rad/s", "see init_theta"});
  parameters.push_back({"init_x", "", "m", "see init_theta"});
  parameters.push_back({"init_x_dot", "", "m/s", "see init_theta"});
  return {"cart_pole",
          "thesis §5.7, Table 5.2; Barto, Sutton & Anderson 1983 (the printed eq. 5.2 is garbled)",
          parameters,
          [](const DomainParams& p) -> std::unique_ptr<Domain> { return std::make_unique<CartPole>(CartPole::Options::from_params(p)); },
          d};
}

}  // namespace apibrm
