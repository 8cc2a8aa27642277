#include "core/rl/baselines/online_lspi.h"

#include <cmath>

#include "core/error.h"

namespace apibrm {

OnlineLspi::OnlineLspi(LinearBasis basis, double gamma, double lambda) : basis_(std::move(basis)), gamma_(gamma) {
  require(lambda > 0 && std::isfinite(lambda), "lspi.lambda", lambda, "> 0 for online LSPI (A starts at lambda I)");
  const Index r = basis_.size();
  a_inv_ = Matrix::Identity(r, r) / lambda;
  b_ = Vector::Zero(r);
  q_ = std::make_shared<LinearQFunction>(basis_, Vector::Zero(r));
}

void OnlineLspi::observe(const Transition& t, Rng&) {
  const Vector u = basis_.features(t.state, t.action);
  Vector v = u;
  if (!t.terminal) v -= gamma_ * basis_.features(t.next_state, q_->greedy_action(t.next_state));
  // (A + u vᵀ)⁻¹ = A⁻¹ − (A⁻¹u)(vᵀA⁻¹) / (1 + vᵀA⁻¹u)
  const Vector au = a_inv_ * u;
  const Vector va = a_inv_.transpose() * v;
  const double den = 1.0 + v.dot(au);
  if (std::abs(den) < 1e-12) throw InputError("online LSPI: a singular rank-one update (1 + vᵀA⁻¹u = " + std::to_string(den) + ")");
  a_inv_.noalias() -= (au / den) * va.transpose();
  b_ += t.reward * u;
}

void OnlineLspi::improve() { q_ = std::make_shared<LinearQFunction>(basis_, a_inv_ * b_); }

}  // namespace apibrm
