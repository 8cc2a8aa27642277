#include "theory_checks/circle_grid.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "theory_checks/circle_truth.h"

namespace apibrm::theory {

namespace {
constexpr int kMaxIterations = 100000;
}

CircleGrid::CircleGrid(const Circle& domain, int points) : domain_(domain), n_(points) {
  if (points < 64 || (points & (points - 1)) != 0 || points <= 2 * domain.options().reward_terms)
    throw std::invalid_argument("CircleGrid: " + std::to_string(points) + " points: a power of two >= 64 and > 2 reward_terms");
  const int na = domain.num_actions();
  r_.resize(n_, na);
  m_.assign(static_cast<size_t>(na), std::vector<std::complex<double>>(static_cast<size_t>(n_)));
  for (int a = 0; a < na; ++a) {
    for (int i = 0; i < n_; ++i) r_(i, a) = domain.reward(x(i), a);
    for (int k = 0; k < n_; ++k) {
      const long j = k <= n_ / 2 ? k : k - n_;
      std::complex<double> m = circle_multiplier(domain, a, j);
      if (2 * k == n_) m = m.real();  // the Nyquist bin: ±N/2 alike, a real result
      m_[static_cast<size_t>(a)][static_cast<size_t>(k)] = m;
    }
  }
}

Vector CircleGrid::apply(Action a, const Vector& v) const { return multiply(a, v, false); }

Vector CircleGrid::push(Action a, const Vector& w) const { return multiply(a, w, true); }

Vector CircleGrid::multiply(Action a, const Vector& v, bool conjugate) const {
  thread_local Eigen::FFT<double> fft;  // its plans (twiddles) kept per thread: apply runs in parallel sweeps
  thread_local std::vector<double> in, out;
  thread_local std::vector<std::complex<double>> spec;
  in.assign(v.data(), v.data() + v.size());
  fft.fwd(spec, in);
  const auto& m = m_[static_cast<size_t>(a)];
  for (size_t k = 0; k < spec.size(); ++k) spec[k] *= conjugate ? std::conj(m[k]) : m[k];
  fft.inv(out, spec);
  return Eigen::Map<const Vector>(out.data(), static_cast<Index>(out.size()));
}

Matrix CircleGrid::iterate(const Matrix* policy, double tolerance) const {
  const int na = domain_.num_actions();
  const double gamma = domain_.discount();
  Matrix q = Matrix::Zero(n_, na);
  for (iterations_ = 1; iterations_ <= kMaxIterations; ++iterations_) {
    const Vector v = policy != nullptr ? Vector(policy->cwiseProduct(q).rowwise().sum()) : Vector(q.rowwise().maxCoeff());
    Matrix next(n_, na);
    for (int a = 0; a < na; ++a) next.col(a) = r_.col(a) + gamma * apply(a, v);
    const double change = (next - q).cwiseAbs().maxCoeff();
    q = std::move(next);
    if (change <= tolerance) return q;
  }
  throw NumericalError("circle grid: value iteration did not reach " + std::to_string(tolerance) + " in " + std::to_string(kMaxIterations) +
                       " iterations");
}

Matrix CircleGrid::q_of_policy(const Matrix& policy, double tolerance) const {
  if (policy.rows() != n_ || policy.cols() != domain_.num_actions())
    throw std::invalid_argument("CircleGrid::q_of_policy: the policy is not N x |A|");
  return iterate(&policy, tolerance);
}

Matrix CircleGrid::q_star(double tolerance) const { return iterate(nullptr, tolerance); }

double CircleGrid::loss(const Matrix& q_star, const Vector& rho, const Matrix& policy) const {
  return rho.dot((q_star - q_of_policy(policy)).cwiseAbs().rowwise().mean());
}

Matrix greedy_on_grid(const Matrix& q) {
  Matrix greedy = Matrix::Zero(q.rows(), q.cols());
  for (Index i = 0; i < q.rows(); ++i) {
    Index best = 0;
    for (Index a = 1; a < q.cols(); ++a)
      if (q(i, a) > q(i, best)) best = a;
    greedy(i, best) = 1.0;
  }
  return greedy;
}

}  // namespace apibrm::theory
