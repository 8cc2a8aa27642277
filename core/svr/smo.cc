#include "core/svr/smo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/QR>

#include "core/error.h"
#include "core/svr/kkt.h"

namespace apibrm::svr {

namespace {

constexpr double kTau = 1e-12;  // LIBSVM's TAU: floor of the curvature along the working pair
constexpr double kInf = std::numeric_limits<double>::infinity();
// A polish factorises a (|F| + 1)² matrix once per round, up to |F| rounds: skipped above this. At
// |F| = 2000 (the bicycle's Bellman problems, n = 5000) one polish costs minutes and SMO spends its
// time there; the pendulum's hard problems have |F| well below 500.
constexpr Index kPolishMaxFree = 500;

// The solver state. Variable (t, +) is α_t with y = +1, (t, −) is α*_t with y = −1.
// In the rescaled variables x̄ = c_t x the constraint is Σ y x̄ = 0 and the "value of b" that a
// variable proposes is v = −y ∇f / c_t:  v_t^+ = (r_t − f_t − ε)/c_t,  v_t^- = (r_t − f_t + ε)/c_t.
// R: the scalar of the cached kernel rows (double, or float with SmoSettings::float_rows).
template <class R>
class Smo {
 public:
  Smo(const KernelMatrix& k, const Problem& p, const SmoSettings& o, const WarmStart* start)
      : k_(k), p_(p), o_(o), n_(p.size()),
        alpha_(Vector::Zero(n_)), alpha_star_(Vector::Zero(n_)), f_(Vector::Zero(n_)),
        cinv_(p.bias_coef.cwiseInverse()), diag_(n_) {
    for (Index t = 0; t < n_; ++t) diag_(t) = k_.diagonal(t);
    if (start) {
      alpha_ = start->beta.cwiseMax(0.0);
      alpha_star_ = (-start->beta).cwiseMax(0.0);
      f_ = start->f;
    }
    if (!k_.stored_row(0)) cache_ = std::make_unique<BasicKernelRowCache<R>>(k_, o_.cache_bytes);
    active_.resize(static_cast<size_t>(n_));
    for (Index t = 0; t < n_; ++t) active_[static_cast<size_t>(t)] = t;
    max_iter_ = o_.max_iterations > 0 ? o_.max_iterations : std::max<long>(10000000L, 200L * static_cast<long>(n_));
    equality_ = p_.bias_coef.dot(alpha_ - alpha_star_);  // SMO keeps Σ c β of its start (a warm start's may not be 0)
  }

  Solution run() {
    const auto start = std::chrono::steady_clock::now();
    Solution sol;
    sol.info.status = p_.settings.use_bias ? run_paired() : run_single();
    sol.beta = alpha_ - alpha_star_;
    sol.bias = p_.settings.use_bias ? compute_bias() : 0.0;
    sol.sets = classify(p_, sol.beta);
    sol.info.iterations = iter_;
    sol.info.objective = 0.5 * sol.beta.dot(f_) + p_.settings.epsilon * (alpha_ + alpha_star_).sum() - p_.target.dot(sol.beta);
    const KktReport kkt = kkt_from_f(sol.bias);
    sol.info.kkt_violation = kkt.max_violation;
    sol.info.dual_gap = kkt.dual_gap;
    if (!std::isfinite(sol.info.objective) || !sol.beta.allFinite()) sol.info.status = Status::numerical_failure;
    for (SvSet s : sol.sets) {
      if (s == SvSet::margin) ++sol.info.n_margin;
      else if (s == SvSet::error) ++sol.info.n_error;
      else ++sol.info.n_remaining;
    }
    sol.info.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return sol;
  }

 private:
  double va(Index t) const { return (p_.target(t) - f_(t) - p_.settings.epsilon) * cinv_(t); }
  double vs(Index t) const { return (p_.target(t) - f_(t) + p_.settings.epsilon) * cinv_(t); }
  bool up_a(Index t) const { return alpha_(t) < p_.box(t); }
  bool low_a(Index t) const { return alpha_(t) > 0.0; }
  bool up_s(Index t) const { return alpha_star_(t) > 0.0; }
  bool low_s(Index t) const { return alpha_star_(t) < p_.box(t); }

