// How the two SVR solvers read the kernel, side by side:
//   KernelMatrix      — the batch solver's contract (smo.h): a fixed set of n samples indexed
//                       0..n−1; size, diagonal, compute row i. Implemented by DenseKernelMatrix,
//                       FeatureKernelMatrix (LIBSVM's kernels) and BellmanKernel (K̃ of a data set).
//   svr::SampleKernel — the incremental solver's contract (incremental.h): samples come and go, so
//                       they are named by stable ids handed out by a store, and the solver asks for
//                       the column K(·, c) over the ids it currently holds, or one entry.
//                       Implemented by BellmanSampleStore and PointSampleStore (sample_stores.h).
// Both compute the same K̃_tp = ⟨Ψ̂_t, Ψ̂_p⟩ for Bellman samples over the same deduplicated points
// (point_set.h); neither ever stores an n × n matrix unless asked to (DenseKernelMatrix).
//   DenseKernelMatrix — a stored matrix; rows are read in place, never copied.
//   KernelRowCache    — an LRU cache of computed rows (LIBSVM-style); the two most recently
//                       requested rows always stay valid, so an SMO step can hold rows i and j.
//                       FloatKernelRowCache keeps them in float, as LIBSVM does.
//   requires: row and column indices in [0, size()) (ids the store holds); out with room for
//             size() (ids.size(), rows·cols) doubles; DenseKernelMatrix's matrix square and symmetric.
//   ensures:  compute_row(i)[j] == compute_row(j)[i]; a cache's row(i) equals compute_row(i) (float:
//             each entry rounded once) and stays valid until two more rows are requested.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <vector>

#include "core/types.h"

namespace apibrm {

class KernelMatrix {
 public:
  virtual ~KernelMatrix() = default;
  virtual Index size() const = 0;
  virtual double diagonal(Index i) const = 0;
  // Writes K(i, 0..n-1) into out.
  virtual void compute_row(Index i, double* out) const = 0;
  // Rows stored in memory (column-major symmetric storage); nullptr when rows must be computed.
  virtual const double* stored_row(Index) const { return nullptr; }
  Matrix to_dense() const;
};

class DenseKernelMatrix final : public KernelMatrix {
 public:
  explicit DenseKernelMatrix(Matrix k);  // must be symmetric
  Index size() const override { return k_.rows(); }
  double diagonal(Index i) const override { return k_(i, i); }
  void compute_row(Index i, double* out) const override;
  const double* stored_row(Index i) const override { return k_.data() + i * k_.rows(); }
  const Matrix& matrix() const { return k_; }

 private:
  Matrix k_;
};

// Rows are stored as Scalar: double (KernelRowCache, the default: exact rows) or float
// (FloatKernelRowCache, LIBSVM's Qfloat: half the memory per row, each entry rounded once from the
// double row). Slots are allocated uninitialised, when first needed.
template <class Scalar>
class BasicKernelRowCache {
 public:
  // Keeps at most max(2, bytes / (sizeof(Scalar) n)) rows.
  BasicKernelRowCache(const KernelMatrix& kernel, std::size_t bytes);
  const Scalar* row(Index i);
  std::size_t capacity_rows() const { return capacity_; }
  std::size_t hits() const { return hits_; }
  std::size_t misses() const { return misses_; }

 private:
  void fill(Index i, Scalar* out);
  const KernelMatrix& kernel_;
  std::size_t capacity_;
  std::vector<std::unique_ptr<Scalar[]>> slots_;     // row storage
  std::vector<double> scratch_;                      // a double row (float caches only)
  std::vector<long> slot_of_row_;                    // -1 when not cached
  std::vector<Index> row_of_slot_;
  std::list<std::size_t> lru_;                       // front = most recent slot
  std::vector<std::list<std::size_t>::iterator> where_;
  std::size_t hits_ = 0, misses_ = 0;
};
using KernelRowCache = BasicKernelRowCache<double>;
using FloatKernelRowCache = BasicKernelRowCache<float>;

}  // namespace apibrm

namespace apibrm::svr {

using SampleId = std::uint64_t;

class SampleKernel {
 public:
  virtual ~SampleKernel() = default;
  // K(ids[k], c) for every k, written into out (size ids.size()).
  virtual void column(SampleId c, const std::vector<SampleId>& ids, double* out) const = 0;
  virtual double entry(SampleId a, SampleId b) const = 0;
  // out[k] = Σ_j w(j) K(ids[k], cs[j]): a weighted sum of columns (the default: column by column).
  virtual void combine(const std::vector<SampleId>& cs, const Vector& w, const std::vector<SampleId>& ids,
                       double* out) const;
  // The block K(rows[i], cols[j]), column-major (the default: column by column).
  virtual void block(const std::vector<SampleId>& rows, const std::vector<SampleId>& cols, double* out) const;
};

}  // namespace apibrm::svr
