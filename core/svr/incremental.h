// Exact incremental and decremental solver of the API-BRMε dual (3.52), thesis §3.12 and C.7
// (Ma, Theiler & Perkins 2003, "accurate online SVR", with the per-sample bias coefficients c_t and
// box bounds C_t of docs/ARCHITECTURE.md, "The math contract"). Every operation moves one multiplier β_c along the exact solution path,
// keeping every other sample at its KKT conditions (3.64), so that after each operation the
// solution equals the batch solution of the same sample set.
//   add(id, r, c, C)     new sample, β_c driven from 0 (cases [1]-[5] of §3.12)
//   remove(id)           β_c driven to 0, then the sample is dropped (the decremental algorithm)
//   update_target / update_bound / replace   remove, then add again with the new data
// On the margin set S the bordered matrix B = [[0, c_Sᵀ], [c_S, K̃_SS]] (without bias: K̃_SS) has
// its inverse R kept by the rank-one formulas (3.96) (a sample leaves S) and (3.97)-(3.98) (one
// joins S). Along a step Δβ_c: [Δb; Δβ_S] = β̂ Δβ_c with β̂ = −R [c_c; K̃_Sc] (3.90-3.92), and every
// margin moves by Δh_i = γ_i Δβ_c with γ_i = K̃_ic + K̃_iS β̂_S + c_i β̂_b (3.94-3.95).
// With a bias and an empty S, β_c cannot move alone (Σ c_t β_t = 0); then b moves until a sample
// enters S (the "first support vector" case, eq. C.93).
// Memory: h, β and the data of every sample; the kernel columns of S (n × |S|); R; an LRU cache of
// columns of samples outside S (those that left S, or were computed for a removal), bounded by
// cache_bytes and kept exact as samples come and go; never the n × n kernel.
// Settings: ProblemSettings (ε, bias) as the batch solver, IncrementalSettings (settings.h).
// Safeguards: every `refactor_every` changes of S, R is checked against B on a few columns and
// refactorised from K̃_SS when the residual exceeds 1e-9 (and every tenth check); repair()
// recomputes every margin exactly and re-adds any sample that drifted out of KKT.
#pragma once

#include <limits>
#include <list>
#include <unordered_map>
#include <vector>

#include "core/kernels/kernel_matrix.h"
#include "core/svr/online_svr.h"
#include "core/svr/settings.h"
#include "core/svr/solution.h"

namespace apibrm::svr {


class IncrementalSvr final : public OnlineSvr {
 public:
  IncrementalSvr(const SampleKernel& kernel, ProblemSettings problem, IncrementalSettings settings = {});

  // Requires: the sample known to the kernel store and not to the solver (std::logic_error
  // otherwise); a finite target, c > 0, 0 < C < ∞ (ConfigError otherwise, naming the value).
  // Every method below that takes an id requires it to be in the solver: std::out_of_range otherwise.
  // Ensures: status() converged and every sample at its KKT conditions, or, when the path stopped
  // (numerical_failure, or max_iter after IncrementalSettings::max_path_steps segments), the moving
  // sample settled in R (β = 0) or E (β held) for repair() to re-add.
  void add(SampleId id, double target, double bias_coef, double box) override;
  void remove(SampleId id);
  void update_target(SampleId id, double target);
  void update_bound(SampleId id, double box) override;
  // Replace old_id by new_id (already in the kernel store) with new data.
  void replace(SampleId old_id, SampleId new_id, double target, double bias_coef, double box) override;
  // Recompute all margins from the kernel, refactorise R, re-add samples out of KKT; returns how many.
  Index repair() override;
  // Warm start from a batch solution (β, b) of the same samples (e.g. D₀ solved by SMO): sets are
  // read off β, margins computed exactly, then repair() re-adds whatever violates KKT by more than
  // kkt_tolerance. The solver must be empty.
  void load(const std::vector<SampleId>& ids, const Vector& target, const Vector& bias_coef, const Vector& box,
            const Vector& beta, double b) override;
  // Bytes held by the solver's own arrays (S columns with their capacity, R, per-sample data).
  std::size_t memory_bytes() const override;
  void save(ArchiveWriter& a) const override;
  void restore(ArchiveReader& a) override;

  Index size() const override { return static_cast<Index>(id_.size()); }
  bool contains(SampleId id) const { return pos_.count(id) > 0; }
  const std::vector<SampleId>& ids() const override { return id_; }
  double beta(SampleId id) const;
  Vector betas() const override;  // in the order of ids()
  // β, b and the sets in the order of ids(), with info(): the same Solution as solve_smo.
  Solution solution() const;
  double bias() const override { return b_; }
  double margin(SampleId id) const;  // h_t (3.62) as maintained
  SvSet set(SampleId id) const;
  Info info() const override;  // objective from the maintained margins, |S| |E| |R|, KKT violation, status
  Status status() const { return status_; }
  long operations() const { return operations_; }
  long steps() const { return steps_; }  // path segments (migrations) taken so far
  long zero_steps() const { return zero_steps_; }  // of which of length 0 (ties, degenerate)

