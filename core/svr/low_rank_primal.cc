// The finite Newton method in an orthonormal basis with a kept Cholesky factor (low_rank_primal.h).
#include "core/svr/low_rank_primal.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "core/svr/line_search.h"

namespace apibrm::svr {
namespace {

double sign(double z) { return z < 0 ? -1.0 : 1.0; }

Index grown(Index needed, Index have) { return needed <= have ? have : std::max<Index>({needed, 2 * have, 64}); }

bool same_parts(const EpsDeltaLoss& loss, const Vector& before, const Vector& after) {
  for (Index t = 0; t < before.size(); ++t)
    if (loss.part(before(t)) != loss.part(after(t)) ||
        (loss.part(before(t)) != LossPart::tube && sign(before(t)) != sign(after(t))))
      return false;
  return true;
}

}  // namespace

void LowRankPrimal::ensure_capacity(Index n, Index m) {
  const Index rows = grown(n, psi_.rows()), cols = grown(m, psi_.cols());
  if (rows != psi_.rows() || cols != psi_.cols()) {
    Matrix p = Matrix::Zero(rows, cols);
    p.topLeftCorner(n_, m_) = psi();
    psi_.swap(p);
  }
  auto extend = [](Vector& v, Index size) {
    const Index old = v.size();
    if (old >= size) return;
    v.conservativeResize(size);
    v.tail(size - old).setZero();
  };
  for (Vector* v : {&r_, &c_, &C_, &d_}) extend(*v, rows);
  extend(theta_, cols);
  extend(hb_, cols);
  for (Matrix* square : {&l_, &h_}) {
    if (square->rows() >= cols) continue;
    Matrix grown_square = Matrix::Zero(cols, cols);
    grown_square.topLeftCorner(m_, m_) = square->topLeftCorner(m_, m_);
    square->swap(grown_square);
  }
}

Index LowRankPrimal::add(const Eigen::Ref<const Vector>& psi, double r, double c, double C) {
  if (psi.size() != m_) throw std::logic_error("low-rank primal: a sample's coordinates do not match the basis");
  ensure_capacity(n_ + 1, m_);
  psi_.row(n_).head(m_) = psi.transpose();
  r_(n_) = r;
  c_(n_) = c;
  C_(n_) = C;
  d_(n_) = 0.0;
  return n_++;
}

void LowRankPrimal::set(Index t, const Eigen::Ref<const Vector>& psi, double r, double c, double C) {
  change_weight(t, 0.0);
  psi_.row(t).head(m_) = psi.transpose();
  r_(t) = r;
  c_(t) = c;
  C_(t) = C;
}

void LowRankPrimal::set_box(Index t, double C) {
  change_weight(t, 0.0);
  C_(t) = C;
}

void LowRankPrimal::set_point(const Eigen::Ref<const Vector>& theta, double bias) {
  theta_.head(m_) = theta;
  b_ = use_bias_ ? bias : 0.0;
}

void LowRankPrimal::reset_basis(const Matrix& psi, const Vector& theta) {
  if (psi.rows() != n_ || psi.cols() != theta.size()) throw std::logic_error("low-rank primal: the new basis does not match");
  m_ = 0;  // nothing of the old basis is kept
  ensure_capacity(n_, psi.cols());
  m_ = psi.cols();
  psi_.topLeftCorner(n_, m_) = psi;
  theta_.head(m_) = theta;
  rebuild();
}

// The new basis vector's row of H's θ-block appended to the factor: L's last row l solves L l = u
// (u the new column of H above the diagonal) and its diagonal is √(h − ‖l‖²).
void LowRankPrimal::add_basis(const Eigen::Ref<const Vector>& column) {
  if (column.size() != n_) throw std::logic_error("low-rank primal: a basis column does not match the samples");
  ensure_capacity(n_, m_ + 1);
  psi_.col(m_).head(n_) = column;
  theta_(m_) = 0.0;
  Vector u = Vector::Zero(m_);
  double h = 1.0, hb = 0.0;
  for (Index t = 0; t < n_; ++t) {
    if (d_(t) == 0.0) continue;
    const double x = d_(t) * column(t);
    u += x * psi_.row(t).head(m_).transpose();
    h += x * column(t);
    hb += x * c_(t);
  }
  hb_(m_) = hb;
  h_.row(m_).head(m_) = u.transpose();
  h_(m_, m_) = h;
  if (factor_ok_) {
    const Vector l = l_.topLeftCorner(m_, m_).triangularView<Eigen::Lower>().solve(u);
    const double diag2 = h - l.squaredNorm();
    if (diag2 < 0.5) factor_ok_ = false;  // the exact value is ≥ 1 (H ≥ I): rounding, refactorise
    else {
      l_.row(m_).head(m_) = l.transpose();
      l_(m_, m_) = std::sqrt(diag2);
    }
  }
  ++m_;
}

Vector LowRankPrimal::residuals() const {
  return psi() * theta_.head(m_) + b_ * c_.head(n_) - r_.head(n_);
}

Vector LowRankPrimal::betas() const {
  const Vector z = residuals();
  Vector beta(n_);
  for (Index t = 0; t < n_; ++t) beta(t) = -C_(t) * loss_.derivative(z(t));
  return beta;
}

// LLᵀ + σvvᵀ by the classical rank-one update (σ > 0) or downdate (σ < 0), O(m²). H ≥ I, so every
// diagonal of the exact factor is ≥ 1; a smaller one is rounding, and the caller refactorises.
bool LowRankPrimal::rank_one(const Vector& v, double sigma) {
  Vector x = std::sqrt(std::abs(sigma)) * v;
  const double pm = sigma < 0 ? -1.0 : 1.0;
  for (Index k = 0; k < m_; ++k) {
    const double lkk = l_(k, k), r2 = lkk * lkk + pm * x(k) * x(k);
    if (!(r2 >= 0.5)) return false;
    const double r = std::sqrt(r2), c = r / lkk, s = x(k) / lkk;
    l_(k, k) = r;
    const Index rest = m_ - k - 1;
    if (rest == 0) break;
    auto col = l_.col(k).segment(k + 1, rest);
    auto xs = x.segment(k + 1, rest);
    col = (col + pm * s * xs) / c;
    xs = c * xs - s * col;
  }
  return true;
}

void LowRankPrimal::change_weight(Index t, double d) {
  const double sigma = d - d_(t);
  if (sigma == 0.0) return;
  const Vector v = psi_.row(t).head(m_).transpose();
  h_.topLeftCorner(m_, m_).selfadjointView<Eigen::Lower>().rankUpdate(v, sigma);
  if (factor_ok_ && !rank_one(v, sigma)) factor_ok_ = false;
  hb_.head(m_) += sigma * c_(t) * v;
  hbb_ += sigma * c_(t) * c_(t);
  d_(t) = d;
  ++changes_;
}

// H's θ-block from Q afresh, I + Σ_Q D_t ψ_tψ_tᵀ, and the bias column (against rounding).
void LowRankPrimal::rebuild() {
  std::vector<Index> q;
  for (Index t = 0; t < n_; ++t)
    if (d_(t) != 0.0) q.push_back(t);
  Matrix a(static_cast<Index>(q.size()), m_);
  hb_.head(m_).setZero();
  hbb_ = 0.0;
  for (size_t i = 0; i < q.size(); ++i) {
    const Index t = q[i];
    a.row(static_cast<Index>(i)) = std::sqrt(d_(t)) * psi_.row(t).head(m_);
    hb_.head(m_) += d_(t) * c_(t) * psi_.row(t).head(m_).transpose();
    hbb_ += d_(t) * c_(t) * c_(t);
  }
  auto h = h_.topLeftCorner(m_, m_);
  h.setIdentity();
  if (!q.empty()) h.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose());  // (Eigen divides by the inner size)
  changes_ = 0;
  refactor();
}

