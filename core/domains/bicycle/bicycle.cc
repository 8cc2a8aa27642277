#include "core/domains/bicycle/bicycle.h"

#include <cmath>
#include <numbers>

#include "core/domains/domain_spec.h"
#include "core/error.h"
#include <numbers>

namespace apibrm {

namespace {
constexpr double kC = 0.66, kDcm = 0.30, kH = 0.94, kL = 1.11, kMc = 15.0, kMd = 1.7, kMp = 60.0, kR = 0.34;
constexpr double kM = kMc + kMp;
const double kIbc = 13.0 / 3.0 * kMc * kH * kH + kMp * (kH + kDcm) * (kH + kDcm);
const double kIdc = kMd * kR * kR, kIdv = 1.5 * kMd * kR * kR, kIdl = 0.5 * kMd * kR * kR;
const double kThetaMax = 80.0 * std::numbers::pi / 180.0, kOmegaMax = std::numbers::pi / 15.0;
}  // namespace

namespace {
using O = Bicycle::Options;
const std::vector<NumberParameter<O>>& numbers() {
  static const std::vector<NumberParameter<O>> t = {
      {"noise", &O::noise, "m", "the rider's displacement noise U(−noise, noise), once per control step"},
      {"dt", &O::dt, "s", "the control step"},
      {"substep", &O::substep, "s", "the integrator's step"},
      {"gamma", &O::gamma, "", "the discount factor"},
      {"v", &O::v, "m/s", "the constant speed (10 km/h)"},
      {"g", &O::g, "m/s²", "gravity"},
      {"init_range", &O::init_range, "", "initial ω, ω̇, θ, θ̇ ~ U(−init_range, init_range); 0: at rest"},
      {"init_psi", &O::init_psi, "rad", "the initial heading ψ₀ when random_psi = 0"},
      {"goal_x", &O::goal_x, "m", "the goal's x (riding)"},
      {"goal_y", &O::goal_y, "m", "the goal's y (riding)"},
      {"goal_radius", &O::goal_radius, "m", "reaching the goal: the back wheel within this distance (terminal)"},
      {"goal_reward", &O::goal_reward, "", "the reward of reaching the goal"},
      {"c_r", &O::c_r, "", "the riding reward's scale c_r (δ(ψ_t) − δ(ψ_{t+1}))"},
  };
  return t;
}
}  // namespace

Bicycle::Options Bicycle::Options::from_params(const DomainParams& p, bool ride) {
  Options o;
  o.ride = ride;
  read_number_parameters(p, o, numbers());
  o.random_psi = param_flag(p, "random_psi", false);
  o.validate();
  return o;
}

void Bicycle::Options::validate() const {
  for (auto [name, val] : {std::pair{"dt", dt}, {"substep", substep}, {"v", v}, {"g", g}, {"goal_radius", goal_radius}})
    require(val > 0 && std::isfinite(val), std::string("domain.") + name, val, "> 0 and finite");
  require(noise >= 0 && std::isfinite(noise), "domain.noise", noise, ">= 0");
  require(init_range >= 0 && init_range < kOmegaMax, "domain.init_range", init_range, "in [0, pi/15)");
  require(substep <= dt, "domain.substep", substep, "<= domain.dt");
  require(gamma >= 0 && gamma < 1, "domain.gamma", gamma, "in [0, 1)");
  require(std::isfinite(init_psi), "domain.init_psi", init_psi, "finite");
}

Bicycle::Bicycle(Options o) : o_(o) { o_.validate(); }

std::vector<std::string> Bicycle::action_names() const {
  std::vector<std::string> n;
  for (Action a = 0; a < 9; ++a) {
    std::string name("T");
    name.append(std::to_string(static_cast<int>(torque(a)))).append("/d").append(std::to_string(a % 3 - 1));
    n.push_back(std::move(name));
  }
  return n;
}

double Bicycle::wrap(double angle) {
  const double two_pi = 2 * std::numbers::pi;
  double w = std::fmod(angle, two_pi);
  if (w <= -std::numbers::pi) w += two_pi;
  if (w > std::numbers::pi) w -= two_pi;
  return w;
}

double Bicycle::psi_goal(const State& s) const {
  return wrap(s(4) - std::atan2(o_.goal_y - s(6), o_.goal_x - s(5)));
}

bool Bicycle::fallen(const State& s) const { return std::abs(s(0)) > kOmegaMax; }

Vector Bicycle::features(const State& s) const { return s.head(5); }

State Bicycle::acting_state(const State& s) const {
  State a = s;
  if (o_.ride) a(4) = psi_goal(s);
  return a;
}

State Bicycle::initial_state(Rng& rng) const {
  State s = State::Zero(7);
  if (o_.init_range > 0) {
    std::uniform_real_distribution<double> u(-o_.init_range, o_.init_range);
    for (int i = 0; i < 4; ++i) s(i) = u(rng);
  }
  if (o_.random_psi) {
    std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
    s(4) = u(rng);
  } else {
    s(4) = wrap(o_.init_psi);
  }
  return s;
}

std::pair<double, double> Bicycle::accelerations(const State& s, double T, double dw) const {
  const double omega = s(0), omega_dot = s(1), theta = s(2), theta_dot = s(3);
  const double sigma_dot = o_.v / kR;
  const double phi = omega + std::atan(dw / kH);
  const double inv_rf = std::abs(std::sin(theta)) / kL, inv_rb = std::abs(std::tan(theta)) / kL;
  const double inv_rcm = theta != 0.0 ? 1.0 / std::sqrt((kL - kC) * (kL - kC) + 1.0 / (inv_rb * inv_rb)) : 0.0;
  const double sgn = (theta > 0) - (theta < 0);
  const double omega_acc = (kM * kH * o_.g * std::sin(phi) -
                            std::cos(phi) * (kIdc * sigma_dot * theta_dot +
                                             sgn * o_.v * o_.v * (kMd * kR * (inv_rf + inv_rb) + kM * kH * inv_rcm))) /
                           kIbc;
  const double theta_acc = (T - kIdv * sigma_dot * omega_dot) / kIdl;
  return {omega_acc, theta_acc};
}

bool Bicycle::is_terminal(const State& s) const {
  return fallen(s) || (o_.ride && std::hypot(o_.goal_x - s(5), o_.goal_y - s(6)) <= o_.goal_radius);
}

StepResult Bicycle::transition(const State& s, Action a, Rng& rng) const {
  check_step_input(s, a);
  if (is_terminal(s)) return absorbing(s);
  StepResult out;
  const double T = torque(a), dw = displacement(a) + uniform_noise(o_.noise, rng);
  State x = s;
  const long n = std::max(1L, std::lround(o_.dt / o_.substep));
  const double h = o_.dt / static_cast<double>(n);
  for (long k = 0; k < n; ++k) {
    const auto [omega_acc, theta_acc] = accelerations(x, T, dw);
    const double sgn = (x(2) > 0) - (x(2) < 0);
    const double psi_rate = sgn * o_.v * std::abs(std::tan(x(2))) / kL;
    const double xb_rate = o_.v * std::cos(x(4)), yb_rate = o_.v * std::sin(x(4));
    x(0) += h * x(1);
    x(1) += h * omega_acc;
    x(2) += h * x(3);
    x(3) += h * theta_acc;
    x(4) = wrap(x(4) + h * psi_rate);
    x(5) += h * xb_rate;
    x(6) += h * yb_rate;
    if (std::abs(x(2)) > kThetaMax) {  // handlebar stop: clip, and the handlebar stops turning
      x(2) = x(2) > 0 ? kThetaMax : -kThetaMax;
      x(3) = 0.0;
    }
  }
  out.next_state = x;
  if (fallen(x)) {
    out.terminal = true;
    out.reward = -1.0;
    return out;
  }
  if (o_.ride) {
    out.reward = o_.c_r * (std::abs(wrap(s(4))) - std::abs(wrap(x(4))));  // δ(ψ_t) − δ(ψ_{t+1})
    if (std::hypot(o_.goal_x - x(5), o_.goal_y - x(6)) <= o_.goal_radius) {
      out.terminal = true;
      out.goal = true;
      out.reward += o_.goal_reward;
    }
  }
  return out;
}


namespace {
DomainSpec bicycle_spec(bool ride) {
  constexpr double pi = std::numbers::pi;
  // §5.9: S₀ = {(0, 0, 0, 0, ψ₀)}, ψ₀ ∈ [−π, π] (8 headings, π/4 apart); trials of 50 s (5000 steps);
  // Figs. 5.23 / 5.25: the final policy from (0, 0, 0, 0, π/2) over 500 s.
  OutputDefaults d{{{0, 0, 0, 0, -pi, 0, 0}, {0, 0, 0, 0, 3 * pi / 4, 0, 0}, {1, 1, 1, 1, 8, 1, 1}}, 10, 5000,
                   {{-pi / 15, -2, 0, 0, 0, 0, 0}, {pi / 15, 2, 0, 0, 0, 0, 0}, {41, 41, 1, 1, 1, 1, 1}},
                   {0, 0, 0, 0, pi / 2, 0, 0}, 50000};
  std::vector<ParameterSpec> parameters = number_parameter_specs(numbers());
  parameters.push_back({"random_psi", "0", "", "1: ψ₀ ~ U(−π, π)"});
  return {ride ? "bicycle_ride" : "bicycle_balance",
          std::string("thesis §5.9, Table 5.3; Randløv & Alstrøm 1998, as used by Ernst, Geurts & Wehenkel 2005") +
              (ride ? "; riding to the goal (1000, 0)" : "; balancing"),
          parameters,
          [ride](const DomainParams& p) -> std::unique_ptr<Domain> { return std::make_unique<Bicycle>(Bicycle::Options::from_params(p, ride)); },
          d};
}
}  // namespace

DomainSpec bicycle_balance_spec() { return bicycle_spec(false); }
DomainSpec bicycle_ride_spec() { return bicycle_spec(true); }

}  // namespace apibrm