 private:
  enum : signed char { kRemaining = 0, kMargin = 1, kError = 2, kMoving = 3 };
  enum class Mode { add, remove };
  // One add or remove in progress: the moving sample pc, its direction q and kernel column, the
  // sensitivities of the current segment (γ = ∂h/∂β_c, bh = ∂(b, β_S)/∂β_c) and the samples found
  // linearly dependent on S during the operation (not offered to S again).
  struct Path {
    Index pc;
    Mode mode;
    double q, scale;
    const Vector& kc;
    Vector gamma, bh;
    std::vector<char> dependent;
    bool b_only = false;  // S is empty and there is a bias: only b can move
  };
  // The first event along the segment: its kind, step length λ ≥ 0 and the sample concerned.
  // Ties in λ go to the event of the lowest sample position (the moving sample's first), Bland's
  // rule: at a degenerate point, where several margins sit on the tube's edge with β = 0, choosing
  // by S's order cycled through zero-length steps without end (the bicycle at σ = 0.375, seed 13).
  enum class Event { none, c_margin, c_bound, c_zero, s_to_e, s_to_r, to_s };
  struct NextEvent {
    Event kind = Event::none;
    double lambda = std::numeric_limits<double>::infinity();
    Index who = -1;
    Index rank = std::numeric_limits<Index>::max();  // the tie-break: the sample's position (−1: the moving one)
    void offer(double l, Event k, Index w, Index position);
  };
  Index append(SampleId id, double target, double bias_coef, double box);
  Index position(SampleId id, const char* operation) const;  // std::out_of_range for an unknown id
  void drive(Index pc, Mode mode, const Vector& kc);
  void settle(std::size_t p, Mode mode);
  void sensitivities(Path& path);
  NextEvent next_event(const Path& path) const;
  void apply_step(const Path& path, double step);
  bool migrate(Path& path, const NextEvent& e);  // true: the operation is complete
  void column_of(Index p, Vector& out);
  bool s_insert(Index p, const Vector& kp, double side);  // false: p is linearly dependent on S
  void s_erase(Index j);
  void refactor();
  void check_or_refactor();
  void recompute_margins();  // exact h from the kernel, then refactor()
  void erase_position(Index p);
  double violation(Index t) const;
  void ensure_capacity(Index rows, Index cols);
  // LRU column cache (columns over the current positions, kept exact through appends and erases).
  // (std::vector: one entry is pushed or popped per add or remove, amortised O(1) without copying.)
  const std::vector<double>* cached(SampleId id);
  void cache_put(SampleId id, const Eigen::Ref<const Vector>& col);
  std::list<std::pair<SampleId, std::vector<double>>> cache_;
  std::unordered_map<SampleId, std::list<std::pair<SampleId, std::vector<double>>>::iterator> cache_index_;
  std::size_t cache_hits_ = 0, cache_misses_ = 0;

 public:
  std::size_t cache_hits() const { return cache_hits_; }
  std::size_t cache_misses() const { return cache_misses_; }

 private:

  const SampleKernel& kernel_;
  ProblemSettings p_;
  IncrementalSettings o_;
  int off_;  // 1 with a bias (row/column 0 of R is b), else 0
  std::vector<SampleId> id_;
  std::vector<double> r_, c_, C_, beta_, h_;
  std::vector<signed char> set_;
  std::vector<signed char> side_;  // margin SVs: the allowed sign of β (+1: h = −ε, −1: h = +ε)
  std::unordered_map<SampleId, Index> pos_;
  std::vector<Index> s_pos_;   // positions of the margin set, in R's order
  std::vector<Index> s_index_; // per position: index in s_pos_, or −1
  Matrix scol_;                // scol_(i, j) = K̃(position i, S member j); capacity ≥ n × |S|
  Matrix Rbuf_;      // storage of R with spare capacity; R = Rbuf_.topLeftCorner(rn_, rn_)
  Index rn_ = 0;
  auto R() { return Rbuf_.topLeftCorner(rn_, rn_); }
  auto R() const { return Rbuf_.topLeftCorner(rn_, rn_); }
  void r_reserve(Index m);
  double b_ = 0.0;
  long changes_since_refactor_ = 0;
  long checks_ = 0;
  long operations_ = 0;
  long steps_ = 0;
  long zero_steps_ = 0;
  Status status_ = Status::converged;
};

}  // namespace apibrm::svr
