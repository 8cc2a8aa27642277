// Row access to a symmetric n × n kernel (Gram) matrix, the one thing the SVR solvers need.
//   KernelMatrix      — the contract: size, diagonal, compute row i.
//   DenseKernelMatrix — a stored matrix; rows are read in place, never copied.
//   KernelRowCache    — an LRU cache of computed rows (LIBSVM-style); the two most recently
//                       requested rows always stay valid, so an SMO step can hold rows i and j.
#pragma once

#include <cstddef>
#include <list>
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

class KernelRowCache {
 public:
  // Keeps at most max(2, bytes / (8 n)) rows.
  KernelRowCache(const KernelMatrix& kernel, std::size_t bytes);
  const double* row(Index i);
  std::size_t capacity_rows() const { return capacity_; }
  std::size_t hits() const { return hits_; }
  std::size_t misses() const { return misses_; }

 private:
  const KernelMatrix& kernel_;
  std::size_t capacity_;
  std::vector<std::vector<double>> slots_;           // row storage
  std::vector<long> slot_of_row_;                    // -1 when not cached
  std::vector<Index> row_of_slot_;
  std::list<std::size_t> lru_;                       // front = most recent slot
  std::vector<std::list<std::size_t>::iterator> where_;
  std::size_t hits_ = 0, misses_ = 0;
};

}  // namespace apibrm
