#include "core/svr/decomposition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/svr/kkt.h"
#include "core/svr/problem.h"
#include "core/svr/smo.h"

namespace apibrm::svr {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The violation of one multiplier's condition given its scaled gradient g (3.64): at 0 it needs
// g ≥ 0, at its bound g ≤ 0, free g = 0.
double viol(double x, double C, double g) {
  if (x <= 0.0) return std::max(0.0, -g);
  if (x >= C) return std::max(0.0, g);
  return std::abs(g);
}
}  // namespace

DecompositionSvr::DecompositionSvr(const SampleKernel& kernel, ProblemSettings problem, DecompositionSettings settings)
    : kernel_(kernel), p_(problem), o_(settings) {
  p_.validate();
  o_.validate();
}

Index DecompositionSvr::append(SampleId id, double target, double bias_coef, double box) {
  if (pos_.count(id)) throw std::logic_error("svr: sample id " + std::to_string(id) + " is already in the solver");
  check_sample_data(target, bias_coef, box);
  const Index p = size();
  id_.push_back(id);
  r_.push_back(target);
  c_.push_back(bias_coef);
  C_.push_back(box);
  beta_.push_back(0.0);
  f_.push_back(0.0);
  stale_.push_back(1);
  pos_.emplace(id, p);
  return p;
}

void DecompositionSvr::add(SampleId id, double target, double bias_coef, double box) { append(id, target, bias_coef, box); }

void DecompositionSvr::erase_position(Index p) {
  const Index last = size() - 1;
  pos_.erase(id_[p]);
  if (p != last) {
    id_[p] = id_[last];
    r_[p] = r_[last];
    c_[p] = c_[last];
    C_[p] = C_[last];
    beta_[p] = beta_[last];
    f_[p] = f_[last];
    stale_[p] = stale_[last];
    pos_[id_[p]] = p;
  }
  for (auto* v : {&r_, &c_, &C_, &beta_, &f_}) v->pop_back();
  id_.pop_back();
  stale_.pop_back();
}

void DecompositionSvr::apply_delta(const std::vector<Index>& ps, const Vector& delta) {
  if (ps.empty()) return;
  std::vector<SampleId> cs;
  for (size_t j = 0; j < ps.size(); ++j) {
    beta_[ps[j]] += delta(static_cast<Index>(j));
    cs.push_back(id_[ps[j]]);
  }
  std::vector<double> df(id_.size());
  kernel_.combine(cs, delta, id_, df.data());
  for (size_t t = 0; t < df.size(); ++t) f_[t] += df[t];
}

void DecompositionSvr::absorb(double rho) {
  if (!p_.use_bias || rho == 0.0) return;
  std::vector<Index> ps;
  std::vector<double> ds;
  auto take = [&](Index t) {
    // c_t Δβ_t of the sign of rho, within the box.
    const double room = rho > 0 ? c_[t] * (C_[t] - beta_[t]) : c_[t] * (C_[t] + beta_[t]);
    if (room <= 0.0) return;
    const double move = rho > 0 ? std::min(rho, room) : -std::min(-rho, room);
    ps.push_back(t);
    ds.push_back(move / c_[t]);
    rho -= move;
  };
  for (Index t = 0; t < size() && rho != 0.0; ++t)
    if (stale_[t]) take(t);
  for (Index t = 0; t < size() && rho != 0.0; ++t)
    if (!stale_[t]) take(t);
  if (rho != 0.0) throw InputError("svr: the samples' boxes cannot restore the equality constraint sum c_t beta_t = 0");
  apply_delta(ps, Eigen::Map<const Vector>(ds.data(), static_cast<Index>(ds.size())));
}

Index DecompositionSvr::position(SampleId id) const {
  const auto it = pos_.find(id);
  if (it == pos_.end()) throw std::out_of_range("svr: unknown sample id " + std::to_string(id));
  return it->second;
}

double DecompositionSvr::take_out(Index p) {
  const double rho = c_[p] * beta_[p];
  if (beta_[p] != 0.0) apply_delta({p}, Vector::Constant(1, -beta_[p]));
  erase_position(p);
  return rho;
}

void DecompositionSvr::remove(SampleId id) { absorb(take_out(position(id))); }

void DecompositionSvr::update_bound(SampleId id, double box) {
  const Index p = position(id);
  require(box > 0.0 && std::isfinite(box), "svr.C", box, "> 0");
  C_[p] = box;
  const double clipped = std::clamp(beta_[p], -box, box);
  if (clipped == beta_[p]) return;
  const double rho = c_[p] * (beta_[p] - clipped);
  apply_delta({p}, Vector::Constant(1, clipped - beta_[p]));
  beta_[p] = clipped;  // exactly on the bound
  absorb(rho);
}

