#include "core/rl/q_function.h"

#include <cmath>

namespace apibrm {

StateActionMap::StateActionMap(const Domain& domain, ActionEncoding encoding)
    : domain_(&domain),
      encoder_(domain.feature_dim(), domain.num_actions(), encoding) {}

KernelQFunction::KernelQFunction(StateActionMap map, StateActionRbf kernel, Matrix points, Vector alpha, double bias)
    : map_(std::move(map)), kernel_(std::move(kernel)), points_(std::move(points)), alpha_(std::move(alpha)),
      bias_(bias) {
  const int na = map_.num_actions(), fd = map_.state_dim(), d = map_.dim();
  if (points_.cols() != d || kernel_.dim() != d) return;
  std::vector<Vector> psi;
  for (int a = 0; a < na; ++a) psi.push_back(map_.action_part(a));
  std::vector<int> act(static_cast<size_t>(points_.rows()), -1);
  for (Index u = 0; u < points_.rows(); ++u) {
    for (int b = 0; b < na && act[static_cast<size_t>(u)] < 0; ++b)
      if (points_.row(u).tail(d - fd).transpose() == psi[static_cast<size_t>(b)]) act[static_cast<size_t>(u)] = b;
    if (act[static_cast<size_t>(u)] < 0) return;  // not a state-action point: keep the direct sum
  }
  const Vector w2 = 0.5 * kernel_.weights().array().square().matrix();
  action_factor_.resize(na, na);
  for (int a = 0; a < na; ++a)
    for (int b = 0; b < na; ++b)
      action_factor_(a, b) = std::exp(-(w2.tail(d - fd).array() * (psi[static_cast<size_t>(a)] - psi[static_cast<size_t>(b)]).array().square()).sum());
  half_w2_state_ = w2.head(fd);
  state_points_ = points_.leftCols(fd).transpose();
  point_action_ = std::move(act);
}

double KernelQFunction::value(const State& s, Action a) const {
  Vector k(points_.rows());
  kernel_.row(map_(s, a), points_, k);
  return alpha_.dot(k) + bias_;
}

Vector KernelQFunction::values(const State& s) const {
  const int na = map_.num_actions();
  Vector q(na);
  if (point_action_.size() != static_cast<size_t>(points_.rows())) {
    for (int a = 0; a < na; ++a) q(a) = value(s, a);
    return q;
  }
  const Vector phi = map_.domain().features(s);
  Vector t = Vector::Zero(na);  // t_b = Σ_{u: ψ_u = ψ(b)} α_u exp(−½‖φ(s) − φ_u‖²_Σ)
  const Index m = state_points_.cols(), fd = state_points_.rows();
  for (Index u = 0; u < m; ++u) {
    const double* p = state_points_.col(u).data();
    double dist = 0.0;
    for (Index i = 0; i < fd; ++i) {
      const double diff = phi(i) - p[i];
      dist += half_w2_state_(i) * diff * diff;
    }
    t(point_action_[static_cast<size_t>(u)]) += alpha_(u) * std::exp(-dist);
  }
  q = action_factor_ * t;
  q.array() += bias_;
  return q;
}

}  // namespace apibrm
