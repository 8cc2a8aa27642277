#include "core/svr/incremental.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/svr/kkt.h"
#include "core/parallel.h"

namespace apibrm::svr {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// |γ_i| below this (relative to the kernel scale) means "this margin does not move".
constexpr double kFlat = 1e-9;
}  // namespace

IncrementalSvr::IncrementalSvr(const SampleKernel& kernel, ProblemSettings problem, IncrementalSettings settings)
    : kernel_(kernel), p_(problem), o_(settings), off_(problem.use_bias ? 1 : 0) {
  p_.validate();
  o_.validate();
}

void IncrementalSvr::r_reserve(Index m) {
  if (Rbuf_.rows() >= m) return;
  const Index cap = std::max<Index>(m, std::max<Index>(16, Rbuf_.rows() * 3 / 2));
  Matrix grown(cap, cap);
  grown.topLeftCorner(rn_, rn_) = R();
  Rbuf_.swap(grown);
}

void IncrementalSvr::ensure_capacity(Index rows, Index cols) {
  if (scol_.rows() >= rows && scol_.cols() >= cols) return;
  // Grow each dimension only when it is too small, geometrically.
  const Index nr = scol_.rows() >= rows ? scol_.rows() : std::max<Index>(rows, std::max<Index>(16, scol_.rows() * 3 / 2));
  const Index nc = scol_.cols() >= cols ? scol_.cols() : std::max<Index>(cols, std::max<Index>(8, scol_.cols() * 3 / 2));
  Matrix grown(nr, nc);
  // Copy what the old storage holds: a just-appended sample's row is not in it yet.
  const Index s = std::min<Index>(static_cast<Index>(s_pos_.size()), scol_.cols());
  const Index r = std::min<Index>(size(), scol_.rows());
  grown.topLeftCorner(r, s) = scol_.topLeftCorner(r, s);
  scol_.swap(grown);
}

void IncrementalSvr::column_of(Index p, Vector& out) {
  const SampleId id = id_[static_cast<size_t>(p)];
  if (const std::vector<double>* c = cached(id)) {
    out = Eigen::Map<const Vector>(c->data(), static_cast<Index>(c->size()));
    return;
  }
  out.resize(size());
  kernel_.column(id, id_, out.data());
  cache_put(id, out);
}

const std::vector<double>* IncrementalSvr::cached(SampleId id) {
  auto it = cache_index_.find(id);
  if (it == cache_index_.end()) {
    ++cache_misses_;
    return nullptr;
  }
  ++cache_hits_;
  cache_.splice(cache_.begin(), cache_, it->second);
  return &it->second->second;
}

void IncrementalSvr::cache_put(SampleId id, const Eigen::Ref<const Vector>& col) {
  if (o_.cache_bytes < sizeof(double) * static_cast<std::size_t>(col.size())) return;
  std::vector<double> v(col.data(), col.data() + col.size());
  auto it = cache_index_.find(id);
  if (it != cache_index_.end()) {
    it->second->second = std::move(v);
    cache_.splice(cache_.begin(), cache_, it->second);
    return;
  }
  cache_.emplace_front(id, std::move(v));
  cache_index_[id] = cache_.begin();
  const std::size_t per = sizeof(double) * static_cast<std::size_t>(std::max<Index>(1, size()));
  while (cache_.size() * per > o_.cache_bytes) {
    cache_index_.erase(cache_.back().first);
    cache_.pop_back();
  }
}

Index IncrementalSvr::append(SampleId id, double target, double bias_coef, double box) {
  check_sample_data(target, bias_coef, box);
  if (pos_.count(id)) throw std::logic_error("IncrementalSvr::add: sample id " + std::to_string(id) + " is already present");
  const Index p = size();
  id_.push_back(id);
  r_.push_back(target);
  c_.push_back(bias_coef);
  C_.push_back(box);
  beta_.push_back(0.0);
  h_.push_back(0.0);
  set_.push_back(kMoving);
  side_.push_back(0);
  s_index_.push_back(-1);
  pos_[id] = p;
  for (auto& [cid, col] : cache_) col.push_back(kernel_.entry(id, cid));  // keep cached columns exact
  return p;
}

