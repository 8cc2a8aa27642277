// The tolerance solver of the API-BRMε dual (3.52) for samples that arrive online: a decomposition
// method (Osuna, Freund & Girosi 1997; Joachims 1999), warm-started at the previous solution.
//   add / update_bound / replace / remove  record the change: a new sample enters at β = 0; a β
//     that leaves (a removal, a box that shrinks) is taken up by samples with room, the new ones
//     first, so that Σ c_t β_t = 0 still holds; f = K̃β is kept over every sample.
//   settle()  until the max-violating-pair gap m(β) − M(β) (in units of b, LIBSVM's stopping
//     quantity; without a bias, the largest KKT violation at b = 0) is below `tolerance`:
//       W ← every sample violating (3.64) by more than tolerance/4 at b̂ = (m + M)/2, the largest
//           max_working of them (W holds the max-violating pair);
//       solve the dual over W with the other samples fixed (SMO, smo.h, warm-started at β_W, to
//           tolerance/2);
//       f ← f + K̃(·, W) Δβ_W over every sample (SampleKernel::combine).
//     Then b is LIBSVM's: the mean of the free variables' values of b (else the middle of the
//     interval the bounded ones allow).
// It solves the same problem as IncrementalSvr: where the exact solver keeps every sample at its
// KKT conditions after every operation, this one stops within the stated tolerance of them, at the
// moments the learner reads the solution. Memory: (r, c, C, β, f) per sample and one W × W block.
//   requires: those of OnlineSvr (online_svr.h): ids the kernel serves, each added once; c_t ≠ 0,
//             box C_t > 0; settings valid (tolerance > 0, max_working ≥ 2).
//   ensures:  those of OnlineSvr; after settle() Σ c_t β_t = 0, 0 ≤ ±β_t ≤ C_t, and info().dual_gap
//             below the tolerance unless the status is max_iter.
#pragma once

#include <unordered_map>
#include <vector>

#include "core/kernels/kernel_matrix.h"
#include "core/svr/online_svr.h"
#include "core/svr/settings.h"

namespace apibrm::svr {

class DecompositionSvr final : public OnlineSvr {
 public:
  DecompositionSvr(const SampleKernel& kernel, ProblemSettings problem, DecompositionSettings settings = {});

  void add(SampleId id, double target, double bias_coef, double box) override;
  void update_bound(SampleId id, double box) override;
  void replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) override;
  void remove(SampleId id);
  // f recomputed from the kernel over every sample, then settle(); returns the samples whose β moved.
  Index repair() override;
  void load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef, const Vector& box,
            const Vector& beta, double b) override;
  void settle() override;

  const std::vector<SampleId>& ids() const override { return id_; }
  Vector betas() const override;
  double bias() const override { return b_; }
  // From the maintained f: iterations = working sets solved so far, dual_gap = the max-violating-pair
  // gap m − M, kkt_violation = the largest violation of (3.64) at the returned b.
  Info info() const override;
  Index size() const override { return static_cast<Index>(id_.size()); }
  std::size_t memory_bytes() const override;
  void save(ArchiveWriter& a) const override;
  void restore(ArchiveReader& a) override;
  double margin(SampleId id) const;  // h_t = f_t + c_t b − r_t (3.62), as maintained (after settle())

 private:
  struct Extremes {
    double m, M;  // max over I_up, min over I_low of the values of b (the gap is m − M)
  };
  Index append(SampleId id, double target, double bias_coef, double box);
  void erase_position(Index p);
  Index position(SampleId id) const;  // std::out_of_range for an unknown id
  double take_out(Index p);           // β_p → 0 (f updated), p erased; returns c_p β_p to absorb
  double va(Index t) const { return (r_[t] - f_[t] - p_.epsilon) / c_[t]; }
  double vs(Index t) const { return (r_[t] - f_[t] + p_.epsilon) / c_[t]; }
  Extremes extremes() const;
  double gap(const Extremes& e) const;
  double violation(Index t, double b) const;  // of (3.64) at bias b, in units of b
  std::vector<Index> working_set(const Extremes& e) const;
  Index solve_working_set(const std::vector<Index>& w);  // the number of β that moved
  void apply_delta(const std::vector<Index>& ps, const Vector& delta);  // β_p += δ_p, f updated
  void absorb(double rho);  // moves β of samples with room so that Σ c_t Δβ_t = rho
  void refresh_stale();     // f of the samples added since the last settle()
  double compute_bias() const;

  const SampleKernel& kernel_;
  ProblemSettings p_;
  DecompositionSettings o_;
  std::vector<SampleId> id_;
  std::vector<double> r_, c_, C_, beta_, f_;
  std::vector<char> stale_;  // f not computed yet (added since the last settle)
  std::unordered_map<SampleId, Index> pos_;
  double b_ = 0.0;
  long rounds_ = 0;
  Status status_ = Status::converged;
};

}  // namespace apibrm::svr
