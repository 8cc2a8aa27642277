// The finite Newton method for the primal (3.103) with ℓ̃ (primal_newton.h, eqs. 3.107-3.110).
#include "core/svr/primal_newton.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/svr/kkt.h"
#include "core/svr/line_search.h"

namespace apibrm::svr {
namespace {

double sign(double z) { return z < 0 ? -1.0 : 1.0; }

// The rows of K̃ the solver reads: stored rows in place, otherwise an LRU cache of computed rows.
class Rows {
 public:
  Rows(const KernelMatrix& k, std::size_t bytes) : k_(k) {
    if (!k.stored_row(0)) cache_ = std::make_unique<KernelRowCache>(k, bytes);
  }
  const double* operator()(Index t) {
    if (const double* r = k_.stored_row(t)) return r;
    return cache_->row(t);
  }

 private:
  const KernelMatrix& k_;
  std::unique_ptr<KernelRowCache> cache_;
};

class Newton {
 public:
  Newton(const KernelMatrix& k, const Problem& p, const PrimalSettings& s)
      : p_(p), s_(s), rows_(k, s.cache_bytes), n_(p.size()), beta_(Vector::Zero(n_)), f_(Vector::Zero(n_)) {}

  void start_at(const PrimalStart& st) {
    beta_ = st.beta;
    b_ = p_.settings.use_bias ? st.bias : 0.0;
    f_ = times_k(beta_);
  }

  // Minimises P for `loss` from the current point, counting Newton steps in `iterations`.
  Status minimise(const EpsDeltaLoss& loss, long& iterations) {
    bool restarted = false;
    for (;;) {
      const Vector z = residual();
      if (stationarity(loss, z) <= s_.tolerance) return Status::converged;
      if (iterations >= s_.max_iterations) return Status::max_iter;
      ++iterations;
      double bias_target = b_;
      const Vector h = newton_target(loss, z, bias_target) - beta_;
      const double hb = bias_target - b_;
      const Vector kh = times_k(h);
      const Vector dz = kh + hb * p_.bias_coef;
      const double rho = exact_step(Line{z, dz, p_.box, h.dot(f_), h.dot(kh), loss});
      beta_ += rho * h;
      f_ += rho * kh;
      b_ += rho * hb;
      const bool moved_b = search_bias(loss);
      if (rho == 1.0 && same_parts(loss, z, residual())) return Status::converged;  // finite termination
      if (rho > 0.0 || moved_b) {
        restarted = false;
      } else if (restarted || !representer_restart(loss)) {
        return Status::numerical_failure;  // no descent left, in β nor in its representer form
      } else {
        restarted = true;
      }
    }
  }

  Solution solution(const EpsDeltaLoss& loss, Status status, long iterations) const;

 private:
  Vector residual() const { return f_ + b_ * p_.bias_coef - p_.target; }
  double objective(const EpsDeltaLoss& loss) const {  // P(β, b) from the kept f = K̃β
    const Vector z = residual();
    double value = 0.5 * beta_.dot(f_);
    for (Index t = 0; t < n_; ++t) value += p_.box(t) * loss.value(z(t));
    return value;
  }
  bool representer_restart(const EpsDeltaLoss& loss);
  Vector newton_target(const EpsDeltaLoss& loss, const Vector& z, double& bias_target);
  bool search_bias(const EpsDeltaLoss& loss);
  double stationarity(const EpsDeltaLoss& loss, const Vector& z) const;
  bool same_parts(const EpsDeltaLoss& loss, const Vector& before, const Vector& after) const {
    for (Index t = 0; t < n_; ++t)
      if (loss.part(before(t)) != loss.part(after(t)) ||
          (loss.part(before(t)) != LossPart::tube && sign(before(t)) != sign(after(t))))
        return false;
    return true;
  }
  Vector times_k(const Vector& h) {  // K̃h over the nonzero entries of h
    Vector out = Vector::Zero(n_);
    for (Index t = 0; t < n_; ++t)
      if (h(t) != 0.0) out += h(t) * Eigen::Map<const Vector>(rows_(t), n_);
    return out;
  }

