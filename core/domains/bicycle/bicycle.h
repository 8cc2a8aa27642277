// Bicycle balancing and riding (thesis §5.9, Table 5.3; Randløv & Alstrøm 1998 [71], as used by
// Ernst, Geurts & Wehenkel 2005 [26]; decisions in docs/DEVIATIONS.md B1-B8).
//   State (ω, ω̇, θ, θ̇, ψ, x_b, y_b): tilt, its rate, handlebar angle, its rate, heading, and the
//   back wheel's position (not observed: φ(s) = (ω, ω̇, θ, θ̇, ψ)).
//   Actions a ∈ 0..8: T = 2(⌊a/3⌋ − 1) N m on the handlebar, d = 0.02((a mod 3) − 1) m displacement
//   of the rider, plus w ~ U(−noise, noise), noise = 0.02 m, drawn once per control step.
//   φ = ω + atan((d + w)/h)   (rlpy's atan(d + w)/h is a precedence bug)
//   ω̈ = [M h g sin φ − cos φ (I_dc σ̇ θ̇ + sgn θ v² (M_d r (1/r_f + 1/r_b) + M h / r_CM))] / I_bc
//   θ̈ = (T − I_dv σ̇ ω̇) / I_dl,   ψ̇ = sgn θ · v / r_b,   ẋ_b = v cos ψ,  ẏ_b = v sin ψ
//   1/r_f = |sin θ|/l, 1/r_b = |tan θ|/l, 1/r_CM = ((l − c)² + (l/tan θ)²)^(−1/2) (0 at θ = 0),
//   M = M_c + M_p, I_bc = 13/3 M_c h² + M_p (h + d_CM)², I_dc = M_d r², I_dv = 3/2 M_d r²,
//   I_dl = ½ M_d r², σ̇ = v/r; c = 0.66, d_CM = 0.30, h = 0.94, l = 1.11, M_c = 15, M_d = 1.7,
//   M_p = 60, r = 0.34, v = 10/3.6 m/s, g = 9.82.
//   |θ| is clipped to 80° (θ̇ set to 0 when clipped); dt = 0.01 s with Euler sub-steps of 0.001 s.
//   Fallen when |ω| > π/15: terminal, reward −1. γ = 0.98.
//   bicycle_ride: reward c_r (δ(ψ_t) − δ(ψ_{t+1})), c_r = 0.1, δ(ψ) = min_k |ψ + 2kπ| (thesis
//   §5.9: learning makes the bicycle ride along +x); to ride to the goal (1000, 0) the policy is
//   given ψ_goal instead of ψ when it acts (acting_state), ψ_goal being the angle between the
//   heading and the line from the back wheel to the goal. Reaching the goal (distance ≤ 10 m) is
//   terminal with reward `goal_reward` (0).
// Initial state (ω, ω̇, θ, θ̇) ~ U(−init_range, init_range), ψ₀ = init_psi or, with random_psi = 1,
//   ψ₀ ~ U(−π, π); (x_b, y_b) = (0, 0).
// Parameters: bicycle_spec() in the .cc (names, defaults, units, meanings).
// requires: those of Domain (core/mdp/domain.h): states of state_dim() entries, actions in
//           [0, num_actions()); Options within the ranges validate() states.
// ensures:  those of Domain; psi_goal and wrap in (−π, π]; from_params + validate() throw ConfigError naming domain.<parameter>
//           for an unknown parameter or a value out of range.
#pragma once

#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

class Bicycle final : public Domain {
 public:
  struct Options {
    bool ride = false;
    double noise = 0.02, dt = 0.01, substep = 0.001, gamma = 0.98, v = 10.0 / 3.6, g = 9.82;
    double init_range = 0.0;  // ω, ω̇, θ, θ̇ ~ U(−init_range, init_range); 0: all at rest
    double init_psi = 0.0;    // ψ₀ when random_psi = 0
    bool random_psi = false;  // ψ₀ ~ U(−π, π) (thesis §5.9.1: "Ψ0 chosen at random in [−π, π]")
    double goal_x = 1000.0, goal_y = 0.0, goal_radius = 10.0, goal_reward = 0.0, c_r = 0.1;
    static Options from_params(const DomainParams& p, bool ride);
    void validate() const;
  };
  explicit Bicycle(Options o);

  std::string name() const override { return o_.ride ? "bicycle_ride" : "bicycle_balance"; }
  int state_dim() const override { return 7; }
  int feature_dim() const override { return 5; }
  int num_actions() const override { return 9; }
  double discount() const override { return o_.gamma; }
  double control_step() const override { return o_.dt; }
  std::vector<std::string> state_names() const override { return {"omega", "omega_dot", "theta", "theta_dot", "psi", "x_b", "y_b"}; }
  std::vector<std::string> action_names() const override;
  State initial_state(Rng& rng) const override;
  StepResult transition(const State& s, Action a, Rng& rng) const override;
  Vector features(const State& s) const override;

  static double torque(Action a) { return 2.0 * (a / 3 - 1); }
  static double displacement(Action a) { return 0.02 * (a % 3 - 1); }
  // ψ_goal: heading minus the bearing of the goal from the back wheel, wrapped to (−π, π].
  double psi_goal(const State& s) const;
  // The state a riding policy acts on: ψ replaced by ψ_goal (thesis §5.9); s itself when balancing.
  State acting_state(const State& s) const override;
  // (ω̈, θ̈) at a state for the torque T and the displacement d + w.
  std::pair<double, double> accelerations(const State& s, double T, double dw) const;
  static double wrap(double angle);  // to (−π, π]
  bool fallen(const State& s) const;
  // Fallen, or (riding) the back wheel within goal_radius of the goal.
  bool is_terminal(const State& s) const override;

 private:
  Options o_;
};

}  // namespace apibrm
