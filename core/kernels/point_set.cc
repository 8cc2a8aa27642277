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

}  // namespace apibrm
