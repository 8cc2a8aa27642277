#include "core/kernels/kernel_matrix.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <type_traits>

#include "core/error.h"
#include "core/text.h"

namespace apibrm {

Matrix KernelMatrix::to_dense() const {
  const Index n = size();
  Matrix k(n, n);
  for (Index i = 0; i < n; ++i) compute_row(i, k.col(i).data());  // symmetric: column i = row i
  return k;
}

DenseKernelMatrix::DenseKernelMatrix(Matrix k) : k_(std::move(k)) {
  if (k_.rows() != k_.cols()) throw std::invalid_argument("DenseKernelMatrix: matrix must be square");
}

void DenseKernelMatrix::compute_row(Index i, double* out) const {
  std::copy_n(stored_row(i), k_.rows(), out);
}

template <class Scalar>
BasicKernelRowCache<Scalar>::BasicKernelRowCache(const KernelMatrix& kernel, std::size_t bytes)
    : kernel_(kernel),
      capacity_(std::max<std::size_t>(2, bytes / (sizeof(Scalar) * std::max<std::size_t>(1, static_cast<std::size_t>(kernel.size()))))),
      slot_of_row_(static_cast<std::size_t>(kernel.size()), -1) {
  capacity_ = std::min<std::size_t>(capacity_, static_cast<std::size_t>(std::max<Index>(2, kernel.size())));
}

template <class Scalar>
void BasicKernelRowCache<Scalar>::fill(Index i, Scalar* out) {
  if constexpr (std::is_same_v<Scalar, double>) {
    kernel_.compute_row(i, out);
  } else {
    scratch_.resize(static_cast<std::size_t>(kernel_.size()));
    kernel_.compute_row(i, scratch_.data());
    for (std::size_t t = 0; t < scratch_.size(); ++t) out[t] = static_cast<Scalar>(scratch_[t]);
  }
}

template <class Scalar>
const Scalar* BasicKernelRowCache<Scalar>::row(Index i) {
  const auto ii = static_cast<std::size_t>(i);
  if (slot_of_row_[ii] >= 0) {
    const auto slot = static_cast<std::size_t>(slot_of_row_[ii]);
    lru_.splice(lru_.begin(), lru_, where_[slot]);
    ++hits_;
    return slots_[slot].get();
  }
  ++misses_;
  std::size_t slot;
  if (slots_.size() < capacity_) {
    slot = slots_.size();
    slots_.emplace_back(new Scalar[static_cast<std::size_t>(kernel_.size())]);  // uninitialised: fill() writes it
    row_of_slot_.push_back(i);
    lru_.push_front(slot);
    where_.push_back(lru_.begin());
  } else {
    slot = lru_.back();  // least recently used; never one of the last two requested (capacity >= 2)
    slot_of_row_[static_cast<std::size_t>(row_of_slot_[slot])] = -1;
    row_of_slot_[slot] = i;
    lru_.splice(lru_.begin(), lru_, where_[slot]);
  }
  slot_of_row_[ii] = static_cast<long>(slot);
  Scalar* out = slots_[slot].get();
  fill(i, out);
  // Once per computed row (a vectorised test; the entry is looked up only to name it): a non-finite
  // entry stops the solve where it starts.
  const Index n = kernel_.size();
  if (!Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>>(out, n).allFinite()) {
    const Index j = std::find_if(out, out + n, [](Scalar x) { return !std::isfinite(x); }) - out;
    throw NumericalError("kernel row " + std::to_string(i + 1) + ": entry " + std::to_string(j + 1) + " = " + fmt(out[j]) + " is not finite");
  }
  return out;
}

template class BasicKernelRowCache<double>;
template class BasicKernelRowCache<float>;

}  // namespace apibrm

namespace apibrm::svr {

void SampleKernel::combine(const std::vector<SampleId>& cs, const Vector& w, const std::vector<SampleId>& ids,
                           double* out) const {
  Vector col(static_cast<Index>(ids.size()));
  Eigen::Map<Vector> o(out, static_cast<Index>(ids.size()));
  o.setZero();
  for (size_t j = 0; j < cs.size(); ++j) {
    column(cs[j], ids, col.data());
    o += w(static_cast<Index>(j)) * col;
  }
}

void SampleKernel::block(const std::vector<SampleId>& rows, const std::vector<SampleId>& cols, double* out) const {
  for (size_t j = 0; j < cols.size(); ++j) column(cols[j], rows, out + j * rows.size());
}

}  // namespace apibrm::svr
