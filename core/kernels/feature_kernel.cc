#include "core/kernels/feature_kernel.h"

#include <algorithm>

#include "core/kernels/fast_exp.h"

namespace apibrm {

FeatureKernelMatrix::FeatureKernelMatrix(Matrix x, Type type, double gamma)
    : x_(std::move(x)), sq_norm_(x_.rowwise().squaredNorm()), type_(type), gamma_(gamma) {}

double FeatureKernelMatrix::diagonal(Index i) const {
  return type_ == Type::linear ? sq_norm_(i) : 1.0;
}

void FeatureKernelMatrix::compute_row(Index i, double* out) const {
  Eigen::Map<Vector> row(out, x_.rows());
  row.noalias() = x_ * x_.row(i).transpose();
  if (type_ == Type::rbf) {
    for (Index j = 0; j < x_.rows(); ++j) out[j] = gamma_ * std::max(0.0, sq_norm_(i) + sq_norm_(j) - 2.0 * out[j]);
    exp_neg_array(out, out, static_cast<long>(x_.rows()));
    out[i] = 1.0;
  }
}

Vector FeatureKernelMatrix::against(const Eigen::Ref<const Vector>& z) const {
  Vector k = x_ * z;
  if (type_ == Type::rbf) {
    const double zz = z.squaredNorm();
    for (Index j = 0; j < x_.rows(); ++j) k(j) = gamma_ * std::max(0.0, sq_norm_(j) + zz - 2.0 * k(j));
    exp_neg_array(k.data(), k.data(), static_cast<long>(k.size()));
  }
  return k;
}

}  // namespace apibrm