  const Problem& p_;
  const PrimalSettings& s_;
  Rows rows_;
  Index n_;
  Vector beta_, f_;
  double b_ = 0.0;
};

// The Newton step's end point β' (and b'), eq. (3.110) in Chapelle's form (primal_newton.h).
Vector Newton::newton_target(const EpsDeltaLoss& loss, const Vector& z, double& bias_target) {
  Vector target = Vector::Zero(n_);
  std::vector<Index> q, l;
  for (Index t = 0; t < n_; ++t) {
    const LossPart part = loss.part(z(t));
    if (part == LossPart::linear) {
      target(t) = -p_.box(t) * sign(z(t));
      l.push_back(t);
    }
    if (part == LossPart::quadratic) q.push_back(t);
  }
  if (q.empty()) return target;  // b' = b: the bias search moves b
  const Index m = static_cast<Index>(q.size());
  Matrix a(m, m);
  Vector rhs(m), cq(m);
  for (Index i = 0; i < m; ++i) {
    const Index t = q[static_cast<size_t>(i)];
    const double* row = rows_(t);
    for (Index j = 0; j < m; ++j) a(i, j) = row[q[static_cast<size_t>(j)]];
    a(i, i) += 1.0 / (p_.box(t) * loss.curvature(z(t)));  // 1/D_t
    double k_l = 0.0;                                     // (K̃_QL β'_L)_t
    for (const Index j : l) k_l += row[j] * target(j);
    rhs(i) = p_.target(t) + loss.epsilon * sign(z(t)) - k_l;
    cq(i) = p_.bias_coef(t);
  }
  Eigen::LLT<Matrix> llt(a);
  Eigen::LDLT<Matrix> ldlt;
  const bool pd = llt.info() == Eigen::Success;
  if (!pd) ldlt.compute(a);
  auto solve = [&](const Vector& v) -> Vector { return pd ? Vector(llt.solve(v)) : Vector(ldlt.solve(v)); };
  const Vector x = solve(rhs);
  Vector beta_q = x;
  if (p_.settings.use_bias) {
    const Vector y = solve(cq);
    double c_l = 0.0;  // Σ_L c_t β'_t
    for (const Index j : l) c_l += p_.bias_coef(j) * target(j);
    bias_target = (cq.dot(x) + c_l) / cq.dot(y);
    beta_q -= bias_target * y;
  }
  for (Index i = 0; i < m; ++i) target(q[static_cast<size_t>(i)]) = beta_q(i);
  return target;
}

// When K̃ is singular (nearly so on the Bellman kernels of §5.6) the premultiplied step can stall at
// a β that is not the representer of its own f: the step's directional derivative (β + Cℓ̃')ᵀK̃h
// rounds to zero while β_t ≠ −C_t ℓ̃'(z_t) (the stationarity measure stays near 2ε). Then β is
// replaced by that representer, −C_t ℓ̃'(z_t) at the current z, kept unless P rises; true when
// kept, so that the Newton steps go on from it.
bool Newton::representer_restart(const EpsDeltaLoss& loss) {
  const double before = objective(loss);
  const Vector z = residual();
  Vector beta(n_);
  for (Index t = 0; t < n_; ++t) beta(t) = -p_.box(t) * loss.derivative(z(t));
  if (beta == beta_) return false;
  Vector old_beta = beta_, old_f = f_;
  beta_ = beta;
  f_ = times_k(beta_);
  if (objective(loss) <= before) return true;
  beta_ = std::move(old_beta);
  f_ = std::move(old_f);
  return false;
}

// The exact minimisation of P over b alone; true when b moved.
bool Newton::search_bias(const EpsDeltaLoss& loss) {
  if (!p_.settings.use_bias) return false;
  const Vector z = residual();
  double db = 0.0;
  for (Index t = 0; t < n_; ++t) db += p_.box(t) * p_.bias_coef(t) * loss.derivative(z(t));
  if (db == 0.0) return false;
  const Vector dz = -sign(db) * p_.bias_coef;
  const double rho = exact_step(Line{z, dz, p_.box, 0.0, 0.0, loss});
  b_ += -sign(db) * rho;
  return rho > 0.0;
}

// In units of z, as the dual solvers' KKT violation: the distance from z_t to the residuals that
// β_t = −C_t ℓ̃'(z_t) allows (the tube for β_t = 0, one point inside the quadratic part, the ray
// beyond Δ at |β_t| = C_t), and with a bias |∂P/∂b| relative to Σ_t c_t C_t.
double Newton::stationarity(const EpsDeltaLoss& loss, const Vector& z) const {
  double g = 0.0, db = 0.0, weight = 0.0;
  for (Index t = 0; t < n_; ++t) {
    const double C = p_.box(t), b = beta_(t), zt = -sign(b) * z(t);  // zt > 0 on the side β_t allows
    double v;
    if (b == 0.0) {
      v = std::max(0.0, std::abs(z(t)) - loss.epsilon);
    } else {
      const double u = std::abs(b) / C;  // |β_t|/C_t = |ℓ̃'(z_t)| at the optimum
      if (loss.quadratic_only()) v = std::abs(zt - (loss.epsilon + 0.5 * u));
      else if (u < 1.0) v = std::abs(zt - (loss.epsilon + u * (loss.delta - loss.epsilon)));
      else v = std::max(0.0, loss.delta - zt);
    }
    g = std::max(g, v);
    db += C * p_.bias_coef(t) * loss.derivative(z(t));
    weight += C * p_.bias_coef(t);
  }
  return p_.settings.use_bias ? std::max(g, std::abs(db) / weight) : g;
}

Solution Newton::solution(const EpsDeltaLoss& loss, Status status, long iterations) const {
  Solution sol;
  sol.beta = beta_;
  sol.bias = b_;
  const Vector z = residual();
  const double quad = 0.5 * beta_.dot(f_), eps_l1 = p_.settings.epsilon * beta_.cwiseAbs().sum();
  double primal = quad, ridge = 0.0;
  for (Index t = 0; t < n_; ++t) {
    primal += p_.box(t) * loss.value(z(t));
    const double shift = loss.quadratic_only() ? 1.0 / (2.0 * p_.box(t)) : (loss.delta - loss.epsilon) / p_.box(t);
    ridge += 0.5 * shift * beta_(t) * beta_(t);
    const LossPart part = loss.part(z(t));
    sol.sets.push_back(part == LossPart::linear ? SvSet::error : part == LossPart::quadratic ? SvSet::margin
                                                                                            : SvSet::remaining);
  }
  sol.info.status = status;
  sol.info.iterations = iterations;
  sol.info.objective = quad + eps_l1 - p_.target.dot(beta_);
  sol.info.kkt_violation = stationarity(loss, z);
  sol.info.dual_gap = primal + sol.info.objective + ridge;
  if (!std::isfinite(sol.info.objective) || !beta_.allFinite()) sol.info.status = Status::numerical_failure;
  for (SvSet s : sol.sets) {
    if (s == SvSet::margin) ++sol.info.n_margin;
    else if (s == SvSet::error) ++sol.info.n_error;
    else ++sol.info.n_remaining;
  }
  return sol;
}

}  // namespace

EpsDeltaLoss primal_loss(const Problem& problem, const PrimalSettings& settings) {
  return {problem.settings.epsilon, settings.delta_for(problem.settings.epsilon)};
}

Solution solve_primal_newton(const KernelMatrix& kernel, const Problem& problem, const PrimalSettings& settings,
                             const PrimalStart* start) {
  const auto clock = std::chrono::steady_clock::now();
  problem.validate();
  settings.validate(problem.settings.epsilon);
  if (kernel.size() != problem.size()) throw std::logic_error("svr primal: the kernel and the problem differ in size");
  if (start && start->beta.size() != problem.size())
    throw std::logic_error("svr primal: the warm start's β has " + std::to_string(start->beta.size()) +
                      " entries, the problem " + std::to_string(problem.size()));
  const EpsDeltaLoss loss = primal_loss(problem, settings);
  Newton newton(kernel, problem, settings);
  if (start) newton.start_at(*start);
  long iterations = 0;
  if (!start && settings.continuation && !loss.quadratic_only()) {
    // Δ − ε from a tenth of the largest target down by factors of 10: each stage starts the next
    // where few samples change part (a cold start at a tiny Δ − ε puts every sample on the box).
    // A stage is only a starting point: one that stalls hands its point on, and the status is the
    // last stage's (the step budget is shared: once spent, every later stage stops at once).
    const double target_gap = loss.delta - loss.epsilon;
    for (double gap = 0.1 * problem.target.cwiseAbs().maxCoeff(); gap > 10.0 * target_gap; gap /= 10.0)
      newton.minimise(EpsDeltaLoss{loss.epsilon, loss.epsilon + gap}, iterations);
  }
  const Status status = newton.minimise(loss, iterations);
  Solution sol = newton.solution(loss, status, iterations);
  sol.info.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
  return sol;
}

double primal_objective(const KernelMatrix& kernel, const Problem& problem, const EpsDeltaLoss& loss,
                        const Eigen::Ref<const Vector>& beta, double bias) {
  const Vector z = margin(kernel, problem, beta, problem.settings.use_bias ? bias : 0.0);
  const Vector f = z + problem.target - (problem.settings.use_bias ? bias : 0.0) * problem.bias_coef;
  double value = 0.5 * beta.dot(f);
  for (Index t = 0; t < z.size(); ++t) value += problem.box(t) * loss.value(z(t));
  return value;
}

}  // namespace apibrm::svr