  const R* row(Index t) {
    if constexpr (std::is_same_v<R, double>)
      if (const double* r = k_.stored_row(t)) return r;
    return cache_->row(t);
  }

  // f[active] += d * K(t, active).
  void axpy_row(Index t, double d) {
    const R* r = row(t);
    if (static_cast<Index>(active_.size()) == n_) {
      f_ += d * Eigen::Map<const Eigen::Matrix<R, Eigen::Dynamic, 1>>(r, n_).template cast<double>();
    } else {
      for (Index q : active_) f_(q) += d * r[q];
    }
  }

  // Max over I_up of v (and its variable), min over I_low of v, over the active samples.
  struct Extremes { double m = -kInf, M = kInf; Index i = -1; bool i_is_a = true; };
  Extremes extremes() const {
    Extremes e;
    for (Index t : active_) {
      const double a = va(t), s = vs(t);
      if (up_a(t) && a > e.m) { e.m = a; e.i = t; e.i_is_a = true; }
      if (up_s(t) && s > e.m) { e.m = s; e.i = t; e.i_is_a = false; }
      if (low_a(t)) e.M = std::min(e.M, a);
      if (low_s(t)) e.M = std::min(e.M, s);
    }
    return e;
  }

  Status run_paired() {
    long counter = std::min<long>(static_cast<long>(n_), 1000) + 1;
    bool unshrunk = false;
    for (iter_ = 0; iter_ < max_iter_; ++iter_) {
      if (--counter == 0) {
        counter = std::min<long>(static_cast<long>(n_), 1000);
        if (o_.shrinking) shrink(unshrunk);
      }
      if (o_.polish_after > 0 && iter_ >= o_.polish_after && (iter_ - o_.polish_after) % o_.polish_every == 0) polish_face();
      Extremes e = extremes();
      if (e.i < 0 || e.m - e.M < o_.tolerance) {
        // Optimal on the active set: reconstruct f on the whole set and look again.
        if (static_cast<Index>(active_.size()) < n_) {
          unshrink();
          e = extremes();
          counter = 1;
        }
        // After a polish f is recomputed from β, so that the rounding of the updates is not the gap.
        if (polished_ && (e.i < 0 || e.m - e.M < o_.tolerance)) {
          polished_ = false;
          recompute_f();
          e = extremes();
        }
        if (e.i < 0 || e.m - e.M < o_.tolerance) return Status::converged;
      }
      const Index i = e.i;
      const R* ki = row(i);
      // Second-order choice of j among I_low with v_j < m: maximise (m − v_j)² / a_ij.
      Index j = -1;
      bool j_is_a = true;
      double best = kInf, a_best = 0.0;
      const double ci = cinv_(i), qii = diag_(i) * ci * ci;
      for (Index t : active_) {
        const double ct = cinv_(t);
        const double a_it_raw = qii + diag_(t) * ct * ct - 2.0 * ki[t] * ci * ct;
        const double a_it = (t == i) ? kTau : (a_it_raw > 0.0 ? a_it_raw : kTau);
        if (low_a(t)) {
          const double b = e.m - va(t);
          if (b > 0.0 && -(b * b) / a_it < best) { best = -(b * b) / a_it; j = t; j_is_a = true; a_best = a_it; }
        }
        if (low_s(t)) {
          const double b = e.m - vs(t);
          if (b > 0.0 && -(b * b) / a_it < best) { best = -(b * b) / a_it; j = t; j_is_a = false; a_best = a_it; }
        }
      }
      if (j < 0) return Status::converged;
      step(i, e.i_is_a, e.m, j, j_is_a, a_best);
    }
    return Status::max_iter;
  }

