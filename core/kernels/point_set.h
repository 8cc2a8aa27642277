// The deduplicated state-action points z = (φ(s), ψ(a)) over which Bellman features are expanded
// (Ψ̂_t = Σ_k coef_tk Φ(z_{u_tk}), bellman_kernel.h). Both Bellman-kernel representations use it:
// BellmanExpansionBuilder (a fixed data set, batch solver) and BellmanSampleStore (a growing set,
// incremental solver). Points equal byte for byte are one point, so a finite domain has at most
// |S||A| of them whatever n is.
//   requires: z of dim() entries (std::invalid_argument otherwise: our bug); restore into a set
//             of the same dimension.
//   ensures:  index(z) == index(z') iff z and z' are equal byte for byte; indices are 0, 1, ...
//             in order of first appearance and never change.
#pragma once

#include <string>
#include <unordered_map>

#include "core/checkpoint.h"
#include "core/types.h"

namespace apibrm {

class PointSet {
 public:
  explicit PointSet(int dim) : dim_(dim), points_(0, dim) {}
  // The index of z, added if new. Throws std::invalid_argument when z has the wrong dimension.
  Index index(const Eigen::Ref<const Vector>& z);
  Index size() const { return size_; }
  int dim() const { return dim_; }
  // Rows 0..size()−1 are the points; the matrix has spare rows (capacity grows geometrically).
  const Matrix& storage() const { return points_; }
  // Checkpoints: the storage with its capacity; restore requires a set of the same dimension.
  void save(ArchiveWriter& a) const;
  void restore(ArchiveReader& a);

 private:
  int dim_;
  Matrix points_;
  Index size_ = 0;
  std::unordered_map<std::string, Index> index_;
};

}  // namespace apibrm