void DecompositionSvr::replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) {
  const double rho = take_out(position(old_id));
  append(new_id, target, bias_coef, box);
  absorb(rho);  // the new sample first
}

void DecompositionSvr::refresh_stale() {
  std::vector<SampleId> stale, sv;
  std::vector<Index> stale_p;
  std::vector<double> b;
  for (Index t = 0; t < size(); ++t) {
    if (stale_[t]) {
      stale.push_back(id_[t]);
      stale_p.push_back(t);
    }
    if (beta_[t] != 0.0) {
      sv.push_back(id_[t]);
      b.push_back(beta_[t]);
    }
  }
  if (stale.empty()) return;
  std::vector<double> f(stale.size(), 0.0);
  if (!sv.empty()) kernel_.combine(sv, Eigen::Map<const Vector>(b.data(), static_cast<Index>(b.size())), stale, f.data());
  for (size_t k = 0; k < stale.size(); ++k) {
    f_[stale_p[k]] = f[k];
    stale_[stale_p[k]] = 0;
  }
}

DecompositionSvr::Extremes DecompositionSvr::extremes() const {
  Extremes e{-kInf, kInf};
  for (Index t = 0; t < size(); ++t) {
    const double a = va(t), s = vs(t), bt = beta_[t];
    if (bt < C_[t]) e.m = std::max(e.m, a);   // α_t can grow
    if (bt < 0.0) e.m = std::max(e.m, s);     // α*_t can shrink
    if (bt > 0.0) e.M = std::min(e.M, a);     // α_t can shrink
    if (bt > -C_[t]) e.M = std::min(e.M, s);  // α*_t can grow
  }
  return e;
}

double DecompositionSvr::violation(Index t, double b) const {
  const double bt = beta_[t];
  return std::max(viol(std::max(bt, 0.0), C_[t], b - va(t)), viol(std::max(-bt, 0.0), C_[t], vs(t) - b));
}

double DecompositionSvr::gap(const Extremes& e) const {
  if (size() == 0) return 0.0;
  if (p_.use_bias) return std::max(0.0, e.m - e.M);
  double worst = 0.0;
  for (Index t = 0; t < size(); ++t) worst = std::max(worst, violation(t, 0.0));
  return worst;
}

std::vector<Index> DecompositionSvr::working_set(const Extremes& e) const {
  const double b = p_.use_bias ? 0.5 * (e.m + e.M) : 0.0;
  std::vector<std::pair<double, Index>> v;
  for (Index t = 0; t < size(); ++t) {
    const double x = violation(t, b);
    if (x > 0.25 * o_.tolerance) v.emplace_back(-x, t);
  }
  const size_t keep = std::min(v.size(), static_cast<size_t>(o_.max_working));
  std::partial_sort(v.begin(), v.begin() + static_cast<long>(keep), v.end());
  std::vector<Index> w;
  for (size_t k = 0; k < keep; ++k) w.push_back(v[k].second);
  std::sort(w.begin(), w.end());
  return w;
}

Index DecompositionSvr::solve_working_set(const std::vector<Index>& w) {
  const Index m = static_cast<Index>(w.size());
  std::vector<SampleId> ids;
  for (Index t : w) ids.push_back(id_[t]);
  Matrix k(m, m);
  kernel_.block(ids, ids, k.data());
  k = 0.5 * (k + k.transpose()).eval();
  Problem sub;
  sub.target.resize(m);
  sub.bias_coef.resize(m);
  sub.box.resize(m);
  sub.settings = p_;
  WarmStart start;
  start.beta.resize(m);
  for (Index i = 0; i < m; ++i) start.beta(i) = beta_[w[i]];
  start.f = k * start.beta;
  for (Index i = 0; i < m; ++i) {
    const Index t = w[i];
    sub.target(i) = r_[t] - (f_[t] - start.f(i));  // the fixed samples' part of f moves into r
    sub.bias_coef(i) = c_[t];
    sub.box(i) = C_[t];
  }
  SmoSettings so;
  so.tolerance = 0.5 * o_.tolerance;
  const Solution sol = solve_smo(DenseKernelMatrix(std::move(k)), sub, so, &start);
  std::vector<Index> moved;
  std::vector<double> delta;
  for (Index i = 0; i < m; ++i)
    if (sol.beta(i) != start.beta(i)) {
      moved.push_back(w[i]);
      delta.push_back(sol.beta(i) - start.beta(i));
    }
  apply_delta(moved, Eigen::Map<const Vector>(delta.data(), static_cast<Index>(delta.size())));
  for (Index i = 0; i < m; ++i) beta_[w[i]] = sol.beta(i);  // exactly the subproblem's (bounds included)
  return static_cast<Index>(moved.size());
}

