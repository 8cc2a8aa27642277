#include "core/rl/q_function.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/text.h"

namespace apibrm {

StateActionMap::StateActionMap(const Domain& domain, ActionEncoding encoding, bool law_points)
    : domain_(&domain),
      encoder_(domain.feature_dim(), domain.num_actions(), encoding),
      law_points_(law_points) {}

Vector StateActionMap::with_law(Vector z, double m) const {
  if (!law_points_) return z;
  z.conservativeResize(z.size() + 1);
  z(z.size() - 1) = m;
  return z;
}

Vector StateActionMap::law_point(const State& mean, Action a) const {
  if (!law_points_) throw std::invalid_argument("StateActionMap::law_point: the map has no law component");
  return with_law(encoder_.encode(domain_->features(mean), a), 1.0);
}

// Once per solve (every Q̂ a solver's solution becomes): a non-finite weight stops the run where it starts.
void KernelQFunction::check_finite_weights() const {
  if (!std::isfinite(bias_)) throw NumericalError("Q-hat: the solve gave the bias b = " + fmt(bias_));
  for (Index u = 0; u < alpha_.size(); ++u)
    if (!std::isfinite(alpha_(u)))
      throw NumericalError("Q-hat: the solve gave the weight alpha = " + fmt(alpha_(u)) + " to sample " + std::to_string(u + 1) + " of " +
                           std::to_string(alpha_.size()));
}

KernelQFunction::KernelQFunction(StateActionMap map, BaseKernel kernel, Matrix points, Vector alpha, double bias)
    : map_(std::move(map)), kernel_(std::move(kernel)), points_(std::move(points)), alpha_(std::move(alpha)),
      bias_(bias) {
  check_finite_weights();
  const int na = map_.num_actions(), fd = map_.state_dim(), d = map_.dim();
  if (points_.cols() != d || kernel_.dim() != d || kernel_.rbf() == nullptr) return;  // the factorised form is the RBF's
  std::vector<Vector> psi;
  for (int a = 0; a < na; ++a) psi.push_back(map_.action_part(a));
  // Points with α_u = 0 (most of an offline expansion's next-state points) add nothing: they are
  // left out of the factorised form, which is what values() evaluates.
  std::unordered_map<std::string, Index> distinct;  // φ part (bytes) → column
  std::vector<std::pair<Index, int>> where(static_cast<size_t>(points_.rows()), {-1, -1});
  for (Index u = 0; u < points_.rows(); ++u) {
    if (alpha_(u) == 0.0) continue;
    int act = -1;
    for (int b = 0; b < na && act < 0; ++b)
      if (points_.row(u).tail(d - fd).transpose() == psi[static_cast<size_t>(b)]) act = b;
    if (act < 0) return;  // not a state-action point: keep the direct sum
    const Vector phi = points_.row(u).head(fd).transpose();
    const std::string key(reinterpret_cast<const char*>(phi.data()), sizeof(double) * static_cast<size_t>(fd));
    const auto [it, fresh] = distinct.emplace(key, static_cast<Index>(distinct.size()));
    where[static_cast<size_t>(u)] = {it->second, act};
  }
  const Index m = static_cast<Index>(distinct.size());
  state_points_.resize(m, fd);
  state_weights_ = Matrix::Zero(na, m);
  for (Index u = 0; u < points_.rows(); ++u) {
    const auto [col, act] = where[static_cast<size_t>(u)];
    if (col < 0) continue;
    state_points_.row(col) = points_.row(u).head(fd);
    state_weights_(act, col) += alpha_(u);
  }
  const Vector w2 = 0.5 * kernel_.rbf()->weights().array().square().matrix();
  action_factor_.resize(na, na);
  for (int a = 0; a < na; ++a)
    for (int b = 0; b < na; ++b)
      action_factor_(a, b) = std::exp(-(w2.tail(d - fd).array() * (psi[static_cast<size_t>(a)] - psi[static_cast<size_t>(b)]).array().square()).sum());
  half_w2_state_ = w2.head(fd);
  factorised_ = true;
  greedy_ = std::make_shared<const CertifiedGreedy>(state_points_, state_weights_, action_factor_, half_w2_state_, bias_);
}

Action QFunction::argmax_lowest(const Vector& q) {
  Action best = 0;
  for (Index a = 1; a < q.size(); ++a)
    if (q(a) > q(best)) best = static_cast<Action>(a);
  return best;
}

Action KernelQFunction::greedy_action(const State& s) const {
  if (greedy_) {
    const int a = greedy_->action(map_.domain().features(s));
    if (a >= 0) return a;
  }
  return argmax_lowest(values(s));
}

double KernelQFunction::value(const State& s, Action a) const {
  Vector k(points_.rows());
  kernel_.row(map_(s, a), points_, k);
  return alpha_.dot(k) + bias_;
}

double KernelQFunction::rkhs_norm2() const {
  std::vector<Index> nz;
  for (Index u = 0; u < alpha_.size(); ++u)
    if (alpha_(u) != 0.0) nz.push_back(u);
  double sum = 0.0;
  for (size_t i = 0; i < nz.size(); ++i) {
    const Index u = nz[i];
    sum += alpha_(u) * alpha_(u) * kernel_(points_.row(u).transpose(), points_.row(u).transpose());
    for (size_t j = i + 1; j < nz.size(); ++j)
      sum += 2.0 * alpha_(u) * alpha_(nz[j]) * kernel_(points_.row(u).transpose(), points_.row(nz[j]).transpose());
  }
  return sum;
}

Vector KernelQFunction::values(const State& s) const {
  const int na = map_.num_actions();
  Vector q(na);
  if (!factorised_) {
    for (int a = 0; a < na; ++a) q(a) = value(s, a);
    return q;
  }
  const Vector phi = map_.domain().features(s);
  // Vectorised over the distinct states: d_u = ½‖φ(s) − φ_u‖²_Σ, then t_b = Σ_u W_bu exp(−d_u).
  Eigen::ArrayXd d = Eigen::ArrayXd::Zero(state_points_.rows());
  for (Index i = 0; i < state_points_.cols(); ++i)
    d += half_w2_state_(i) * (state_points_.col(i).array() - phi(i)).square();
  const Vector e = (-d).exp().matrix();
  const Vector t = state_weights_ * e;  // t_b = Σ_{u: ψ_u = ψ(b)} α_u exp(−½‖φ(s) − φ_u‖²_Σ)
  q = action_factor_ * t;
  q.array() += bias_;
  return q;
}

}  // namespace apibrm