void IncrementalSvr::add(SampleId id, double target, double bias_coef, double box) {
  const Index pc = append(id, target, bias_coef, box);
  ++operations_;
  Vector kc;
  column_of(pc, kc);
  // New row of the stored S columns.
  ensure_capacity(size(), static_cast<Index>(s_pos_.size()));
  for (size_t j = 0; j < s_pos_.size(); ++j) scol_(pc, static_cast<Index>(j)) = kc(s_pos_[j]);
  // h_c = Σ_j β_j K̃_cj + c_c b − r_c.
  double f = 0.0;
  for (Index t = 0; t < pc; ++t) f += beta_[static_cast<size_t>(t)] * kc(t);
  h_[static_cast<size_t>(pc)] = f + (p_.use_bias ? bias_coef * b_ : 0.0) - target;
  drive(pc, Mode::add, kc);
}

void IncrementalSvr::remove(SampleId id) {
  const Index pc = position(id, "remove");
  ++operations_;
  Vector kc;
  if (set_[static_cast<size_t>(pc)] == kMargin) {
    const Index j = s_index_[static_cast<size_t>(pc)];
    kc = scol_.col(j).head(size());
    s_erase(j);
  } else if (beta_[static_cast<size_t>(pc)] != 0.0) {
    column_of(pc, kc);
  }
  set_[static_cast<size_t>(pc)] = kMoving;
  if (beta_[static_cast<size_t>(pc)] != 0.0) drive(pc, Mode::remove, kc);
  erase_position(pc);
}

void IncrementalSvr::update_target(SampleId id, double target) {
  const Index p = position(id, "update_target");
  const double c = c_[static_cast<size_t>(p)], C = C_[static_cast<size_t>(p)];
  remove(id);
  add(id, target, c, C);
}

void IncrementalSvr::update_bound(SampleId id, double box) {
  const Index p = position(id, "update_bound");
  const double r = r_[static_cast<size_t>(p)], c = c_[static_cast<size_t>(p)];
  remove(id);
  add(id, r, c, box);
}

void IncrementalSvr::replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) {
  remove(old_id);
  add(new_id, target, bias_coef, box);
}

// Moves β of the sample at position pc: towards KKT (add) or towards 0 (remove), one segment of
// the piecewise-linear path at a time (§3.12): sensitivities, the first event, the step, the
// migration of the sample the event concerns.
void IncrementalSvr::drive(Index pc, Mode mode, const Vector& kc) {
  const auto P = static_cast<size_t>(pc);
  if (mode == Mode::add && std::abs(h_[P]) <= p_.epsilon) {
    set_[P] = kRemaining;
    return;
  }
  const double q = mode == Mode::add ? (h_[P] > 0 ? -1.0 : 1.0) : (beta_[P] > 0 ? -1.0 : 1.0);
  Path path{pc, mode, q, std::max(1.0, std::abs(kc(pc))), kc, Vector(size()), Vector(),
            std::vector<char>(static_cast<size_t>(size()), 0)};
  const long limit = o_.max_path_steps > 0 ? o_.max_path_steps : 100000 + 20 * static_cast<long>(size());
  for (long guard = 0; guard < limit; ++guard) {
    sensitivities(path);
    const NextEvent e = next_event(path);
    if (e.kind == Event::none || !std::isfinite(e.lambda)) {
      status_ = Status::numerical_failure;
      settle(P, mode);
      return;
    }
    ++steps_;
    if (e.lambda == 0.0) ++zero_steps_;
    apply_step(path, q * e.lambda);
    if (migrate(path, e)) return;
  }
  status_ = Status::max_iter;
  settle(P, mode);
}

// An operation stopped before its end (numerical failure or the iteration limit): an added sample
// leaves the transient moving state for R (β = 0) or E; a removed one is erased by remove().
void IncrementalSvr::settle(std::size_t p, Mode mode) {
  if (mode == Mode::add) set_[p] = beta_[p] == 0.0 ? kRemaining : kError;
}

Index IncrementalSvr::position(SampleId id, const char* operation) const {
  const auto it = pos_.find(id);
  if (it == pos_.end())
    throw std::out_of_range(std::string("IncrementalSvr::") + operation + ": no sample with id " + std::to_string(id));
  return it->second;
}