void DecompositionSvr::settle() {
  refresh_stale();
  status_ = Status::converged;
  for (long round = 0;; ++round) {
    const Extremes e = extremes();
    if (gap(e) < o_.tolerance) break;
    if (round == o_.max_rounds) {
      status_ = Status::max_iter;
      break;
    }
    const std::vector<Index> w = working_set(e);
    ++rounds_;
    const Index moved = w.empty() ? 0 : solve_working_set(w);
    if (moved == 0) {
      status_ = Status::numerical_failure;  // a violator that the subproblem cannot move
      break;
    }
  }
  b_ = compute_bias();
}

Index DecompositionSvr::repair() {
  const std::vector<double> before = beta_;
  for (auto& s : stale_) s = 1;
  refresh_stale();
  settle();
  Index moved = 0;
  for (size_t t = 0; t < beta_.size(); ++t) moved += beta_[t] != before[t];
  return moved;
}

void DecompositionSvr::load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef,
                            const Vector& box, const Vector& beta, double b) {
  if (size() != 0) throw std::logic_error("svr: load() needs an empty solver");
  const Index n = static_cast<Index>(ids.size());
  if (target.size() != n || bias_coef.size() != n || box.size() != n || beta.size() != n)
    throw std::logic_error("svr: load() got vectors of different sizes");
  for (Index t = 0; t < n; ++t) {
    if (!(std::abs(beta(t)) <= box(t))) throw std::logic_error("svr: load() got a multiplier outside its box");
    beta_[append(ids[static_cast<size_t>(t)], target(t), bias_coef(t), box(t))] = beta(t);
  }
  b_ = b;
  settle();
}

double DecompositionSvr::compute_bias() const {
  if (!p_.use_bias) return 0.0;
  double sum = 0.0, lo = -kInf, hi = kInf;
  long free = 0;
  for (Index t = 0; t < size(); ++t) {
    const double a = va(t), s = vs(t), bt = beta_[t], C = C_[t];
    // α_t = max(β, 0): at 0 → b ≥ va, at C → b ≤ va, free → b = va; α*_t likewise with vs reversed.
    if (bt <= 0.0) lo = std::max(lo, a);
    else if (bt >= C) hi = std::min(hi, a);
    else { sum += a; ++free; }
    if (bt >= 0.0) hi = std::min(hi, s);
    else if (bt <= -C) lo = std::max(lo, s);
    else { sum += s; ++free; }
  }
  if (free > 0) return sum / static_cast<double>(free);
  if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
  return std::isfinite(lo) ? lo : (std::isfinite(hi) ? hi : 0.0);
}

Vector DecompositionSvr::betas() const { return Eigen::Map<const Vector>(beta_.data(), size()); }

double DecompositionSvr::margin(SampleId id) const {
  const Index t = position(id);
  return f_[t] + c_[t] * b_ - r_[t];
}

Info DecompositionSvr::info() const {
  Info in;
  in.status = status_;
  in.iterations = rounds_;
  double l1 = 0.0, rb = 0.0, fb = 0.0;
  for (Index t = 0; t < size(); ++t) {
    const double bt = beta_[t];
    l1 += std::abs(bt);
    rb += r_[t] * bt;
    fb += f_[t] * bt;
    in.kkt_violation = std::max(in.kkt_violation, violation(t, b_));
    if (bt == 0.0) ++in.n_remaining;
    else if (std::abs(bt) >= C_[t] * (1.0 - 1e-12)) ++in.n_error;
    else ++in.n_margin;
  }
  in.objective = 0.5 * fb + p_.epsilon * l1 - rb;
  in.dual_gap = gap(extremes());
  return in;
}

std::size_t DecompositionSvr::memory_bytes() const {
  return id_.capacity() * sizeof(SampleId) + 6 * r_.capacity() * sizeof(double) + stale_.capacity() +
         pos_.size() * (sizeof(SampleId) + sizeof(Index) + 2 * sizeof(void*));
}

}  // namespace apibrm::svr