  // Move x̄_i += y_i λ, x̄_j −= y_j λ with λ = (v_i − v_j)/a, clipped to the box.
  void step(Index i, bool i_is_a, double v_i, Index j, bool j_is_a, double a) {
    const double ci = p_.bias_coef(i), cj = p_.bias_coef(j);
    const double v_j = j_is_a ? va(j) : vs(j);
    double lambda = (v_i - v_j) / a;
    // Room (scaled) for each variable in its direction of motion.
    const double room_i = i_is_a ? ci * (p_.box(i) - alpha_(i)) : ci * alpha_star_(i);
    const double room_j = j_is_a ? cj * alpha_(j) : cj * (p_.box(j) - alpha_star_(j));
    bool clip_i = false, clip_j = false;
    if (lambda >= room_i) { lambda = room_i; clip_i = true; }
    if (lambda >= room_j) { lambda = room_j; clip_j = true; clip_i = clip_i && room_i == room_j; }
    if (lambda <= 0.0) return;
    // Original units: Δβ_i = +λ/c_i, Δβ_j = −λ/c_j.
    if (i_is_a) alpha_(i) = clip_i ? p_.box(i) : alpha_(i) + lambda / ci;
    else alpha_star_(i) = clip_i ? 0.0 : std::max(0.0, alpha_star_(i) - lambda / ci);
    if (j_is_a) alpha_(j) = clip_j ? 0.0 : std::max(0.0, alpha_(j) - lambda / cj);
    else alpha_star_(j) = clip_j ? p_.box(j) : alpha_star_(j) + lambda / cj;
    if (i == j) return;  // α_t and α*_t moved together: β_t and f unchanged
    axpy_row(i, lambda / ci);
    axpy_row(j, -lambda / cj);
  }

  // Active-set polishing. F: the free variables (0 < α_t < C_t with α*_t = 0, or the mirror;
  // s_t = ±1 their side). With every other variable held at its bound, β_F solves the
  // equality-constrained QP of (3.52) on that face exactly,
  //   K_FF β_F + c_F b = r_F − s_F ε − K_FB β_B,   c_Fᵀ β_F = −c_Bᵀ β_B,
  // and moves toward that point as far as the box allows (a descent step of the convex dual, kept
  // only when the objective falls); a variable that reaches its bound leaves F and the smaller face
  // is solved again, until a step reaches its face's optimum. SMO converges linearly on an
  // ill-conditioned K_FF (the Bellman kernels of §5.6); the polish ends that once SMO has found
  // which variables are bounded, and SMO frees the ones the face's optimum leaves violating.
  struct Face {
    std::vector<Index> t;     // the samples of F
    std::vector<double> s;    // their sides
    Matrix k;                 // K_FF
    Vector beta, beta0, f;    // β_F now and at the start, f on F
    std::vector<char> free;   // still free
    double total = 0.0;       // Σ_t c_t β_t over every sample minus its value at the start (zero up to rounding)
  };

  void polish_face() {
    Face face;
    for (Index t : active_) {
      const bool fa = alpha_(t) > 0.0 && alpha_(t) < p_.box(t), fs = alpha_star_(t) > 0.0 && alpha_star_(t) < p_.box(t);
      if ((fa && alpha_star_(t) > 0.0) || (fs && alpha_(t) > 0.0)) return;
      if (fa || fs) { face.t.push_back(t); face.s.push_back(fa ? 1.0 : -1.0); }
    }
    const Index m = static_cast<Index>(face.t.size());
    if (m == 0 || m > kPolishMaxFree) return;
    face.k.resize(m, m);
    face.beta.resize(m);
    face.f.resize(m);
    for (Index i = 0; i < m; ++i) {
      const Index t = face.t[static_cast<size_t>(i)];
      const R* r = row(t);
      for (Index j = 0; j < m; ++j) face.k(i, j) = static_cast<double>(r[face.t[static_cast<size_t>(j)]]);
      face.beta(i) = alpha_(t) - alpha_star_(t);
      face.f(i) = f_(t);
    }
    face.beta0 = face.beta;
    face.free.assign(static_cast<size_t>(m), 1);
    face.total = p_.bias_coef.dot(alpha_ - alpha_star_) - equality_;
    bool moved = false;
    for (Index round = 0; round <= m; ++round) {
      const double theta = polish_round(face);
      moved |= theta > 0.0;
      if (!(theta > 0.0 && theta < 1.0)) break;
    }
    if (!moved) return;
    polished_ = true;
    for (Index i = 0; i < m; ++i) {
      const Index t = face.t[static_cast<size_t>(i)];
      alpha_(t) = std::max(face.beta(i), 0.0);
      alpha_star_(t) = std::max(-face.beta(i), 0.0);
      if (face.beta(i) != face.beta0(i)) axpy_row(t, face.beta(i) - face.beta0(i));
    }
  }