void IncrementalSvr::NextEvent::offer(double l, Event k, Index w, Index position) {
  l = std::max(0.0, l);
  if (l < lambda || (l == lambda && position < rank)) {
    lambda = l;
    kind = k;
    who = w;
    rank = position;
  }
}

// γ(i) = ∂h_i/∂β_c and bh = ∂(b, β_S)/∂β_c = −R [c_c; K̃_Sc] for the current S (eq. 3.90).
void IncrementalSvr::sensitivities(Path& path) {
  const Index n = size(), s = static_cast<Index>(s_pos_.size());
  path.b_only = p_.use_bias && s == 0;
  if (path.b_only) {
    for (Index i = 0; i < n; ++i) path.gamma(i) = c_[static_cast<size_t>(i)];
    return;
  }
  Vector rhs(off_ + s);
  if (off_) rhs(0) = c_[static_cast<size_t>(path.pc)];
  for (Index j = 0; j < s; ++j) rhs(off_ + j) = path.kc(s_pos_[static_cast<size_t>(j)]);
  path.bh.noalias() = -(R() * rhs);
  // γ = K̃_ic + K̃_iS β̂_S, in blocks of rows on every core: each block is Eigen's product on those
  // rows, which gives every row the bits of the whole product (the same column order), so γ does
  // not depend on the thread count. This product is the add's cost: one pass over n × |S|.
  constexpr Index kRows = 2048;
  const auto bh = path.bh.tail(s);
  parallel_for((n + kRows - 1) / kRows, [&](long block) {
    const Index r0 = static_cast<Index>(block) * kRows, len = std::min(kRows, n - r0);
    path.gamma.segment(r0, len).noalias() = path.kc.segment(r0, len) + scol_.block(r0, 0, len, s) * bh;
  });
  if (off_) path.gamma += path.bh(0) * Eigen::Map<const Vector>(c_.data(), n);
  for (Index j = 0; j < s; ++j) path.gamma(s_pos_[static_cast<size_t>(j)]) = 0.0;
}

// The smallest step at which a sample changes set: c reaching the tube, its bound or 0; a member
// of S reaching its bound (→ E) or 0 (→ R); a sample of E or R reaching the tube (→ S).
IncrementalSvr::NextEvent IncrementalSvr::next_event(const Path& path) const {
  const auto P = static_cast<size_t>(path.pc);
  const double eps = p_.epsilon, q = path.q;
  NextEvent e;
  if (path.mode == Mode::add && path.gamma(path.pc) > kFlat * path.scale)
    e.offer((std::abs(h_[P]) - eps) / path.gamma(path.pc), Event::c_margin, path.pc, -1);
  if (!path.b_only) {
    if (path.mode == Mode::add) e.offer(C_[P] - q * beta_[P], Event::c_bound, path.pc, -1);
    else e.offer(std::abs(beta_[P]), Event::c_zero, path.pc, -1);
    for (Index j = 0; j < static_cast<Index>(s_pos_.size()); ++j) {
      const auto p = static_cast<size_t>(s_pos_[static_cast<size_t>(j)]);
      const double d = q * path.bh(off_ + j), side = side_[p];  // side: the allowed sign of β_p
      if (d * side > 0) e.offer((C_[p] - side * beta_[p]) / std::abs(d), Event::s_to_e, j, static_cast<Index>(p));
      else if (d * side < 0) e.offer(side * beta_[p] / std::abs(d), Event::s_to_r, j, static_cast<Index>(p));
    }
  }
  for (Index i = 0; i < size(); ++i) {
    const auto I = static_cast<size_t>(i);
    if (i == path.pc || set_[I] == kMargin || path.dependent[I]) continue;
    const double g = q * path.gamma(i);
    if (std::abs(g) <= kFlat * path.scale) continue;
    const double hi = h_[I];
    if (set_[I] == kError) {
      if (beta_[I] > 0 && g > 0) e.offer((-eps - hi) / g, Event::to_s, i, i);
      else if (beta_[I] < 0 && g < 0) e.offer((hi - eps) / -g, Event::to_s, i, i);
    } else {
      e.offer(g > 0 ? (eps - hi) / g : (hi + eps) / -g, Event::to_s, i, i);
    }
  }
  return e;
}

