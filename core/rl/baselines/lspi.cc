#include "core/rl/baselines/lspi.h"

#include <cmath>

#include <Eigen/QR>

#include "core/error.h"

namespace apibrm {

void LspiSettings::validate() const {
  require(lambda >= 0 && std::isfinite(lambda), "lspi.lambda", lambda, ">= 0");
  require(max_iterations >= 1 && max_iterations <= 10000, "lspi.iterations", max_iterations, "in [1, 10000]");
  require(tolerance >= 0 && std::isfinite(tolerance), "lspi.tolerance", tolerance, ">= 0");
}

namespace {

// The state functions of every transition's state (F) and next state (G), one row each: they do
// not change between iterations, only the next actions do.
struct BasisRows {
  Matrix F, G;
};

BasisRows basis_rows(const Dataset& data, const StateBasis& basis) {
  const Index n = static_cast<Index>(data.size()), m = basis.size();
  BasisRows r{Matrix(n, m), Matrix::Zero(n, m)};
  for (Index t = 0; t < n; ++t) {
    const Transition& tr = data[static_cast<size_t>(t)];
    r.F.row(t) = basis.values(tr.state).transpose();
    if (!tr.terminal) r.G.row(t) = basis.values(tr.next_state).transpose();
  }
  return r;
}

// One evaluation: A and b of the header, accumulated block by block (φ_t lives in block a_t).
Vector evaluate(const Dataset& data, const BasisRows& rows, int num_actions, double gamma, const std::vector<Action>& next,
                const LspiSettings& s) {
  const Index m = rows.F.cols(), r = m * num_actions;
  Matrix A = s.lambda * Matrix::Identity(r, r);
  Vector b = Vector::Zero(r);
  for (Index t = 0; t < rows.F.rows(); ++t) {
    const Transition& tr = data[static_cast<size_t>(t)];
    const Index a = static_cast<Index>(tr.action) * m, a2 = static_cast<Index>(next[static_cast<size_t>(t)]) * m;
    const auto f = rows.F.row(t).transpose();
    const auto g = rows.G.row(t).transpose();  // zero at a terminal transition
    A.block(a, a, m, m).noalias() += f * f.transpose();
    A.block(a, a2, m, m).noalias() -= gamma * f * g.transpose();
    b.segment(a, m) += tr.reward * f;
    if (s.fit == LinearFit::bellman_residual) {
      A.block(a2, a, m, m).noalias() -= gamma * g * f.transpose();
      A.block(a2, a2, m, m).noalias() += gamma * gamma * g * g.transpose();
      b.segment(a2, m) -= gamma * tr.reward * g;
    }
  }
  return Eigen::CompleteOrthogonalDecomposition<Matrix>(A).solve(b);
}

// The greedy actions of Q = φᵀ w at every next state, ties to the lowest index.
std::vector<Action> greedy_next(const BasisRows& rows, const Vector& w, int num_actions) {
  const Index m = rows.G.cols();
  const Matrix q = rows.G * w.reshaped(m, num_actions);  // n × |A|
  std::vector<Action> next(static_cast<size_t>(q.rows()));
  for (Index t = 0; t < q.rows(); ++t) next[static_cast<size_t>(t)] = QFunction::argmax_lowest(q.row(t).transpose());
  return next;
}

}  // namespace

LspiResult lspi(const Dataset& data, const LinearBasis& basis, double gamma, const LspiSettings& settings) {
  settings.validate();
  if (data.empty()) throw InputError("lspi: the data set is empty");
  for (const Transition& t : data)
    if (t.action < 0 || t.action >= basis.num_actions()) throw InputError("lspi: action " + std::to_string(t.action) + " out of range");
  const BasisRows rows = basis_rows(data, basis.state_basis());
  LspiResult res;
  Vector w = Vector::Zero(basis.size());
  std::vector<Action> next = greedy_next(rows, w, basis.num_actions());
  for (int k = 1;; ++k) {
    const Vector w_new = evaluate(data, rows, basis.num_actions(), gamma, next, settings);
    std::vector<Action> next_new = greedy_next(rows, w_new, basis.num_actions());
    LspiIteration it{k, (w_new - w).norm(), 0};
    for (size_t t = 0; t < next.size(); ++t) it.policy_changes += next[t] != next_new[t];
    res.iterations.push_back(it);
    w = w_new;
    next.swap(next_new);
    if (it.policy_changes == 0) res.stop = "policy unchanged";
    else if (it.weight_change <= settings.tolerance) res.stop = "weight change <= tolerance";
    else if (k == settings.max_iterations) res.stop = "iteration cap";
    if (!res.stop.empty()) break;
  }
  res.q = std::make_shared<LinearQFunction>(basis, w);
  return res;
}

}  // namespace apibrm
