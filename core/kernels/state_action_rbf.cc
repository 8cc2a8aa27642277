#include "core/names.h"
#include "core/kernels/state_action_rbf.h"

#include <cmath>

#include "core/error.h"

namespace apibrm {

namespace {
constexpr NameTable<ActionEncoding, 2> kActionEncodings{{{ActionEncoding::index, "index"}, {ActionEncoding::one_hot, "one_hot"}}};
}  // namespace

ActionEncoding parse_action_encoding(const std::string& name) { return parse_name(kActionEncodings, name, "kernel.action_encoding"); }

StateActionEncoder::StateActionEncoder(int state_feature_dim, int num_actions, ActionEncoding encoding)
    : state_dim_(state_feature_dim), num_actions_(num_actions), encoding_(encoding) {}

Vector StateActionEncoder::encode(const Eigen::Ref<const Vector>& phi, Action a) const {
  Vector z = Vector::Zero(dim());
  z.head(state_dim_) = phi;
  if (encoding_ == ActionEncoding::index)
    z(state_dim_) = static_cast<double>(a + 1);
  else
    z(state_dim_ + a) = 1.0;
  return z;
}

StateActionRbf::StateActionRbf(Vector weights) : weights_(std::move(weights)) {
  for (Index i = 0; i < weights_.size(); ++i)
    require(weights_(i) > 0.0 && std::isfinite(weights_(i)), "kernel.weights[" + std::to_string(i) + "]",
            weights_(i), "> 0 and finite");
  half_w2_ = 0.5 * weights_.array().square().matrix();
}

StateActionRbf StateActionRbf::isotropic(int dim, double sigma) {
  require(sigma > 0.0 && std::isfinite(sigma), "kernel.sigma", sigma, "> 0 and finite");
  return StateActionRbf(Vector::Constant(dim, sigma));
}

double StateActionRbf::operator()(const Eigen::Ref<const Vector>& z1, const Eigen::Ref<const Vector>& z2) const {
  return std::exp(-(half_w2_.array() * (z1 - z2).array().square()).sum());
}

void StateActionRbf::row(const Eigen::Ref<const Vector>& z, const Matrix& points, Eigen::Ref<Vector> out) const {
  const Index m = points.rows();
  for (Index u = 0; u < m; ++u)
    out(u) = std::exp(-(half_w2_.transpose().array() * (points.row(u) - z.transpose()).array().square()).sum());
}

}  // namespace apibrm
