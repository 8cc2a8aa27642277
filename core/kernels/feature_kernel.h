// Kernels on plain feature vectors, for `apibrm svr` on LIBSVM files (LIBSVM's -t 0 and -t 2):
//   linear  K(x, x') = xᵀx'
//   rbf     K(x, x') = exp(−γ ‖x − x'‖²)
// Rows are computed on demand (the solver caches them), as LIBSVM does.
//   requires: x finite, n × d with n ≥ 1; γ > 0 for rbf; i in [0, n); z of d entries.
//   ensures:  compute_row writes n entries, K symmetric positive semi-definite; against(z) has n.
#pragma once

#include "core/kernels/kernel_matrix.h"

namespace apibrm {

class FeatureKernelMatrix final : public KernelMatrix {
 public:
  enum class Type { linear, rbf };
  // x: n × d, one sample per row.
  FeatureKernelMatrix(Matrix x, Type type, double gamma);

  Index size() const override { return x_.rows(); }
  double diagonal(Index i) const override;
  void compute_row(Index i, double* out) const override;
  // K(x_i, z) for every training sample i.
  Vector against(const Eigen::Ref<const Vector>& z) const;

 private:
  Matrix x_;
  Vector sq_norm_;
  Type type_;
  double gamma_;
};

}  // namespace apibrm