  // One step on the face's free variables; returns its length θ (0: no step was taken).
  double polish_round(Face& face) const {
    std::vector<Index> idx;
    for (Index i = 0; i < static_cast<Index>(face.t.size()); ++i)
      if (face.free[static_cast<size_t>(i)]) idx.push_back(i);
    const Index m = static_cast<Index>(idx.size());
    if (m == 0) return 0.0;
    Matrix a = Matrix::Zero(m + 1, m + 1);
    Vector rhs(m + 1), grad(m), beta(m);
    double c_free = 0.0;
    for (Index i = 0; i < m; ++i) {
      const Index fi = idx[static_cast<size_t>(i)], t = face.t[static_cast<size_t>(fi)];
      for (Index j = 0; j < m; ++j) a(i, j) = face.k(fi, idx[static_cast<size_t>(j)]);
      a(i, m) = a(m, i) = p_.bias_coef(t);
      beta(i) = face.beta(fi);
      c_free += p_.bias_coef(t) * beta(i);
      const double s_eps = face.s[static_cast<size_t>(fi)] * p_.settings.epsilon;
      grad(i) = face.f(fi) + s_eps - p_.target(t);
    }
    // r_F − s ε − K_FB β_B, with K_FB β_B = f_F − K_FF β_F; and c_Fᵀ β_F less the drift of Σ c β.
    rhs.head(m) = a.topLeftCorner(m, m) * beta - grad;
    rhs(m) = c_free - face.total;
    const Vector target = a.completeOrthogonalDecomposition().solve(rhs);
    if (!target.allFinite() || (a * target - rhs).lpNorm<Eigen::Infinity>() > 1e-9 * (1.0 + rhs.lpNorm<Eigen::Infinity>()))
      return 0.0;
    const Vector d = target.head(m) - beta;
    double theta = 1.0;
    Index limiting = -1;
    for (Index i = 0; i < m; ++i) {
      const Index fi = idx[static_cast<size_t>(i)];
      const double s = face.s[static_cast<size_t>(fi)], x = s * beta(i), dx = s * d(i), c = p_.box(face.t[static_cast<size_t>(fi)]);
      const double room = dx > 0.0 ? (c - x) / dx : (dx < 0.0 ? x / -dx : kInf);
      if (room < theta) { theta = room; limiting = i; }
    }
    const double change = theta * grad.dot(d) + 0.5 * theta * theta * d.dot(a.topLeftCorner(m, m) * d);
    if (!(theta > 0.0) || !(change < 0.0)) return 0.0;
    Vector step = theta * d;
    for (Index i = 0; i < m; ++i) {
      const Index fi = idx[static_cast<size_t>(i)];
      const double s = face.s[static_cast<size_t>(fi)], c = p_.box(face.t[static_cast<size_t>(fi)]);
      double b = i == limiting ? (s * d(i) > 0.0 ? s * c : 0.0) : beta(i) + step(i);
      b = s > 0.0 ? std::clamp(b, 0.0, c) : std::clamp(b, -c, 0.0);
      step(i) = b - beta(i);
      face.beta(fi) = b;
      face.total += p_.bias_coef(face.t[static_cast<size_t>(fi)]) * step(i);
      if (b == 0.0 || std::abs(b) == c) face.free[static_cast<size_t>(fi)] = 0;
    }
    for (Index i = 0; i < m; ++i) face.f += face.k.col(idx[static_cast<size_t>(i)]) * step(i);
    return theta;
  }

