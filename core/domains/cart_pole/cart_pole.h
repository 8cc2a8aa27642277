// Cart-pole balancing (thesis §5.7, Table 5.2). The printed eq. (5.2) is a garbled form of Barto,
// Sutton & Anderson (1983); we implement Barto's equations (DEVIATIONS D4):
//   θ̈ = [g sin θ + cos θ (−F − m_p l θ̇² sin θ + μ_c sgn ẋ)/(m_c + m_p) − μ_p θ̇/(m_p l)]
//        / [l (4/3 − m_p cos²θ/(m_c + m_p))]
//   ẍ = [F + m_p l (θ̇² sin θ − θ̈ cos θ) − μ_c sgn ẋ] / (m_c + m_p)
//   g = 9.8, m_p = 0.1, m_c = 1.0, l = 0.5 (half-length), μ_c = μ_p = 0 (Table 5.2).
//   State (θ, θ̇, x, ẋ); actions 0, 1 = −10, +10 N; F = a + U(−noise, noise), noise = 1 N.
//   θ̇ saturated to [−π, π], ẋ to [−1, 1]; dt = 0.02 s, Euler sub-steps of 0.001 s.
//   Terminal, reward −1, when |θ| > π/15 or |x| > 2.4; reward 0 otherwise; γ = 0.95 (the text;
//   Table 5.2 says 0.9). A terminal state absorbs.
//   Initial states: every component ~ U(−init_range, init_range), init_range = 0.05, or fixed.
// Parameters: cart_pole_spec() in the .cc (names, defaults, units, meanings).
// requires: those of Domain (core/mdp/domain.h): states of state_dim() entries, actions in
//           [0, num_actions()); Options within the ranges validate() states.
// ensures:  those of Domain; from_params + validate() throw ConfigError naming domain.<parameter>
//           for an unknown parameter or a value out of range.
#pragma once

#include <numbers>

#include "core/domains/ode_integration.h"
#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

class CartPole final : public Domain {
 public:
  struct Options {
    double g = 9.8, pole_mass = 0.1, cart_mass = 1.0, length = 0.5, mu_c = 0.0, mu_p = 0.0, force = 10.0, noise = 1.0;
    double dt = 0.02, substep = 0.001, gamma = 0.95, max_theta_dot = std::numbers::pi, max_x_dot = 1.0;
    double theta_max = std::numbers::pi / 15, x_max = 2.4, init_range = 0.05;
    bool fixed_initial = false;
    State init = State::Zero(4);
    Integrator integrator = Integrator::euler;
    static Options from_params(const DomainParams& p);
    void validate() const;
  };
  explicit CartPole(Options o);

  std::string name() const override { return "cart_pole"; }
  int state_dim() const override { return 4; }
  int num_actions() const override { return 2; }
  double discount() const override { return o_.gamma; }
  double control_step() const override { return o_.dt; }
  std::vector<std::string> state_names() const override { return {"theta", "theta_dot", "x", "x_dot"}; }
  std::vector<std::string> action_names() const override { return {"-10N", "+10N"}; }
  State initial_state(Rng& rng) const override;
  StepResult transition(const State& s, Action a, Rng& rng) const override;
  // (θ̈, ẍ) at a state under force F.
  std::pair<double, double> accelerations(double theta, double theta_dot, double x_dot, double force) const;
  bool is_terminal(const State& s) const override;

 private:
  Options o_;
};

}  // namespace apibrm
