// The low-rank solver of online API-BRMε (online.solver = "low_rank"): Q̂ restricted to the span of
// m landmarks (a Nyström basis, core/kernels/nystrom_basis.h), its policy evaluation the primal of
// Appendix 3B with ℓ̃ (eq. 3.103; low_rank_primal.h) in the basis's coordinates, re-solved by
// warm-started Newton steps at every policy period. Between periods add / replace / update_bound
// only record; settle() then
//   1. computes the new samples' coordinates on the current basis (O(m·(terms·d + m)) each),
//   2. offers the points that arrived since the last period to the landmark rule (pivoted
//      Cholesky, at most online.rank landmarks, residual above online.rank_tolerance),
//   3. extends every sample by its coordinates on the new landmarks (O(n·m) per landmark; the old
//      coordinates stay: the basis only grows) and the kept Hessian factor by one row each,
//   4. with LandmarkRule::reselect (online.landmarks = "reselect"), once m has reached online.rank, each
//      time the arrivals since the last choice have doubled: chooses the m landmarks again by
//      pivoted Cholesky over all the samples' points (O(N·m·(m + d)) for N points), recomputes every
//      sample's coordinates (O(n·m²)), projects Q̂ on the new span for θ and rebuilds H (O(|Q|·m²)),
//      so O(m²) per sample amortised; without it the first m landmarks stay, a basis of the
//      earliest data only,
//   5. takes Newton steps from the previous period's (θ, b) until the stopping rule.
// The samples' dual variables are β_t = −C_t ℓ̃'(z_t) (the error and margin sets from ℓ̃'s parts);
// Q̂'s kernel expansion lives on the landmarks (expansion()), not on the samples.
// As Δ → ε and m → the number of distinct points (tolerance → 0) it tends to the exact dual's
// solution (tests/core/svr/low_rank_svr_test.cc).
// Contract: online_svr.h's (an unknown id is std::out_of_range, a non-empty load() std::logic_error).
// Info (of the last settle()): iterations = Newton steps, dual_gap = the duality gap P + D_Δ,
// kkt_violation = the largest residual change a full Newton step makes (low_rank_primal.h). A Hessian
// that is not positive definite (non-finite data) is a NumericalError.
//   requires: those of OnlineSvr; ids the store holds.
//   ensures:  those of OnlineSvr; rank() ≤ settings' rank and never shrinks between reselections;
//             expansion() gives the landmarks and α = L⁻ᵀθ (Q̂ = Σ_j α_j κ(·, l_j) + b).
#pragma once

#include <unordered_map>
#include <vector>

#include "core/kernels/nystrom_basis.h"
#include "core/kernels/sample_stores.h"
#include "core/svr/low_rank_primal.h"
#include "core/svr/online_svr.h"

namespace apibrm::svr {

class LowRankSvr final : public OnlineSvr {
 public:
  LowRankSvr(const BellmanSampleStore& store, const ProblemSettings& problem, const LowRankSettings& settings);

  void add(SampleId id, double target, double bias_coef, double box) override;
  void update_bound(SampleId id, double box) override;
  void replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) override;
  Index repair() override { return 0; }  // every residual is recomputed at every settle()
  void load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef, const Vector& box,
            const Vector& beta, double b) override;
  void settle() override;
  const std::vector<SampleId>& ids() const override { return ids_; }
  Vector betas() const override { return primal_.betas(); }
  double bias() const override { return primal_.bias(); }
  Info info() const override { return primal_.info(); }
  Index size() const override;
  std::size_t memory_bytes() const override { return primal_.memory_bytes() + basis_.memory_bytes(); }
  bool expansion(Matrix& points, Vector& alpha) const override;
  Index rank() const override { return basis_.rank(); }
  void save(ArchiveWriter& a) const override;
  void restore(ArchiveReader& a) override;

 private:
  struct Pending {
    SampleId id;
    double target, bias_coef, box;
    Index slot;  // −1: a new sample; else the slot whose sample it replaces
  };
  Pending* pending(SampleId id);
  void take_pending();       // step 1
  void grow_basis();         // steps 2-3
  void reselect();           // step 4
  Vector coordinates(SampleId id) const;

  const BellmanSampleStore& store_;
  LowRankSettings settings_;
  NystromBasis basis_;
  LowRankPrimal primal_;
  std::vector<SampleId> ids_;                      // by slot of primal_
  std::unordered_map<SampleId, Index> slot_;
  std::vector<Pending> pending_;
  Index seen_points_ = 0;                          // store points already offered to the landmark rule
  long iterations_ = 0;                            // Newton steps over the run
  long arrivals_ = 0;                              // samples added or replaced over the run
  long reselect_at_ = 0;                           // step 4 when arrivals_ reaches this (0: m below the cap)
};

}  // namespace apibrm::svr
