// What the online learner (core/rl/online_api_brm.h) asks of a solver of the API-BRMε dual (3.52)
// whose samples arrive one at a time. Three solvers implement it:
//   IncrementalSvr   (incremental.h)   exact: after every operation, the batch solution of the
//                                      samples held (the reference);
//   DecompositionSvr (decomposition.h) to a tolerance: operations only record the samples, and
//                                      settle() re-solves the same dual, warm-started, until the
//                                      max-violating-pair gap is below the stated tolerance;
//   LowRankSvr       (low_rank_svr.h)  on a Nyström basis: the primal with ℓ̃ on m landmarks,
//                                      re-solved by Newton steps, warm-started, at settle().
// The learner calls settle() before it reads the solution (at every policy period).
#pragma once

#include <cmath>
#include <vector>

#include "core/checkpoint.h"
#include "core/error.h"
#include "core/kernels/kernel_matrix.h"
#include "core/svr/solution.h"

namespace apibrm::svr {

// The contract of every implementation (docs/ARCHITECTURE.md, "Errors"):
//   requires: add() an id known to the kernel store and not to the solver (std::logic_error
//             otherwise), a finite target, c > 0 and 0 < C < ∞ (ConfigError naming the value);
//             update_bound(), replace() and remove() an id the solver holds (std::out_of_range
//             otherwise, from every method alike); load() an empty solver and one target, c, C and
//             β within its box per id (std::logic_error otherwise); restore() see below.
//   ensures:  after settle() (the exact solver: after every operation) info().status is converged
//             and the solution within the solver's accuracy, or max_iter / numerical_failure with
//             every sample in a settled set (E, S or R), never a transient one; info()'s fields
//             mean what solution.h says for this solver.
class OnlineSvr {
 public:
  virtual ~OnlineSvr() = default;
  // A new sample (known to the kernel store) with its target r, bias coefficient c and box C.
  virtual void add(SampleId id, double target, double bias_coef, double box) = 0;
  virtual void update_bound(SampleId id, double box) = 0;
  // Replace old_id by new_id (already in the kernel store) with new data.
  virtual void replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) = 0;
  // Recompute every margin from the kernel and restore the solver's accuracy; returns the samples re-solved.
  virtual Index repair() = 0;
  // Warm start from a solution (β, b) of the same samples; the solver must be empty.
  virtual void load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef, const Vector& box,
                    const Vector& beta, double b) = 0;
  // Bring the solution to the solver's accuracy (the exact solver is always there).
  virtual void settle() {}
  virtual const std::vector<SampleId>& ids() const = 0;
  virtual Vector betas() const = 0;  // in the order of ids()
  // A solver whose Q̂ is not Σ_t β_t Ψ̂_t (the low-rank one: Q̂ lives on its landmarks) gives it as a
  // kernel expansion Q̂(z) = Σ_j alpha_j κ(z, points_j) + bias() and returns true.
  virtual bool expansion(Matrix& /*points*/, Vector& /*alpha*/) const { return false; }
  // The landmarks such an expansion is on (0 for the solvers whose Q̂ is on the samples).
  virtual Index rank() const { return 0; }
  virtual double bias() const = 0;
  virtual Info info() const = 0;
  virtual Index size() const = 0;
  virtual std::size_t memory_bytes() const = 0;
  // Checkpoints: every member that a later operation reads, bit for bit (caches included, their
  // order too), so that a restored solver continues exactly as the saved one would have. restore
  // requires a solver just constructed on the same kernel store (restored first) and settings.
  virtual void save(ArchiveWriter& a) const = 0;
  virtual void restore(ArchiveReader& a) = 0;
};

// add()'s value checks, shared by the three solvers: ConfigError naming the value unless the target
// is finite, c > 0 and 0 < C < ∞.
inline void check_sample_data(double target, double bias_coef, double box) {
  require(std::isfinite(target), "svr target", target, "finite");
  require(box > 0.0 && std::isfinite(box), "svr.C", box, "> 0 and finite");
  require(bias_coef > 0.0 && std::isfinite(bias_coef), "svr bias coefficient", bias_coef, "> 0 and finite");
}

}  // namespace apibrm::svr
