// The state-action RBF kernel of thesis §5.4 (line ~7905):
//   κ(z, z') = exp(−½ (z − z')ᵀ Σ² (z − z')),  Σ = diag(w),  z = (φ(s), ψ(a)).
// "Σ = I_d σ" means w_i = σ for every component (docs/ARCHITECTURE.md, "The math contract").
// The action encoding ψ(a) is the 1-based action index in one component (default), or one-hot.
//   requires: weights > 0 and finite (σ > 0); φ of state_dim() entries, a in [0, num_actions());
//             z1, z2 and the rows of points of dim() entries; out of points.rows() entries.
//   ensures:  κ(z, z') ∈ [0, 1] (0 only by underflow), κ(z, z) = 1, symmetric;
//             row(z, P)[u] == κ(z, P.row(u)).
#pragma once

#include <string>

#include "core/types.h"

namespace apibrm {

enum class ActionEncoding { index, one_hot };

ActionEncoding parse_action_encoding(const std::string& name);  // "index" | "one_hot"

// Builds z = (φ(s), ψ(a)) from a state's feature vector and an action.
class StateActionEncoder {
 public:
  StateActionEncoder(int state_feature_dim, int num_actions, ActionEncoding encoding = ActionEncoding::index);
  int dim() const { return state_dim_ + (encoding_ == ActionEncoding::index ? 1 : num_actions_); }
  int num_actions() const { return num_actions_; }
  int state_dim() const { return state_dim_; }  // dimension of φ(s), the leading part of z
  Vector encode(const Eigen::Ref<const Vector>& phi, Action a) const;

 private:
  int state_dim_;
  int num_actions_;
  ActionEncoding encoding_;
};

class StateActionRbf {
 public:
  // One weight per component of z (all > 0).
  explicit StateActionRbf(Vector weights);
  // Σ = I_d σ.
  static StateActionRbf isotropic(int dim, double sigma);

  int dim() const { return static_cast<int>(weights_.size()); }
  const Vector& weights() const { return weights_; }
  double operator()(const Eigen::Ref<const Vector>& z1, const Eigen::Ref<const Vector>& z2) const;
  // κ(z, Z_u) for every row u of `points` (m × d), written into out (size m).
  void row(const Eigen::Ref<const Vector>& z, const Matrix& points, Eigen::Ref<Vector> out) const;

 private:
  Vector weights_;
  Vector half_w2_;  // ½ w_i²
};

}  // namespace apibrm
