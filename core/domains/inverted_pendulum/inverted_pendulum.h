// Inverted pendulum (thesis §5.6, eq. 5.1, Table 5.1; Lagoudakis & Parr 2003 [48]; Wang et al. 1996).
//   State (θ, θ̇); actions 0, 1, 2 = −50, 0, +50 N; u = a + U(−noise, noise), noise = 10 N.
//   θ̈ = (g sin θ − α m l θ̇² sin(2θ)/2 − α cos θ u) / (4l/3 − α m l cos²θ),
//   g = 9.8, m = 2 kg (pole), M = 8 kg (cart), α = 1/(m + M), l = 0.5 m (DEVIATIONS D1).
//   θ̇ saturated to [−4π, 4π]; control step dt = 0.1 s integrated with Euler sub-steps of 0.001 s.
//   Terminal, with reward −1, when |θ| > π/2; reward 0 otherwise; γ = 0.95.
//   A terminal state absorbs: stepping from it returns it with reward 0.
//   Initial states: θ, θ̇ ~ U(−init_range, init_range), init_range = 0.2 (or a fixed state).
// Parameters: inverted_pendulum_spec() in the .cc (names, defaults, units, meanings).
// requires: those of Domain (core/mdp/domain.h): states of state_dim() entries, actions in
//           [0, num_actions()); Options within the ranges validate() states.
// ensures:  those of Domain; from_params + validate() throw ConfigError naming domain.<parameter>
//           for an unknown parameter or a value out of range.
#pragma once

#include <cmath>
#include <numbers>

#include "core/domains/ode_integration.h"
#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

class InvertedPendulum final : public Domain {
 public:
  struct Options {
    double g = 9.8, pole_mass = 2.0, cart_mass = 8.0, length = 0.5, noise = 10.0, force = 50.0;
    double dt = 0.1, substep = 0.001, gamma = 0.95, max_speed = 4.0 * std::numbers::pi, theta_max = std::numbers::pi / 2;
    double init_range = 0.2;
    bool fixed_initial = false;
    double init_theta = 0.0, init_theta_dot = 0.0;
    Integrator integrator = Integrator::euler;
    static Options from_params(const DomainParams& p);
    void validate() const;
  };
  explicit InvertedPendulum(Options o);

  std::string name() const override { return "inverted_pendulum"; }
  int state_dim() const override { return 2; }
  int num_actions() const override { return 3; }
  double discount() const override { return o_.gamma; }
  double control_step() const override { return o_.dt; }
  std::vector<std::string> state_names() const override { return {"theta", "theta_dot"}; }
  std::vector<std::string> action_names() const override;  // "-50N", "0N", "+50N" at force = 50
  State initial_state(Rng& rng) const override;
  StepResult transition(const State& s, Action a, Rng& rng) const override;
  bool is_terminal(const State& s) const override { return std::abs(s(0)) > o_.theta_max; }  // fallen
  // θ̈ at (θ, θ̇) under force u (eq. 5.1).
  double angular_acceleration(double theta, double theta_dot, double u) const;
  const Options& options() const { return o_; }

 private:
  Options o_;
};

}  // namespace apibrm