// β_c, β_S and b move by the step along the sensitivities, and every margin h with them.
void IncrementalSvr::apply_step(const Path& path, double step) {
  if (path.b_only) {
    b_ += step;
  } else {
    beta_[static_cast<size_t>(path.pc)] += step;
    for (Index j = 0; j < static_cast<Index>(s_pos_.size()); ++j)
      beta_[static_cast<size_t>(s_pos_[static_cast<size_t>(j)])] += path.bh(off_ + j) * step;
    if (off_) b_ += path.bh(0) * step;
  }
  for (Index i = 0; i < size(); ++i) h_[static_cast<size_t>(i)] += path.gamma(i) * step;
}

bool IncrementalSvr::migrate(Path& path, const NextEvent& e) {
  const auto P = static_cast<size_t>(path.pc);
  const double q = path.q;
  switch (e.kind) {
    case Event::c_margin:
      h_[P] = -q * p_.epsilon;  // β_c moved with sign q, so it sits on the side h = −q ε
      if (beta_[P] == 0.0) {
        set_[P] = kRemaining;  // b alone brought it into the tube
      } else {
        set_[P] = kMargin;  // possibly the first member of S (b-only step after S emptied)
        if (!s_insert(path.pc, path.kc, q)) set_[P] = kError, status_ = Status::numerical_failure;
      }
      return true;
    case Event::c_bound:
      beta_[P] = q * C_[P];
      set_[P] = kError;
      return true;
    case Event::c_zero:
      beta_[P] = 0.0;
      return true;
    case Event::s_to_e:
    case Event::s_to_r: {
      const auto Pp = static_cast<size_t>(s_pos_[static_cast<size_t>(e.who)]);
      beta_[Pp] = e.kind == Event::s_to_e ? side_[Pp] * C_[Pp] : 0.0;
      set_[Pp] = e.kind == Event::s_to_e ? kError : kRemaining;
      s_erase(e.who);
      return false;
    }
    case Event::to_s: {
      const auto W = static_cast<size_t>(e.who);
      // From E: keeps the sign of β = ±C. From R: a margin rising to +ε takes β ≤ 0, one falling to −ε β ≥ 0.
      const double side = set_[W] == kError ? (beta_[W] > 0 ? 1.0 : -1.0) : (q * path.gamma(e.who) > 0 ? -1.0 : 1.0);
      Vector kp;
      column_of(e.who, kp);
      const signed char before = set_[W];
      set_[W] = kMargin;
      if (s_insert(e.who, kp, side)) {
        h_[W] = -side * p_.epsilon;
      } else {
        set_[W] = before;
        path.dependent[W] = 1;
      }
      return false;
    }
    case Event::none:
      break;
  }
  return false;
}

bool IncrementalSvr::s_insert(Index p, const Vector& kp, double side) {
  const Index s = static_cast<Index>(s_pos_.size());
  // Schur complement of p with respect to S: ≈ 0 means K̃_pp is spanned by S (and the bias).
  Vector v(off_ + s);
  if (off_) v(0) = c_[static_cast<size_t>(p)];
  for (Index j = 0; j < s; ++j) v(off_ + j) = kp(s_pos_[static_cast<size_t>(j)]);
  Vector mu;
  double gp = kp(p);
  if (!(off_ && s == 0)) {
    mu = -(R() * v);
    gp += v.dot(mu);
    if (!(gp > kFlat * std::max(1.0, std::abs(kp(p))))) return false;
  }
  side_[static_cast<size_t>(p)] = static_cast<signed char>(side);
  ensure_capacity(size(), s + 1);
  scol_.col(s).head(size()) = kp.head(size());
  // v = [c_p; K̃_Sp], μ = −R v, γ_p = K̃_pp + vᵀμ (3.98); R ← [[R, 0], [0, 0]] + [μ; 1][μ; 1]ᵀ / γ_p (3.97).
  s_pos_.push_back(p);
  s_index_[static_cast<size_t>(p)] = s;
  ++changes_since_refactor_;
  const bool first_with_bias = off_ && s == 0;
  if (first_with_bias) {
    refactor();
    return true;
  }
  const Index m = off_ + s;
  r_reserve(m + 1);
  Rbuf_.row(m).head(m + 1).setZero();
  Rbuf_.col(m).head(m + 1).setZero();
  rn_ = m + 1;
  Vector u(m + 1);
  u.head(m) = mu;
  u(m) = 1.0;
  R().noalias() += (u / gp) * u.transpose();
  if (changes_since_refactor_ >= o_.refactor_every) check_or_refactor();
  return true;
}

