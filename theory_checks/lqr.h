// A reference controller for the balancing domains (cart-pole, bicycle): discounted LQR on a
// linearisation of the domain's noise-free step at an equilibrium, projected onto the domain's own
// actions by a one-step lookahead on the LQR cost-to-go.
//   Linearisation: x′ − x₀ ≈ A (x − x₀) + B u over the chosen state variables, with the input
//   u = e_a − 𝟙/|A| (action a's indicator, centred on the mean action, which keeps a symmetric
//   action set's equilibrium); A and B by central / action differences of the model's step.
//   Riccati: P = Q + γAᵀPA − γ²AᵀPB (R + γBᵀPB)⁻¹ BᵀPA, iterated from P = Q (the discounted
//   problem is the undiscounted one on (√γA, √γB)).
//   Lookahead: Q_ref(s, a) = −(x′_a − x₀)ᵀ P (x′_a − x₀), x′_a the model's next state from s; a
//   terminal transition that is not the goal scores −10¹², so the controller avoids a fall it can
//   see one step ahead. A variable may have a clip c: its setpoint is then x − clamp(x − x₀, ±c),
//   so the lookahead sees an error of at most c plus this step's change (the riding bicycle's
//   heading: far from ψ = 0 the linearisation does not hold, and the full error makes it lean over
//   to turn).
// requires: a model without noise whose step is differentiable at x0; vars index its state; h > 0;
//           Q positive semi-definite, R positive definite, γ in (0, 1].
// ensures:  A square over vars, B one column per action; P symmetric positive semi-definite when
//           the iteration converged (last_change < tolerance), else the last iterate; values(s)
//           one entry per action (−10¹² for a visible fall).
#pragma once

#include <memory>
#include <vector>

#include "core/mdp/domain.h"
#include "core/rl/q_function.h"

namespace apibrm::theory {

struct Linearisation {
  std::vector<int> vars;  // the state variables of x
  State x0;               // the equilibrium (a full state)
  Matrix A, B;            // B: one column per action
  Vector clip;            // per variable (∞: none): the lookahead's setpoint stays within clip of the current value
};

Linearisation linearise(const Domain& model, const State& x0, const std::vector<int>& vars, double h = 1e-6);

struct RiccatiResult {
  Matrix P;
  int iterations = 0;
  double last_change = 0.0;  // max |ΔP| of the last iteration, relative to max |P|
};

RiccatiResult discounted_riccati(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, double gamma,
                                 double tolerance = 1e-12, int max_iterations = 1000000);

class LqrLookahead final : public QFunction {
 public:
  // model: the domain without noise; it must outlive the controller.
  LqrLookahead(std::shared_ptr<const Domain> model, Linearisation lin, Matrix P);
  Vector values(const State& s) const override;
  const Matrix& P() const { return P_; }

 private:
  std::shared_ptr<const Domain> model_;
  Linearisation lin_;
  Matrix P_;
};

}  // namespace apibrm::theory