void LowRankPrimal::refactor() {
  Eigen::LLT<Matrix> llt(h_.topLeftCorner(m_, m_).selfadjointView<Eigen::Lower>());
  if (llt.info() != Eigen::Success) throw NumericalError("low-rank primal: the Hessian I + Σ D ψψᵀ is not positive definite (non-finite data?)");
  l_.topLeftCorner(m_, m_) = llt.matrixL();
  factor_ok_ = true;
}

// D_t = C_t ℓ̃''(z_t) for every sample. H's θ-block takes the changes as two blocked rank-k
// updates (those entering Q, those leaving it); its factor takes them as rank-one updates and
// downdates while they are few (at most m/16: each costs O(m²) at level-2 speed), else it is
// refactorised from H (O(m³/3) at level-3 speed). H itself is rebuilt from Q after 100·m changes.
void LowRankPrimal::sync_hessian(const Vector& z) {
  std::vector<std::pair<Index, double>> up, down;
  for (Index t = 0; t < n_; ++t) {
    const double d = C_(t) * loss_.curvature(z(t));
    if (d > d_(t)) up.emplace_back(t, d);
    if (d < d_(t)) down.emplace_back(t, d);
  }
  const auto k = static_cast<Index>(up.size() + down.size());
  if (k == 0) {
    if (!factor_ok_) refactor();
    return;
  }
  if (changes_ + k > 100 * std::max<Index>(m_, 16)) {
    for (const auto* list : {&up, &down})
      for (const auto& [t, d] : *list) d_(t) = d;
    rebuild();
    return;
  }
  const bool by_rank_one = factor_ok_ && k <= m_ / 16;
  for (const auto* list : {&up, &down}) {
    if (list->empty()) continue;
    Matrix v(m_, static_cast<Index>(list->size()));
    for (size_t i = 0; i < list->size(); ++i) {
      const auto [t, d] = (*list)[i];
      const double sigma = d - d_(t);
      v.col(static_cast<Index>(i)) = std::sqrt(std::abs(sigma)) * psi_.row(t).head(m_).transpose();
      hb_.head(m_) += sigma * c_(t) * psi_.row(t).head(m_).transpose();
      hbb_ += sigma * c_(t) * c_(t);
      d_(t) = d;
      if (by_rank_one && factor_ok_ && !rank_one(psi_.row(t).head(m_).transpose(), sigma)) factor_ok_ = false;
    }
    h_.topLeftCorner(m_, m_).selfadjointView<Eigen::Lower>().rankUpdate(v, list == &up ? 1.0 : -1.0);
  }
  changes_ += k;
  if (!by_rank_one || !factor_ok_) refactor();
}

