#include "core/kernels/point_set.h"

#include <algorithm>
#include <stdexcept>

namespace apibrm {

Index PointSet::index(const Eigen::Ref<const Vector>& z) {
  if (z.size() != dim_) throw std::invalid_argument("PointSet: point of the wrong dimension");
  // Ref<const Vector> has unit inner stride: its dim_ doubles are contiguous, the key needs no copy.
  std::string key(reinterpret_cast<const char*>(z.data()), sizeof(double) * static_cast<size_t>(dim_));
  auto [it, inserted] = index_.try_emplace(std::move(key), size_);
  if (inserted) {
    if (points_.rows() <= size_) {
      Matrix grown(std::max<Index>(64, 2 * points_.rows()), dim_);
      grown.topRows(size_) = points_.topRows(size_);
      points_.swap(grown);
    }
    points_.row(size_) = z.transpose();
    ++size_;
  }
  return it->second;
}

void PointSet::save(ArchiveWriter& a) const {
  a.put(points_);
  a.put(static_cast<std::int64_t>(size_));
}

void PointSet::restore(ArchiveReader& a) {
  points_ = a.get_matrix();
  size_ = a.get<std::int64_t>();
  if (points_.cols() != dim_ || size_ < 0 || size_ > points_.rows()) throw InputError("checkpoint: a point set of another dimension");
  index_.clear();
  for (Index u = 0; u < size_; ++u) {
    const Vector z = points_.row(u).transpose();
    index_.emplace(std::string(reinterpret_cast<const char*>(z.data()), sizeof(double) * static_cast<size_t>(dim_)), u);
  }
}

}  // namespace apibrm
