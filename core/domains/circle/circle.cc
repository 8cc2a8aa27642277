#include "core/domains/circle/circle.h"

#include <cmath>
#include <numbers>
#include <random>

#include "core/domains/domain_spec.h"
#include "core/error.h"
#include "core/trig_series.h"

namespace apibrm {

namespace {
using O = Circle::Options;
const std::vector<NumberParameter<O>>& numbers() {
  static const std::vector<NumberParameter<O>> t = {
      {"drift", &O::drift, "", "the drifts d_a spread evenly over [−drift, drift]"},
      {"noise", &O::noise, "", "the standard deviation of the wrapped Gaussian step noise ξ (> 0)"},
      {"reward_decay", &O::reward_decay, "", "q: the reward's Fourier coefficients decay as j^−q (> 1/2)"},
      {"reward_seed", &O::reward_seed, "", "the stream of the coefficients' signs u, v = ±1"},
      {"gamma", &O::gamma, "", "the discount factor"},
      {"init_concentration", &O::init_concentration, "", "κ of the von Mises initial law (0: uniform on [0, 1))"},
      {"init_mean", &O::init_mean, "", "the von Mises initial law's mean, in [0, 1)"},
  };
  return t;
}

double wrap01(double x) {
  const double y = x - std::floor(x);
  return y >= 1.0 ? 0.0 : y;  // floor's rounding can give 1 for x just below an integer
}
}  // namespace

Circle::Options Circle::Options::from_params(const DomainParams& p) {
  Options o;
  read_number_parameters(p, o, numbers());
  const double actions = param_number(p, "actions", o.actions), terms = param_number(p, "reward_terms", o.reward_terms);
  require(actions == std::floor(actions) && actions >= 1 && actions <= 64, "domain.actions", actions, "an integer in [1, 64]");
  require(terms == std::floor(terms) && terms >= 1 && terms <= 1e6, "domain.reward_terms", terms, "an integer in [1, 1e6]");
  o.actions = static_cast<int>(actions);
  o.reward_terms = static_cast<int>(terms);
  o.validate();
  return o;
}

void Circle::Options::validate() const {
  require(actions >= 1 && actions <= 64, "domain.actions", actions, "an integer in [1, 64]");
  require(reward_terms >= 1 && reward_terms <= 1000000, "domain.reward_terms", reward_terms, "an integer in [1, 1e6]");
  require(drift >= 0 && std::isfinite(drift), "domain.drift", drift, ">= 0 and finite");
  require(noise > 0 && std::isfinite(noise), "domain.noise", noise, "> 0 and finite");
  require(reward_decay > 0.5 && std::isfinite(reward_decay), "domain.reward_decay", reward_decay, "> 1/2 (a square-summable reward)");
  require(reward_seed >= 0 && reward_seed == std::floor(reward_seed) && reward_seed <= 1e9, "domain.reward_seed", reward_seed,
          "an integer in [0, 1e9]");
  require(gamma >= 0 && gamma < 1, "domain.gamma", gamma, "in [0, 1)");
  require(init_concentration >= 0 && std::isfinite(init_concentration), "domain.init_concentration", init_concentration, ">= 0");
  require(init_mean >= 0 && init_mean < 1, "domain.init_mean", init_mean, "in [0, 1)");
}

Circle::Circle(Options o) : o_(o) {
  o_.validate();
  double sum = 0.0;
  for (int j = 1; j <= o_.reward_terms; ++j) sum += std::pow(j, -o_.reward_decay);
  scale_ = 1.0 / (2.0 * sum);
  Rng signs(static_cast<std::uint64_t>(o_.reward_seed));
  std::bernoulli_distribution coin(0.5);
  cos_.assign(static_cast<size_t>(o_.actions), std::vector<double>(static_cast<size_t>(o_.reward_terms)));
  sin_ = cos_;
  for (int a = 0; a < o_.actions; ++a)
    for (int j = 1; j <= o_.reward_terms; ++j) {
      const double w = scale_ * std::pow(j, -o_.reward_decay);
      cos_[static_cast<size_t>(a)][static_cast<size_t>(j - 1)] = coin(signs) ? w : -w;
      sin_[static_cast<size_t>(a)][static_cast<size_t>(j - 1)] = coin(signs) ? w : -w;
    }
}

double Circle::drift_of(Action a) const {
  if (o_.actions == 1) return 0.0;
  return -o_.drift + 2.0 * o_.drift * static_cast<double>(a) / static_cast<double>(o_.actions - 1);
}

double Circle::reward(double x, Action a) const {
  return trig_series(cos_coefficients(a).data(), sin_coefficients(a).data(), o_.reward_terms, x);
}

State Circle::initial_state(Rng& rng) const {
  State s(1);
  if (o_.init_concentration == 0.0) {
    s(0) = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  } else {
    // von Mises(κ) on the angle 2πx by Best & Fisher's (1979) rejection from a wrapped Cauchy
    // envelope (the standard library has no von Mises law).
    const double k = o_.init_concentration, tau = 1.0 + std::sqrt(1.0 + 4.0 * k * k);
    const double rho = (tau - std::sqrt(2.0 * tau)) / (2.0 * k), r = (1.0 + rho * rho) / (2.0 * rho);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double theta = 0.0;
    for (;;) {
      const double z = std::cos(std::numbers::pi * u(rng)), f = (1.0 + r * z) / (r + z), c = k * (r - f);
      const double u2 = u(rng);
      if (c * (2.0 - c) - u2 > 0.0 || std::log(c / u2) + 1.0 - c >= 0.0) {
        theta = (u(rng) > 0.5 ? 1.0 : -1.0) * std::acos(f);
        break;
      }
    }
    s(0) = wrap01(o_.init_mean + theta / (2.0 * std::numbers::pi));
  }
  return s;
}

StepResult Circle::transition(const State& s, Action a, Rng& rng) const {
  check_step_input(s, a);
  StepResult out;
  out.reward = reward(s(0), a);
  const double xi = std::normal_distribution<double>(0.0, o_.noise)(rng);
  out.next_state = State(1);
  out.next_state(0) = wrap01(s(0) + drift_of(a) + xi);
  return out;
}

std::optional<Domain::GaussianLaw> Circle::next_state_law(const State& s, Action a) const {
  check_step_input(s, a);
  State mean(1);
  mean(0) = wrap01(s(0) + drift_of(a));
  return GaussianLaw{mean, o_.noise * o_.noise};
}

DomainSpec circle_spec() {
  // S₀: 20 states evenly over the circle, 10 runs each, 200 steps (γ^200 ≈ 7e-10 at γ = 0.9); the
  // slice: 200 points.
  OutputDefaults d{{{0.0}, {0.95}, {20}}, 10, 200, {{0.0}, {0.995}, {200}}, {0.5}, 200};
  std::vector<ParameterSpec> parameters = number_parameter_specs(numbers());
  parameters.insert(parameters.begin(), {"actions", "3", "", "the actions A (drifts spread over [−drift, drift])"});
  parameters.push_back({"reward_terms", "1000", "", "J: the terms of the reward's Fourier series"});
  return {"circle",
          "the testbed of Chapter 4's assumptions (thesis lines 6300-6378): a wrapped Gaussian random walk on the circle "
          "with a Fourier-series reward",
          parameters,
          [](const DomainParams& p) -> std::unique_ptr<Domain> { return std::make_unique<Circle>(Circle::Options::from_params(p)); },
          d};
}

}  // namespace apibrm