void IncrementalSvr::s_erase(Index j) {
  const Index s = static_cast<Index>(s_pos_.size());
  const Index last = s - 1;
  // Move member j to the end (in s_pos_, the stored columns and R), then drop it.
  if (j != last) {
    std::swap(s_pos_[static_cast<size_t>(j)], s_pos_[static_cast<size_t>(last)]);
    s_index_[static_cast<size_t>(s_pos_[static_cast<size_t>(j)])] = j;
    scol_.col(j).head(size()).swap(scol_.col(last).head(size()));
    R().row(off_ + j).swap(R().row(off_ + last));
    R().col(off_ + j).swap(R().col(off_ + last));
  }
  const Index leaving = s_pos_[static_cast<size_t>(last)];
  cache_put(id_[static_cast<size_t>(leaving)], scol_.col(last).head(size()));
  s_index_[static_cast<size_t>(leaving)] = -1;
  s_pos_.pop_back();
  ++changes_since_refactor_;
  const Index m = off_ + last;  // new size of R
  if (off_ && last == 0) {
    rn_ = 0;
    return;
  }
  // (3.96): R ← R_II − R_Ik R_kI / R_kk with k the last row/column.
  const double rkk = Rbuf_(m, m);
  const Vector col = Rbuf_.col(m).head(m) / rkk, row = Rbuf_.row(m).head(m).transpose();
  rn_ = m;
  R().noalias() -= col * row.transpose();
  if (changes_since_refactor_ >= o_.refactor_every) check_or_refactor();
}

// Every `refactor_every` changes of S: check ‖B R e_j − e_j‖ on four columns (O(|S|²)); refactorise
// when it exceeds 1e-9, and in any case every tenth check.
void IncrementalSvr::check_or_refactor() {
  ++checks_;
  const Index s = static_cast<Index>(s_pos_.size());
  const Index m = off_ + s;
  if (m == 0 || checks_ % 10 == 0) {
    refactor();
    return;
  }
  double worst = 0.0;
  for (Index k = 0; k < 4; ++k) {
    const Index j = (k * 7919 + checks_) % m;
    // (B R e_j): B = [[0, c_Sᵀ], [c_S, K̃_SS]].
    const Vector rj = R().col(j);
    Vector br(m);
    for (Index a = 0; a < s; ++a) {
      double v = off_ ? c_[static_cast<size_t>(s_pos_[static_cast<size_t>(a)])] * rj(0) : 0.0;
      for (Index b = 0; b < s; ++b) v += scol_(s_pos_[static_cast<size_t>(a)], b) * rj(off_ + b);
      br(off_ + a) = v;
    }
    if (off_) {
      double v = 0.0;
      for (Index b = 0; b < s; ++b) v += c_[static_cast<size_t>(s_pos_[static_cast<size_t>(b)])] * rj(1 + b);
      br(0) = v;
    }
    br(j) -= 1.0;
    worst = std::max(worst, br.cwiseAbs().maxCoeff());
  }
  if (worst > 1e-9) refactor();
  else changes_since_refactor_ = 0;
}

void IncrementalSvr::refactor() {
  changes_since_refactor_ = 0;
  const Index s = static_cast<Index>(s_pos_.size());
  if (off_ && s == 0) {
    rn_ = 0;
    return;
  }
  Matrix B = Matrix::Zero(off_ + s, off_ + s);
  for (Index j = 0; j < s; ++j) {
    if (off_) B(0, 1 + j) = B(1 + j, 0) = c_[static_cast<size_t>(s_pos_[static_cast<size_t>(j)])];
    for (Index k = 0; k < s; ++k) B(off_ + j, off_ + k) = scol_(s_pos_[static_cast<size_t>(j)], k);
  }
  Eigen::PartialPivLU<Matrix> lu(B);
  if (!(lu.rcond() > 1e-15)) status_ = Status::numerical_failure;
  r_reserve(off_ + s);
  rn_ = off_ + s;
  R() = lu.inverse();
}

