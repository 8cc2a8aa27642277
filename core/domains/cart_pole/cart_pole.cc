#include "core/domains/cart_pole/cart_pole.h"

#include <cmath>

#include "core/domains/domain_spec.h"
#include "core/error.h"
#include <numbers>

namespace apibrm {

CartPole::Options CartPole::Options::from_params(const DomainParams& p) {
  Options o;
  read_numbers(p, {{"g", &o.g}, {"pole_mass", &o.pole_mass}, {"cart_mass", &o.cart_mass}, {"length", &o.length},
                   {"mu_c", &o.mu_c}, {"mu_p", &o.mu_p}, {"force", &o.force}, {"noise", &o.noise}, {"dt", &o.dt},
                   {"substep", &o.substep}});
  o.integrator = parse_integrator(param_string(p, "integrator", "euler"));
  read_numbers(p, {{"gamma", &o.gamma}, {"max_theta_dot", &o.max_theta_dot}, {"max_x_dot", &o.max_x_dot},
                   {"theta_max", &o.theta_max}, {"x_max", &o.x_max}, {"init_range", &o.init_range}});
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

StepResult CartPole::step(const State& s, Action a, Rng& rng) const {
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
  return {"cart_pole",
          "thesis §5.7, Table 5.2; Barto, Sutton & Anderson 1983 (the printed eq. 5.2 is garbled)",
          {{"g", "9.8", "m/s²", "gravity"},
           {"pole_mass", "0.1", "kg", "the pole's mass m_p"},
           {"cart_mass", "1", "kg", "the cart's mass m_c"},
           {"length", "0.5", "m", "the pole's half-length l"},
           {"mu_c", "0", "", "the cart's friction on the track"},
           {"mu_p", "0", "", "the pole's friction on the cart"},
           {"force", "10", "N", "the force of actions 0 and 1 (−force, +force)"},
           {"noise", "1", "N", "the uniform force noise U(−noise, noise)"},
           {"dt", "0.02", "s", "the control step"},
           {"substep", "0.001", "s", "the integrator's step"},
           {"integrator", "euler", "", "euler or rk4"},
           {"gamma", "0.95", "", "the discount factor (the text; Table 5.2 says 0.9)"},
           {"max_theta_dot", "3.1416", "rad/s", "θ̇ is saturated to [−max_theta_dot, max_theta_dot] (π)"},
           {"max_x_dot", "1", "m/s", "ẋ is saturated to [−max_x_dot, max_x_dot]"},
           {"theta_max", "0.20944", "rad", "terminal (reward −1) when |θ| > theta_max (π/15)"},
           {"x_max", "2.4", "m", "terminal (reward −1) when |x| > x_max"},
           {"init_range", "0.05", "", "every initial component ~ U(−init_range, init_range)"},
           {"init_theta", "", "rad", "a fixed initial state: any of init_theta, init_theta_dot, init_x, init_x_dot (others 0)"},
           {"init_theta_dot", "", "rad/s", "see init_theta"},
           {"init_x", "", "m", "see init_theta"},
           {"init_x_dot", "", "m/s", "see init_theta"}},
          [](const DomainParams& p) -> std::unique_ptr<Domain> { return std::make_unique<CartPole>(CartPole::Options::from_params(p)); },
          d};
}

}  // namespace apibrm
