// The primal of Appendix 3B (eq. 3.103 with ℓ̃, as primal_newton.h) on a finite orthonormal basis
// e_1..e_m of the feature space (low_rank_svr.h builds it from landmarks): w = Σ_i θ_i e_i, each
// Bellman sample t has coordinates ψ_t = (⟨e_i, Ψ̂_t⟩)_i, and
//   min_{θ, b}  P(θ, b) = ½‖θ‖² + Σ_t C_t ℓ̃(z_t),   z_t = ψ_tᵀθ + c_t b − r_t,
// which is primal_newton.h's problem on the kernel ΨΨᵀ (K̃ projected on the basis's span).
// The finite Newton method (eqs. 3.107-3.110) in these coordinates: with Q the samples on the
// quadratic part of ℓ̃ and D_t = C_t ℓ̃''(z_t),
//   H = [ I + Σ_Q D_t ψ_tψ_tᵀ    Σ_Q D_t c_t ψ_t ]      g = ( θ + Σ_t C_t ℓ̃'(z_t) ψ_t )
//       [ Σ_Q D_t c_t ψ_tᵀ       Σ_Q D_t c_t²    ]          ( Σ_t C_t ℓ̃'(z_t) c_t      ),
// the step −H⁻¹g by the Schur complement in b, an exact line search (line_search.h), then an exact
// search in b alone (which the step cannot move when Q carries no bias weight); finite
// termination when a full step leaves every sample on its part. When 20 steps from the current
// point do not suffice, continuation in Δ (settings.continuation; solve()).
// H is never rebuilt per step: its θ-block is kept and changed by the samples that enter or leave
// Q (a blocked rank-k update, O(k m²)), grown by one row when a basis vector is added (O(|Q| m)),
// and rebuilt from Q only after 100·m changes (rounding). Its Cholesky factor takes a few changes
// as rank-one updates and downdates (O(m²) each) and is refactorised from H otherwise (O(m³),
// independent of n). A step costs O(n·m) for the residuals plus O(min(k m², m³)) for the factor;
// a new sample O(m).
//   requires: psi and column of rank() (size()) entries; t in [0, size()); c ≠ 0, C > 0 and finite;
//             reset_basis: psi of size() rows; settings valid.
//   ensures:  solve() returns converged when a full Newton step leaves every sample on its part of
//             ℓ̃ (the exact minimiser of P), else max_iter; P never increases; a Hessian that is not
//             positive definite is a NumericalError; betas() satisfy |β_t| ≤ C_t.
#pragma once

#include <vector>

#include "core/checkpoint.h"
#include "core/svr/eps_delta_loss.h"
#include "core/svr/settings.h"
#include "core/svr/solution.h"

namespace apibrm::svr {

class LowRankPrimal {
 public:
  LowRankPrimal(bool use_bias, const EpsDeltaLoss& loss, const PrimalSettings& settings)
      : use_bias_(use_bias), loss_(loss), settings_(settings) {}

  Index size() const { return n_; }
  Index rank() const { return m_; }
  // A new sample with coordinates psi (rank() entries), target r, bias coefficient c and box C;
  // returns its index.
  Index add(const Eigen::Ref<const Vector>& psi, double r, double c, double C);
  // Sample t's data replaced.
  void set(Index t, const Eigen::Ref<const Vector>& psi, double r, double c, double C);
  void set_box(Index t, double C);
  // A new basis vector e_{m+1}: column(t) = ⟨e_{m+1}, Ψ̂_t⟩ for every sample; θ_{m+1} = 0, so the
  // function (and P) are unchanged.
  void add_basis(const Eigen::Ref<const Vector>& column);
  void set_point(const Eigen::Ref<const Vector>& theta, double bias);
  // A new basis altogether: psi the samples' coordinates on it (one row each), theta the point in
  // it; H is rebuilt from the kept D_t (O(|Q| m²)) and refactorised.
  void reset_basis(const Matrix& psi, const Vector& theta);
  // Newton steps from the current point until converged or settings.max_iterations; the number
  // taken is added to `iterations`. Info: objective = the dual objective (3.52) at β_t = −C_t ℓ̃'(z_t)
  // on the kernel ΨΨᵀ; kkt_violation = the largest change of a residual that a full Newton step
  // from the returned point makes (0 at the exact minimiser), in units of z; dual_gap = P + D_Δ.
  Status solve(long& iterations);

  Vector theta() const { return theta_.head(m_); }
  double bias() const { return b_; }
  Vector residuals() const;                         // z at the current point
  Matrix coordinates() const { return psi_.topLeftCorner(n_, m_); }  // the samples' ψ_t, one per row
  Vector betas() const;                             // β_t = −C_t ℓ̃'(z_t), whose Σ β_t ψ_t is θ at the optimum
  Info info() const { return info_; }               // of the last solve
  std::size_t memory_bytes() const;
  // Checkpoints, bit for bit (the storage capacities too: the products' rounding depends on them).
  void save(ArchiveWriter& a) const;
  void restore(ArchiveReader& a);

 private:
  struct Step {
    Vector h;      // in θ
    double hb = 0; // in b
    Vector dz;     // the residuals' change per unit step
  };
  void ensure_capacity(Index n, Index m);
  Eigen::Block<const Matrix> psi() const { return psi_.topLeftCorner(n_, m_); }
  void sync_hessian(const Vector& z);                // D_t for the current parts
  void change_weight(Index t, double d);              // sample t's D_t in H becomes d
  bool rank_one(const Vector& v, double sigma);      // LLᵀ += σvvᵀ; false if not positive definite
  void refactor();                                   // L from H
  void rebuild();                                    // H from Q, then L
  Step newton_step(const Vector& z) const;
  bool search_bias(Vector& z);
  Status minimise(long budget, long& taken, double& kkt);
  static constexpr long kWarmSteps = 20;
  Info measure(Status status, long iterations, double kkt) const;

  bool use_bias_;
  EpsDeltaLoss loss_;
  PrimalSettings settings_;
  Index n_ = 0, m_ = 0;
  Matrix psi_;                  // n_ × m_ in a larger block (capacities)
  Vector r_, c_, C_, d_;        // per sample; d_: the D_t counted in L
  Vector theta_;                // m_ entries in use
  double b_ = 0.0;
  Matrix h_;                    // H's θ-block I + Σ_Q D_t ψ_tψ_tᵀ (lower triangle, m_ × m_ in use)
  Matrix l_;                    // its Cholesky factor (lower)
  Vector hb_;                   // Σ_Q D_t c_t ψ_t
  double hbb_ = 0.0;            // Σ_Q D_t c_t²
  long changes_ = 0;            // changes of Q since H was last rebuilt
  bool factor_ok_ = true;
  Info info_;
};

}  // namespace apibrm::svr