void IncrementalSvr::erase_position(Index p) {
  const Index last = size() - 1;
  const SampleId gone = id_[static_cast<size_t>(p)];
  if (auto it = cache_index_.find(gone); it != cache_index_.end()) {
    cache_.erase(it->second);
    cache_index_.erase(it);
  }
  for (auto& [cid, col] : cache_) {
    col[static_cast<size_t>(p)] = col[static_cast<size_t>(last)];
    col.pop_back();
  }
  pos_.erase(gone);
  if (p != last) {
    const auto P = static_cast<size_t>(p), L = static_cast<size_t>(last);
    id_[P] = id_[L];
    r_[P] = r_[L];
    c_[P] = c_[L];
    C_[P] = C_[L];
    beta_[P] = beta_[L];
    h_[P] = h_[L];
    set_[P] = set_[L];
    side_[P] = side_[L];
    s_index_[P] = s_index_[L];
    if (s_index_[P] >= 0) s_pos_[static_cast<size_t>(s_index_[P])] = p;
    pos_[id_[P]] = p;
    const Index s = static_cast<Index>(s_pos_.size());
    if (s > 0) scol_.row(p).head(s) = scol_.row(last).head(s);
  }
  id_.pop_back();
  r_.pop_back();
  c_.pop_back();
  C_.pop_back();
  beta_.pop_back();
  h_.pop_back();
  set_.pop_back();
  side_.pop_back();
  s_index_.pop_back();
  if (size() == 0) {
    b_ = 0.0;
    rn_ = 0;
  }
}

double IncrementalSvr::violation(Index t) const {
  const auto T = static_cast<size_t>(t);
  const double h = h_[T], e = p_.epsilon, C = C_[T], bt = beta_[T];
  double v = 0.0;
  if (bt == 0.0) v = std::max(0.0, std::abs(h) - e);
  else if (bt >= C) v = std::max(0.0, h + e);
  else if (bt <= -C) v = std::max(0.0, e - h);
  else if (bt > 0) v = std::abs(h + e);
  else v = std::abs(h - e);
  return v / c_[T];
}

void IncrementalSvr::recompute_margins() {
  const Index n = size();
  // Exact margins: h = Σ_j β_j K̃(:, j) + c b − r over the non-zero β (S columns are stored).
  Vector f = Vector::Zero(n), col;
  for (Index j = 0; j < n; ++j) {
    const double bj = beta_[static_cast<size_t>(j)];
    if (bj == 0.0) continue;
    if (set_[static_cast<size_t>(j)] == kMargin) {
      f += bj * scol_.col(s_index_[static_cast<size_t>(j)]).head(n);
    } else {
      column_of(j, col);
      f += bj * col;
    }
  }
  for (Index t = 0; t < n; ++t)
    h_[static_cast<size_t>(t)] = f(t) + (p_.use_bias ? c_[static_cast<size_t>(t)] * b_ : 0.0) - r_[static_cast<size_t>(t)];
  refactor();
}

Index IncrementalSvr::repair() {
  const Index n = size();
  if (n == 0) return 0;
  recompute_margins();
  std::vector<SampleId> drifted;
  for (Index t = 0; t < n; ++t)
    if (violation(t) > o_.kkt_tolerance) drifted.push_back(id_[static_cast<size_t>(t)]);
  for (SampleId id : drifted) {
    const Index p = position(id, "repair");
    const double r = r_[static_cast<size_t>(p)], c = c_[static_cast<size_t>(p)], C = C_[static_cast<size_t>(p)];
    remove(id);
    add(id, r, c, C);
  }
  return static_cast<Index>(drifted.size());
}

