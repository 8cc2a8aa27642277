// The circle: a continuous MDP on which the assumptions of Chapter 4 (thesis lines 6300-6378) hold
// by construction, so that the bound checks can decide: Q^π, β, α and the residuals are known
// exactly there (the study of Theorems 4.2-4.4 on it is under way; docs/RESULTS.md will hold it).
//   State x ∈ [0, 1), a point of the circle R/Z. Actions a = 0..A−1 with drifts d_a spread evenly
//   over [−drift, drift] (d_0 = −drift, d_{A−1} = +drift; one action: d = 0).
//   x' = x + d_a + ξ (mod 1), ξ ~ N(0, noise²) wrapped onto the circle.
//   r(x, a) = c Σ_{j=1}^{J} j^{−q} [u_{a,j} cos 2πjx + v_{a,j} sin 2πjx],  u, v = ±1 drawn once from
//   reward_seed (the signs of action a, frequency j: u first, then v, actions in order);
//   c = 1 / (2 Σ_{j≤J} j^{−q}), so that |r| ≤ 1 (R_max = 1). q = reward_decay, J = reward_terms.
//   Episodes never end (no terminal state); the initial state is uniform on [0, 1) or, with
//   init_concentration κ > 0, von Mises(init_mean, κ) (the ρ of the concentrability checks).
// requires: those of Domain (core/mdp/domain.h); Options within the ranges validate() states
//           (noise > 0, q > 1/2, 1 ≤ J ≤ 10⁶, 1 ≤ A ≤ 64, γ in [0, 1), drift ≥ 0, κ ≥ 0).
// ensures:  those of Domain; next_state in [0, 1); |reward| ≤ 1; reward(x, a) is the series above
//           summed in order by core/trig_series.h (within ~1e-13, the same bits for the same x).
#pragma once

#include <vector>

#include "core/domains/params.h"
#include "core/mdp/domain.h"

namespace apibrm {

class Circle final : public Domain {
 public:
  struct Options {
    int actions = 3;
    double drift = 0.1;
    double noise = 0.05;
    double reward_decay = 2.0;  // q
    int reward_terms = 1000;    // J
    double reward_seed = 1;     // the signs' stream
    double gamma = 0.9;
    double init_concentration = 0.0;  // κ of the von Mises initial law; 0: uniform
    double init_mean = 0.5;
    static Options from_params(const DomainParams& p);
    void validate() const;
  };
  explicit Circle(Options o);

  std::string name() const override { return "circle"; }
  int state_dim() const override { return 1; }
  int num_actions() const override { return o_.actions; }
  double discount() const override { return o_.gamma; }
  std::vector<std::string> state_names() const override { return {"x"}; }
  State initial_state(Rng& rng) const override;
  StepResult transition(const State& s, Action a, Rng& rng) const override;
  // x' = (x + d_a mod 1) + ξ, ξ ~ N(0, noise²) wrapped: its mean on the circle and variance.
  std::optional<GaussianLaw> next_state_law(const State& s, Action a) const override;

  const Options& options() const { return o_; }
  double drift_of(Action a) const;
  // r(x, a) of the series above, and its Fourier coefficients: c j^{−q} u_{a,j} and c j^{−q} v_{a,j}
  // (index j − 1).
  double reward(double x, Action a) const;
  const std::vector<double>& cos_coefficients(Action a) const { return cos_[static_cast<size_t>(a)]; }
  const std::vector<double>& sin_coefficients(Action a) const { return sin_[static_cast<size_t>(a)]; }
  double reward_scale() const { return scale_; }  // c

 private:
  Options o_;
  double scale_ = 1.0;
  std::vector<std::vector<double>> cos_, sin_;  // per action, per frequency j = 1..J
};

}  // namespace apibrm