  // f = K̃β on every sample from the support vectors, and every sample active.
  void recompute_f() {
    inactive_.clear();
    active_.resize(static_cast<size_t>(n_));
    for (Index t = 0; t < n_; ++t) active_[static_cast<size_t>(t)] = t;
    f_.setZero();
    for (Index q = 0; q < n_; ++q)
      if (const double b = alpha_(q) - alpha_star_(q); b != 0.0) axpy_row(q, b);
  }

  // No equality constraint: pick the single most violating variable and minimise exactly along it.
  Status run_single() {
    for (iter_ = 0; iter_ < max_iter_; ++iter_) {
      double worst = 0.0;
      Index k = -1;
      bool k_is_a = true;
      for (Index t = 0; t < n_; ++t) {
        // Scaled gradients at b = 0: α_t: −va, α*_t: vs.
        const double ga = -va(t), gs = vs(t);
        const double viol_a = up_a(t) && ga < 0 ? -ga : (low_a(t) && ga > 0 ? ga : 0.0);
        const double viol_s = low_s(t) && gs < 0 ? -gs : (up_s(t) && gs > 0 ? gs : 0.0);
        if (viol_a > worst) { worst = viol_a; k = t; k_is_a = true; }
        if (viol_s > worst) { worst = viol_s; k = t; k_is_a = false; }
      }
      if (k < 0 || worst < o_.tolerance) return Status::converged;
      const double kkk = std::max(diag_(k), kTau);
      const double grad = k_is_a ? (f_(k) + p_.settings.epsilon - p_.target(k)) : (-f_(k) + p_.settings.epsilon + p_.target(k));
      double& x = k_is_a ? alpha_(k) : alpha_star_(k);
      const double next = std::clamp(x - grad / kkk, 0.0, p_.box(k));
      const double delta = next - x;
      x = next;
      axpy_row(k, k_is_a ? delta : -delta);
    }
    return Status::max_iter;
  }

  void shrink(bool& unshrunk) {
    Extremes e = extremes();
    if (!unshrunk && e.m - e.M <= 10.0 * o_.tolerance) {
      unshrunk = true;
      unshrink();
      e = extremes();
    }
    // A variable only in I_up is shrunk when v < M; one only in I_low when v > m; free ones never.
    auto shrinkable = [&](bool up, bool low, double v) {
      if (up && low) return false;
      return up ? v < e.M : v > e.m;
    };
    std::vector<Index> keep;
    keep.reserve(active_.size());
    for (Index t : active_) {
      const bool sa = shrinkable(up_a(t), low_a(t), va(t));
      const bool ss = shrinkable(up_s(t), low_s(t), vs(t));
      if (!(sa && ss)) keep.push_back(t);
    }
    if (keep.size() != active_.size()) {
      active_.swap(keep);
      std::vector<char> on(static_cast<size_t>(n_), 0);
      for (Index t : active_) on[static_cast<size_t>(t)] = 1;
      inactive_.clear();
      for (Index t = 0; t < n_; ++t)
        if (!on[static_cast<size_t>(t)]) inactive_.push_back(t);
    }
  }

  // Recompute f on the inactive samples from the support vectors, then activate everything.
  void unshrink() {
    if (static_cast<Index>(active_.size()) == n_) return;
    for (Index t : inactive_) f_(t) = 0.0;
    for (Index q = 0; q < n_; ++q) {
      const double b = alpha_(q) - alpha_star_(q);
      if (b == 0.0) continue;
      const R* r = row(q);
      for (Index t : inactive_) f_(t) += b * r[t];
    }
    inactive_.clear();
    active_.resize(static_cast<size_t>(n_));
    for (Index t = 0; t < n_; ++t) active_[static_cast<size_t>(t)] = t;
  }