// −H⁻¹g, with b by the Schur complement s = H_bb − h_bᵀ H_θθ⁻¹ h_b; b is left to the bias search
// when s vanishes (no bias weight on Q).
LowRankPrimal::Step LowRankPrimal::newton_step(const Vector& z) const {
  Vector w(n_);
  for (Index t = 0; t < n_; ++t) w(t) = C_(t) * loss_.derivative(z(t));
  const Vector g = theta_.head(m_) + psi().transpose() * w;
  const auto l = l_.topLeftCorner(m_, m_).triangularView<Eigen::Lower>();
  auto solve = [&](const Vector& v) -> Vector { return l.adjoint().solve(l.solve(v)); };
  Step s;
  const Vector yg = solve(g);
  s.h = -yg;
  if (use_bias_ && hbb_ > 0.0) {
    const Vector hb = hb_.head(m_);
    const Vector yb = solve(hb);
    const double schur = hbb_ - hb.dot(yb);
    if (schur > 1e-12 * hbb_) {
      s.hb = -(c_.head(n_).dot(w) - hb.dot(yg)) / schur;
      s.h = -(yg + s.hb * yb);
    }
  }
  s.dz = psi() * s.h + s.hb * c_.head(n_);
  return s;
}

bool LowRankPrimal::search_bias(Vector& z) {
  if (!use_bias_) return false;
  double db = 0.0;
  for (Index t = 0; t < n_; ++t) db += C_(t) * c_(t) * loss_.derivative(z(t));
  if (db == 0.0) return false;
  const Vector dz = -sign(db) * c_.head(n_);
  const Vector C = C_.head(n_);
  const double rho = exact_step(Line{z, dz, C, 0.0, 0.0, loss_});
  b_ += -sign(db) * rho;
  z += rho * dz;
  return rho > 0.0;
}

// Newton steps on loss_ from the current point, at most `budget` of them (counted in `taken`).
Status LowRankPrimal::minimise(long budget, long& taken, double& kkt) {
  Vector z = residuals();
  const Vector C = C_.head(n_);
  for (long it = 0; n_ > 0; ++it) {
    sync_hessian(z);
    const Step s = newton_step(z);
    kkt = s.dz.cwiseAbs().maxCoeff();
    if (kkt <= settings_.tolerance) return Status::converged;
    if (it >= budget) return Status::max_iter;
    ++taken;
    const double rho = exact_step(Line{z, s.dz, C, s.h.dot(theta_.head(m_)), s.h.squaredNorm(), loss_});
    theta_.head(m_) += rho * s.h;
    b_ += rho * s.hb;
    Vector after = residuals();
    const bool moved_b = search_bias(after);
    if (rho == 1.0 && same_parts(loss_, z, after)) {  // finite termination: the exact minimiser
      kkt = 0.0;
      return Status::converged;
    }
    if (rho == 0.0 && !moved_b) return Status::numerical_failure;
    z = std::move(after);
  }
  kkt = 0.0;
  return Status::converged;
}

