// Action-value functions.
//   QFunction        — the contract: Q(s, a) for every action of a state.
//   ZeroQFunction    — Q_0 ≡ 0, "initialize Q_0 arbitrarily" in Algorithm 1.
//   KernelQFunction  — API-BRMε's Q̂ (thesis eqs. 3.69-3.72):
//       Q̂(s,a) = Σ_t β_t κ̂(s,a; z_t, s'_t) + b = Σ_u α_u κ(z(s,a), z_u) + b,
//     with the expansion α over the unique state-action points z_u of the Bellman features
//     (the (1+|A|)n vectors of eq. 3.70, 2n for a greedy next-state policy, fewer after merging).
//     values(s) factorises the RBF into its state and action parts, κ(z(s,a), z_u) =
//     exp(−½‖φ(s) − φ_u‖²_Σ) · exp(−½‖ψ(a) − ψ_u‖²_Σ): one exponential per distinct φ_u for all
//     actions (a trajectory's next state is the following sample's state, so most φ_u repeat).
//   requires: states of the domain's state_dim(); actions in [0, num_actions()); a kernel Q̂'s
//             points of the map's dim() and alpha of as many entries.
//   ensures:  values(s) has num_actions() entries; greedy_action(s) == argmax_lowest(values(s));
//             a non-finite value is a NumericalError where it is computed.
#pragma once

#include <memory>

#include "core/kernels/base_kernel.h"
#include "core/rl/certified_greedy.h"
#include "core/mdp/domain.h"

namespace apibrm {

// z(s, a) = (φ(s), ψ(a)) for a domain.
// With law_points (sampling.next_state = "expectation", periodic_kernel.h) z gains a last
// component, 0 for z(s, a) and 1 for law_point(mean, a): the point stands for the law of the
// domain's next state around that mean (Domain::next_state_law), through the kernel's embedding.
class StateActionMap {
 public:
  StateActionMap(const Domain& domain, ActionEncoding encoding = ActionEncoding::index, bool law_points = false);
  Vector operator()(const State& s, Action a) const { return with_law(encoder_.encode(domain_->features(s), a), 0.0); }
  Vector law_point(const State& mean, Action a) const;
  int dim() const { return encoder_.dim() + (law_points_ ? 1 : 0); }
  int num_actions() const { return encoder_.num_actions(); }
  int state_dim() const { return encoder_.state_dim(); }  // components of z that come from φ(s)
  int action_dim() const { return encoder_.dim() - encoder_.state_dim(); }
  bool law_points() const { return law_points_; }
  // ψ(a): the components of z that come from the action (after φ(s), before the law component).
  Vector action_part(Action a) const { return encoder_.encode(Vector::Zero(state_dim()), a).tail(action_dim()); }
  const Domain& domain() const { return *domain_; }

 private:
  Vector with_law(Vector z, double m) const;
  const Domain* domain_;
  StateActionEncoder encoder_;
  bool law_points_;
};

class QFunction {
 public:
  virtual ~QFunction() = default;
  virtual Vector values(const State& s) const = 0;  // Q(s, ·), one entry per action
  // argmax_a Q(s, a), ties to the lowest action index: the argmax of values(s).
  virtual Action greedy_action(const State& s) const { return argmax_lowest(values(s)); }
  static Action argmax_lowest(const Vector& q);
};

class ZeroQFunction final : public QFunction {
 public:
  explicit ZeroQFunction(int num_actions) : num_actions_(num_actions) {}
  Vector values(const State&) const override { return Vector::Zero(num_actions_); }

 private:
  int num_actions_;
};

class KernelQFunction final : public QFunction {
 public:
  KernelQFunction(StateActionMap map, BaseKernel kernel, Matrix points, Vector alpha, double bias);
  Vector values(const State& s) const override;
  // The certified fast path (certified_greedy.h) where it can tell, values() where it cannot: always
  // the argmax of values(s).
  Action greedy_action(const State& s) const override;
  double value(const State& s, Action a) const;
  double bias() const { return bias_; }
  Index num_points() const { return points_.rows(); }
  const Matrix& points() const { return points_; }  // the expansion's z_u, one row each
  const Vector& alpha() const { return alpha_; }    // their weights α_u
  const BaseKernel& kernel() const { return kernel_; }
  const CertifiedGreedy* certified_greedy() const { return greedy_.get(); }  // nullptr: not factorised
  // ‖Q̂ − b‖²_H = αᵀ K α, the squared RKHS norm of the kernel part (the bias is not in H), over
  // the points with α_u ≠ 0.
  double rkhs_norm2() const;

 private:
  void check_finite_weights() const;  // NumericalError naming the first non-finite α_u or b
  StateActionMap map_;
  BaseKernel kernel_;
  Matrix points_;
  Vector alpha_;
  double bias_;
  // The factorised form (unset when a point's action part is not some ψ(b)).
  bool factorised_ = false;
  Matrix state_points_;    // the distinct φ parts of the points, one row each (columns contiguous)
  Matrix state_weights_;   // |A| × distinct φ: Σ α_u over the points (φ, ψ(b)) for row b
  Matrix action_factor_;   // exp(−½‖ψ(a) − ψ(b)‖²_Σ), |A| × |A|
  Vector half_w2_state_;   // ½ w_i² over the φ components
  std::shared_ptr<const CertifiedGreedy> greedy_;  // set with the factorised form
};

}  // namespace apibrm