  // LIBSVM's calculate_rho in the rescaled variables: the mean v over free variables, else the
  // midpoint of the interval of b allowed by the bounded ones.
  double compute_bias() const {
    double sum = 0.0, lo = -kInf, hi = kInf;
    long free = 0;
    for (Index t = 0; t < n_; ++t) {
      const double C = p_.box(t);
      const double a = va(t), s = vs(t);
      // α_t: at 0 → b ≥ a; at C → b ≤ a; free → b = a.
      if (alpha_(t) <= 0.0) lo = std::max(lo, a);
      else if (alpha_(t) >= C) hi = std::min(hi, a);
      else { sum += a; ++free; }
      // α*_t: at 0 → b ≤ s; at C → b ≥ s; free → b = s.
      if (alpha_star_(t) <= 0.0) hi = std::min(hi, s);
      else if (alpha_star_(t) >= C) lo = std::max(lo, s);
      else { sum += s; ++free; }
    }
    if (free > 0) return sum / static_cast<double>(free);
    if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * (lo + hi);
    return std::isfinite(lo) ? lo : (std::isfinite(hi) ? hi : 0.0);
  }

  KktReport kkt_from_f(double b) const {
    // Same quantities as check_kkt, from the maintained f (all samples are active at exit).
    KktReport rep;
    double m = -kInf, M = kInf;
    const double bb = p_.settings.use_bias ? b : 0.0;
    for (Index t = 0; t < n_; ++t) {
      const double C = p_.box(t), a = va(t), s = vs(t);
      auto viol = [&](double x, double g) {
        if (x <= 0.0) return std::max(0.0, -g);
        if (x >= C) return std::max(0.0, g);
        return std::abs(g);
      };
      rep.max_violation = std::max({rep.max_violation, viol(alpha_(t), bb - a), viol(alpha_star_(t), s - bb)});
      if (up_a(t)) m = std::max(m, a);
      if (up_s(t)) m = std::max(m, s);
      if (low_a(t)) M = std::min(M, a);
      if (low_s(t)) M = std::min(M, s);
    }
    rep.dual_gap = p_.settings.use_bias ? std::max(0.0, m - M) : rep.max_violation;
    return rep;
  }

  const KernelMatrix& k_;
  const Problem& p_;
  const SmoSettings& o_;
  Index n_;
  Vector alpha_, alpha_star_, f_, cinv_, diag_;
  std::unique_ptr<BasicKernelRowCache<R>> cache_;
  std::vector<Index> active_, inactive_;
  long iter_ = 0, max_iter_ = 0;
  double equality_ = 0.0;
  bool polished_ = false;
};

void check_start(const Problem& p, const WarmStart& w) {
  if (w.beta.size() != p.size() || w.f.size() != p.size())
    throw std::logic_error("svr: the warm start has " + std::to_string(w.beta.size()) + " multipliers for " +
                      std::to_string(p.size()) + " samples");
  for (Index t = 0; t < p.size(); ++t)
    if (!(std::abs(w.beta(t)) <= p.box(t)) || !std::isfinite(w.f(t)))
      throw std::logic_error("svr: the warm start leaves the box at sample " + std::to_string(t + 1));
}

}  // namespace

Solution solve_smo(const KernelMatrix& kernel, const Problem& problem, const SmoSettings& options, const WarmStart* start) {
  problem.validate();
  options.validate();
  if (kernel.size() != problem.size())
    throw std::logic_error("svr: kernel matrix is " + std::to_string(kernel.size()) + " x " +
                      std::to_string(kernel.size()) + " but there are " + std::to_string(problem.size()) + " samples");
  if (start) check_start(problem, *start);
  if (options.float_rows && !kernel.stored_row(0)) return Smo<float>(kernel, problem, options, start).run();
  return Smo<double>(kernel, problem, options, start).run();
}

}  // namespace apibrm::svr
