// Car on the hill (thesis §5.8, eq. 5.3; Ernst, Geurts & Wehenkel 2005 [26]).
//   H(p) = p² + p (p < 0), p/√(1 + 5p²) (p ≥ 0);
//   p̈ = u/(m(1 + H'²)) − g H'/(1 + H'²) − ṗ² H' H''/(1 + H'²),  m = 1, g = 9.81.
//   State (p, ṗ); actions 0, 1 = −4, +4; u = a + U(−noise, noise), noise = 0 (deterministic, as Ernst).
//   dt = 0.1 s, Euler sub-steps of 0.001 s; γ = 0.95.
//   Terminal: p < −1 or |ṗ| > 3 with reward −1; p > 1 and |ṗ| ≤ 3 with reward +1 (the thesis'
//   "and" in the −1 case is a typo, docs/DEVIATIONS.md); reward 0 otherwise. Terminal states absorb.
//   Initial state (−0.5, 0) (the car at rest at the bottom), or uniform over [−1,1] × [−3,3]
//   with random_initial = 1.
// Parameters: car_on_hill_spec() in the .cc (names, defaults, units, meanings).
// requires: those of Domain (core/mdp/domain.h): states of state_dim() entries, actions in
//           [0, num_actions()); Options within the ranges validate() states.
// ensures:  those of Domain; from_params + validate() throw ConfigError naming domain.<parameter>
//           for an unknown parameter or a value out of range.
#pragma once

#include "core/domains/ode_integration.h"
#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

class CarOnHill final : public Domain {
 public:
  struct Options {
    double mass = 1.0, g = 9.81, force = 4.0, noise = 0.0, dt = 0.1, substep = 0.001, gamma = 0.95;
    double p_max = 1.0, v_max = 3.0, init_p = -0.5, init_v = 0.0;
    bool random_initial = false;
    double init_noise = 0.0;  // (init_p, init_v) + U(−init_noise, init_noise) per component (§5.8, "small perturbations")
    Integrator integrator = Integrator::euler;
    static Options from_params(const DomainParams& p);
    void validate() const;
  };
  explicit CarOnHill(Options o);

  std::string name() const override { return "car_on_hill"; }
  int state_dim() const override { return 2; }
  int num_actions() const override { return 2; }
  double discount() const override { return o_.gamma; }
  double control_step() const override { return o_.dt; }
  std::vector<std::string> state_names() const override { return {"p", "p_dot"}; }
  std::vector<std::string> action_names() const override { return {"-4", "+4"}; }
  State initial_state(Rng& rng) const override;
  StepResult transition(const State& s, Action a, Rng& rng) const override;
  static double hill(double p);
  static double hill_d1(double p);
  static double hill_d2(double p);
  double acceleration(double p, double v, double u) const;
  bool is_terminal(const State& s) const override;

 private:
  Options o_;
};

}  // namespace apibrm