// A few steps at the target Δ first (a warm start from the previous policy period is usually a
// few steps away); if they do not suffice, continuation: Δ − ε from a tenth of the largest |r|
// down by factors of 10 to the target, each stage starting where the last ended. Far from the
// optimum a thin quadratic part lets each line search stop where one sample enters it, and the
// bias search take it out again (steps of 10⁻⁶); a wide one moves many samples at once.
Status LowRankPrimal::solve(long& iterations) {
  const auto clock = std::chrono::steady_clock::now();
  const EpsDeltaLoss target = loss_;
  long taken = 0;
  double kkt = 0.0;
  const bool ladder = settings_.continuation && !target.quadratic_only();
  Status status = minimise(ladder ? std::min(settings_.max_iterations, kWarmSteps) : settings_.max_iterations, taken, kkt);
  if (status == Status::max_iter && ladder && taken < settings_.max_iterations) {
    const double gap = target.delta - target.epsilon;
    for (double g = 0.1 * r_.head(n_).cwiseAbs().maxCoeff(); g > 10.0 * gap && status != Status::numerical_failure; g /= 10.0) {
      loss_ = EpsDeltaLoss{target.epsilon, target.epsilon + g};
      status = minimise(settings_.max_iterations - taken, taken, kkt);
    }
    loss_ = target;
    if (status != Status::numerical_failure) status = minimise(settings_.max_iterations - taken, taken, kkt);
  }
  iterations += taken;
  info_ = measure(status, iterations, kkt);
  info_.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
  return status;
}

Info LowRankPrimal::measure(Status status, long iterations, double kkt) const {
  Info info;
  info.status = status;
  info.iterations = iterations;
  info.kkt_violation = kkt;
  const Vector z = residuals(), beta = betas();
  const Vector v = psi().transpose() * beta;
  info.objective = 0.5 * v.squaredNorm() + loss_.epsilon * beta.cwiseAbs().sum() - r_.head(n_).dot(beta);
  double primal = 0.5 * theta_.head(m_).squaredNorm(), ridge = 0.0;
  for (Index t = 0; t < n_; ++t) {
    primal += C_(t) * loss_.value(z(t));
    const double shift = loss_.quadratic_only() ? 1.0 / (2.0 * C_(t)) : (loss_.delta - loss_.epsilon) / C_(t);
    ridge += 0.5 * shift * beta(t) * beta(t);
    const LossPart part = loss_.part(z(t));
    if (part == LossPart::linear) ++info.n_error;
    else if (part == LossPart::quadratic) ++info.n_margin;
    else ++info.n_remaining;
  }
  info.dual_gap = primal + info.objective + ridge;
  if (!std::isfinite(info.objective) || !theta_.head(m_).allFinite()) info.status = Status::numerical_failure;
  return info;
}

std::size_t LowRankPrimal::memory_bytes() const {
  const auto doubles = psi_.size() + l_.size() + h_.size() + r_.size() * 4 + theta_.size() * 2;
  return static_cast<std::size_t>(doubles) * sizeof(double);
}

void LowRankPrimal::save(ArchiveWriter& a) const {
  for (const Index v : {n_, m_, psi_.rows(), psi_.cols()}) a.put(v);
  a.put(Matrix(psi()));
  for (const Vector* v : {&r_, &c_, &C_, &d_}) a.put(Vector(v->head(n_)));
  a.put(Vector(theta_.head(m_)));
  a.put(b_);
  a.put(Matrix(l_.topLeftCorner(m_, m_)));
  a.put(Matrix(h_.topLeftCorner(m_, m_)));
  a.put(Vector(hb_.head(m_)));
  a.put(hbb_);
  a.put(changes_);
  a.put(factor_ok_);
  a.put(info_);
}

void LowRankPrimal::restore(ArchiveReader& a) {
  const auto n = a.get<Index>(), m = a.get<Index>(), rows = a.get<Index>(), cols = a.get<Index>();
  n_ = m_ = 0;
  psi_.resize(0, 0);
  for (Vector* v : {&r_, &c_, &C_, &d_, &theta_, &hb_}) v->resize(0);
  l_.resize(0, 0);
  h_.resize(0, 0);
  ensure_capacity(rows, cols);  // the saved capacities exactly (grown() keeps a request ≥ 64 as is)
  n_ = n;
  m_ = m;
  psi_.topLeftCorner(n_, m_) = a.get_matrix();
  for (Vector* v : {&r_, &c_, &C_, &d_}) v->head(n_) = a.get_vector_xd();
  theta_.head(m_) = a.get_vector_xd();
  b_ = a.get<double>();
  l_.topLeftCorner(m_, m_) = a.get_matrix();
  h_.topLeftCorner(m_, m_) = a.get_matrix();
  hb_.head(m_) = a.get_vector_xd();
  hbb_ = a.get<double>();
  changes_ = a.get<long>();
  factor_ok_ = a.get<bool>();
  info_ = a.get<Info>();
}

}  // namespace apibrm::svr