void IncrementalSvr::load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef,
                          const Vector& box, const Vector& beta, double b) {
  if (size() != 0) throw std::logic_error("IncrementalSvr::load: the solver must be empty");
  const Index n = static_cast<Index>(ids.size());
  if (target.size() != n || bias_coef.size() != n || box.size() != n || beta.size() != n)
    throw std::logic_error("IncrementalSvr::load: needs one target, c, C and beta per id");
  for (Index t = 0; t < n; ++t) append(ids[static_cast<size_t>(t)], target(t), bias_coef(t), box(t));
  b_ = p_.use_bias ? b : 0.0;
  // Sets from β (bounds within a relative 1e-9), S columns for the margin set.
  for (Index t = 0; t < n; ++t) {
    const auto T = static_cast<size_t>(t);
    double bt = std::clamp(beta(t), -box(t), box(t));
    if (std::abs(bt) >= box(t) * (1.0 - 1e-9)) bt = bt > 0 ? box(t) : -box(t);
    beta_[T] = bt;
    set_[T] = bt == 0.0 ? kRemaining : (std::abs(bt) == box(t) ? kError : kMargin);
  }
  ensure_capacity(n, 0);
  Vector col;
  for (Index t = 0; t < n; ++t) {
    const auto T = static_cast<size_t>(t);
    if (set_[T] != kMargin) continue;
    column_of(t, col);
    const Index s = static_cast<Index>(s_pos_.size());
    ensure_capacity(n, s + 1);
    scol_.col(s).head(n) = col;
    s_pos_.push_back(t);
    s_index_[T] = s;
    side_[T] = beta_[T] > 0 ? 1 : -1;
  }
  // Exact margins and R from K̃_SS; the few samples off KKT are then re-added one by one, which is
  // exact only if every other sample is at KKT: a loose batch solution is refused.
  recompute_margins();
  double worst = 0.0;
  for (Index t = 0; t < n; ++t) worst = std::max(worst, violation(t));
  if (worst > 1e-6) {
    while (size() > 0) erase_position(size() - 1);
    s_pos_.clear();
    b_ = 0.0;
    throw std::logic_error("incremental svr: load(): the batch solution violates KKT by " + std::to_string(worst) +
                      "; solve it to a tolerance of 1e-8 or less");
  }
  repair();
}

std::size_t IncrementalSvr::memory_bytes() const {
  const std::size_t per_sample = sizeof(SampleId) + 5 * sizeof(double) + 2 + sizeof(Index) + 2 * sizeof(void*);
  std::size_t cached_bytes = 0;
  for (const auto& [cid, col] : cache_) cached_bytes += sizeof(double) * col.capacity();
  return static_cast<std::size_t>(scol_.size() + Rbuf_.size()) * sizeof(double) + id_.capacity() * per_sample + cached_bytes;
}

double IncrementalSvr::beta(SampleId id) const { return beta_[static_cast<size_t>(position(id, "beta"))]; }
double IncrementalSvr::margin(SampleId id) const { return h_[static_cast<size_t>(position(id, "margin"))]; }

SvSet IncrementalSvr::set(SampleId id) const {
  switch (set_[static_cast<size_t>(position(id, "set"))]) {
    case kMargin: return SvSet::margin;
    case kError: return SvSet::error;
    default: return SvSet::remaining;
  }
}

Vector IncrementalSvr::betas() const { return Eigen::Map<const Vector>(beta_.data(), size()); }

Solution IncrementalSvr::solution() const {
  Solution sol;
  sol.beta = betas();
  sol.bias = b_;
  sol.sets.reserve(id_.size());
  for (const SampleId id : id_) sol.sets.push_back(set(id));
  sol.info = info();
  return sol;
}

Info IncrementalSvr::info() const {
  Info inf;
  inf.status = status_;
  inf.iterations = steps_;  // the path segments (set migrations) taken: the solver's iterations
  double obj = 0.0;
  PairGap pair;
  for (Index t = 0; t < size(); ++t) {
    const auto T = static_cast<size_t>(t);
    const double f = h_[T] - (p_.use_bias ? c_[T] * b_ : 0.0) + r_[T];  // (K̃β)_t
    obj += 0.5 * beta_[T] * f + p_.epsilon * std::abs(beta_[T]) - r_[T] * beta_[T];
    pair.add(r_[T], f, c_[T], C_[T], beta_[T], p_.epsilon);
    inf.kkt_violation = std::max(inf.kkt_violation, violation(t));
    if (set_[T] == kMargin) ++inf.n_margin;
    else if (set_[T] == kError) ++inf.n_error;
    else ++inf.n_remaining;
  }
  inf.objective = obj;
  inf.dual_gap = p_.use_bias ? pair.gap() : inf.kkt_violation;  // as check_kkt's dual_gap
  return inf;
}

}  // namespace apibrm::svr
