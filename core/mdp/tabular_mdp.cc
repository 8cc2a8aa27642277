#include "core/mdp/tabular_mdp.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace apibrm {

TabularMdp::TabularMdp(std::vector<Matrix> transitions, Matrix rewards, double gamma,
                       std::vector<bool> terminal)
    : transitions_(std::move(transitions)), rewards_(std::move(rewards)), gamma_(gamma),
      terminal_(std::move(terminal)) {
  const Index n = rewards_.rows();
  require(gamma_ >= 0.0 && gamma_ < 1.0, "gamma", gamma_, "in [0, 1)");
  if (transitions_.empty() || static_cast<Index>(transitions_.size()) != rewards_.cols())
    throw std::invalid_argument("TabularMdp: one transition matrix per action (columns of R)");
  if (terminal_.empty()) terminal_.assign(static_cast<size_t>(n), false);
  if (static_cast<Index>(terminal_.size()) != n)
    throw std::invalid_argument("TabularMdp: terminal mask has the wrong size");
  for (const Matrix& p : transitions_) {
    if (p.rows() != n || p.cols() != n) throw std::invalid_argument("TabularMdp: P[a] must be N x N");
    if ((p.array() < 0.0).any() || ((p.rowwise().sum().array() - 1.0).abs() > 1e-12).any())
      throw std::invalid_argument("TabularMdp: rows of P[a] must be probability distributions");
  }
}

TabularPolicy TabularMdp::to_stochastic(const DeterministicPolicy& pi, int num_actions) {
  TabularPolicy out = TabularPolicy::Zero(static_cast<Index>(pi.size()), num_actions);
  for (size_t s = 0; s < pi.size(); ++s) out(static_cast<Index>(s), pi[s]) = 1.0;
  return out;
}

DeterministicPolicy TabularMdp::greedy(const Matrix& q, double tie) {
  DeterministicPolicy pi(static_cast<size_t>(q.rows()), 0);
  for (Index s = 0; s < q.rows(); ++s) {
    Action best = 0;
    for (Index a = 1; a < q.cols(); ++a)
      if (q(s, a) > q(s, best) + tie) best = static_cast<Action>(a);
    pi[static_cast<size_t>(s)] = best;
  }
  return pi;
}

Vector TabularMdp::state_values(const Matrix& q, const TabularPolicy& pi) {
  return (q.array() * pi.array()).rowwise().sum().matrix();
}

Matrix TabularMdp::evaluate(const TabularPolicy& pi) const {
  const Index n = num_states();
  if (pi.rows() != n || pi.cols() != num_actions())
    throw std::invalid_argument("TabularMdp::evaluate: policy must be N x |A|");
  // P^π(s, s') = Σ_a π(a|s) P(s'|s,a); R^π(s) = Σ_a π(a|s) R(s,a); terminal rows are zero.
  Matrix p_pi = Matrix::Zero(n, n);
  Vector r_pi = Vector::Zero(n);
  for (Index s = 0; s < n; ++s) {
    if (is_terminal(s)) continue;
    for (int a = 0; a < num_actions(); ++a) {
      p_pi.row(s) += pi(s, a) * transitions_[static_cast<size_t>(a)].row(s);
      r_pi(s) += pi(s, a) * rewards_(s, a);
    }
  }
  const Matrix system = Matrix::Identity(n, n) - gamma_ * p_pi;
  const Vector v = system.partialPivLu().solve(r_pi);
  Matrix q(n, num_actions());
  for (int a = 0; a < num_actions(); ++a)
    q.col(a) = rewards_.col(a) + gamma_ * transitions_[static_cast<size_t>(a)] * v;
  for (Index s = 0; s < n; ++s)
    if (is_terminal(s)) q.row(s).setZero();
  return q;
}

Matrix TabularMdp::evaluate(const DeterministicPolicy& pi) const {
  return evaluate(to_stochastic(pi, num_actions()));
}

Matrix TabularMdp::bellman(const Matrix& q, const TabularPolicy& pi) const {
  const Vector v = state_values(q, pi);
  Matrix out(num_states(), num_actions());
  for (int a = 0; a < num_actions(); ++a)
    out.col(a) = rewards_.col(a) + gamma_ * transitions_[static_cast<size_t>(a)] * v;
  for (Index s = 0; s < num_states(); ++s)
    if (is_terminal(s)) out.row(s).setZero();
  return out;
}

Matrix TabularMdp::bellman_optimal(const Matrix& q) const {
  const Vector v = q.rowwise().maxCoeff();
  Matrix out(num_states(), num_actions());
  for (int a = 0; a < num_actions(); ++a)
    out.col(a) = rewards_.col(a) + gamma_ * transitions_[static_cast<size_t>(a)] * v;
  for (Index s = 0; s < num_states(); ++s)
    if (is_terminal(s)) out.row(s).setZero();
  return out;
}

TabularMdp::ValueIterationResult TabularMdp::value_iteration(double tolerance, int max_iterations) const {
  ValueIterationResult res;
  res.q = Matrix::Zero(num_states(), num_actions());
  for (res.iterations = 1; res.iterations <= max_iterations; ++res.iterations) {
    Matrix next = bellman_optimal(res.q);
    res.residual = (next - res.q).cwiseAbs().maxCoeff();
    res.q = std::move(next);
    if (res.residual <= tolerance) break;
  }
  return res;
}

TabularMdp::PolicyIterationResult TabularMdp::policy_iteration(DeterministicPolicy start,
                                                               int max_iterations) const {
  PolicyIterationResult res;
  res.policy = start.empty() ? DeterministicPolicy(static_cast<size_t>(num_states()), 0) : std::move(start);
  for (res.iterations = 1; res.iterations <= max_iterations; ++res.iterations) {
    res.q = evaluate(res.policy);
    // Keep the current action unless another is strictly better: guarantees termination.
    DeterministicPolicy next = res.policy;
    for (Index s = 0; s < num_states(); ++s) {
      Action cur = res.policy[static_cast<size_t>(s)];
      for (int a = 0; a < num_actions(); ++a)
        if (res.q(s, a) > res.q(s, next[static_cast<size_t>(s)]) + 1e-12 * (1.0 + std::abs(res.q(s, cur))))
          next[static_cast<size_t>(s)] = a;
    }
    if (next == res.policy) break;
    res.policy = std::move(next);
  }
  return res;
}

}  // namespace apibrm
