#include "core/names.h"
#include "core/svr/kkt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace apibrm::svr {

namespace {
constexpr NameTable<Status, 3> kStatuses{{{Status::converged, "converged"}, {Status::max_iter, "max_iter"}, {Status::numerical_failure, "numerical_failure"}}};
}  // namespace

std::string to_string(Status s) { return name_of(kStatuses, s); }

namespace {
Vector kernel_times(const KernelMatrix& k, const Eigen::Ref<const Vector>& beta) {
  const Index n = k.size();
  Vector f = Vector::Zero(n);
  std::vector<double> row(static_cast<size_t>(n));
  for (Index p = 0; p < n; ++p) {
    if (beta(p) == 0.0) continue;
    const double* r = k.stored_row(p);
    if (!r) {
      k.compute_row(p, row.data());
      r = row.data();
    }
    f += beta(p) * Eigen::Map<const Vector>(r, n);
  }
  return f;
}
}  // namespace

void PairGap::add(double r, double f, double c, double C, double beta, double epsilon) {
  const double bt = std::clamp(beta, -C, C);
  const double alpha = std::max(bt, 0.0), alpha_star = std::max(-bt, 0.0);
  const double va = (r - f - epsilon) / c;  // α_t's value of b
  const double vs = (r - f + epsilon) / c;  // α*_t's value of b
  if (alpha < C) m_up_ = std::max(m_up_, va);
  if (alpha_star > 0) m_up_ = std::max(m_up_, vs);
  if (alpha > 0) m_low_ = std::min(m_low_, va);
  if (alpha_star < C) m_low_ = std::min(m_low_, vs);
}

Vector margin(const KernelMatrix& k, const Problem& p, const Eigen::Ref<const Vector>& beta, double b) {
  return kernel_times(k, beta) + b * p.bias_coef - p.target;
}

double objective(const KernelMatrix& k, const Problem& p, const Eigen::Ref<const Vector>& beta) {
  const Vector f = kernel_times(k, beta);
  return 0.5 * beta.dot(f) + p.settings.epsilon * beta.cwiseAbs().sum() - p.target.dot(beta);
}

std::vector<SvSet> classify(const Problem& p, const Eigen::Ref<const Vector>& beta, double rel_tol) {
  std::vector<SvSet> sets(static_cast<size_t>(beta.size()));
  for (Index t = 0; t < beta.size(); ++t) {
    const double a = std::abs(beta(t));
    if (a == 0.0)
      sets[static_cast<size_t>(t)] = SvSet::remaining;
    else if (a >= p.box(t) * (1.0 - rel_tol))
      sets[static_cast<size_t>(t)] = SvSet::error;
    else
      sets[static_cast<size_t>(t)] = SvSet::margin;
  }
  return sets;
}

KktReport check_kkt(const KernelMatrix& k, const Problem& p, const Eigen::Ref<const Vector>& beta, double b) {
  KktReport rep;
  const Index n = p.size();
  const Vector f = kernel_times(k, beta);
  rep.objective = 0.5 * beta.dot(f) + p.settings.epsilon * beta.cwiseAbs().sum() - p.target.dot(beta);
  // In units of b: v_t^± = (r_t − f_t ∓ ε) / c_t. Stationarity of α_t (resp. α*_t) says
  // b = v_t^- (resp. v_t^+) when free, b ≥ v^- at α_t = 0 ... (eq. 3.64 rewritten).
  PairGap pair;
  for (Index t = 0; t < n; ++t) {
    const double c = p.bias_coef(t), C = p.box(t);
    const double bt = std::clamp(beta(t), -C, C);
    const double alpha = std::max(bt, 0.0), alpha_star = std::max(-bt, 0.0);
    const double va = (p.target(t) - f(t) - p.settings.epsilon) / c;  // α_t's value of b
    const double vs = (p.target(t) - f(t) + p.settings.epsilon) / c;  // α*_t's value of b
    const double bb = p.settings.use_bias ? b : 0.0;
    // α_t: gradient (scaled) is bb − va; at 0 needs ≥ 0, at C needs ≤ 0, free needs = 0.
    auto viol = [&](double x, double g) {
      if (x <= 0.0) return std::max(0.0, -g);
      if (x >= C) return std::max(0.0, g);
      return std::abs(g);
    };
    rep.max_violation = std::max({rep.max_violation, viol(alpha, bb - va), viol(alpha_star, vs - bb)});
    pair.add(p.target(t), f(t), c, C, beta(t), p.settings.epsilon);
    rep.box = std::max(rep.box, std::abs(beta(t)) - C);
  }
  if (p.settings.use_bias) {
    rep.dual_gap = pair.gap();
    rep.equality = std::abs(p.bias_coef.dot(beta));
  } else {
    rep.dual_gap = rep.max_violation;
  }
  return rep;
}

}  // namespace apibrm::svr
