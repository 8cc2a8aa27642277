#include "core/rl/q_function.h"

namespace apibrm {

StateActionMap::StateActionMap(const Domain& domain, ActionEncoding encoding)
    : domain_(&domain),
      encoder_(domain.feature_dim(), domain.num_actions(), encoding) {}

KernelQFunction::KernelQFunction(StateActionMap map, StateActionRbf kernel, Matrix points, Vector alpha, double bias)
    : map_(std::move(map)), kernel_(std::move(kernel)), points_(std::move(points)), alpha_(std::move(alpha)),
      bias_(bias) {}

double KernelQFunction::value(const State& s, Action a) const {
  Vector k(points_.rows());
  kernel_.row(map_(s, a), points_, k);
  return alpha_.dot(k) + bias_;
}

Vector KernelQFunction::values(const State& s) const {
  Vector q(map_.num_actions());
  for (int a = 0; a < map_.num_actions(); ++a) q(a) = value(s, a);
  return q;
}

}  // namespace apibrm
