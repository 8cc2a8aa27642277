// The Fourier kernel on the circle, the capacity checks' kernel with a known spectrum:
//   k(x, y) = 1 + Σ_{j=1}^{J} 2 j^{−b} cos(2π j (x − y)),   x ∈ [0, 1),
// whose Mercer eigenvalues under the uniform law are 1 and j^{−b} (each twice: cos and sin), so the
// entropy exponent is α = 1/b. Its feature map Φ(x) = (1, √(2 j^{−b}) cos 2πjx, √(2 j^{−b}) sin 2πjx)_j
// gives K = ΦΦᵀ, and FeatureGram serves K's rows without storing it (n × (2J + 1) doubles).
//   requires: b > 1, terms ≥ 1; FeatureGram rows in [0, n).
//   ensures:  fourier_features is x.size() × (2 terms + 1); fourier_eigenvalues has 2 terms + 1
//             entries, descending; FeatureGram(Φ).compute_row(i)[j] == ⟨Φ_i, Φ_j⟩.
#pragma once

#include "core/kernels/kernel_matrix.h"

namespace apibrm::theory {

constexpr int kFourierTerms = 300;

Matrix fourier_features(const Vector& x, double b, int terms = kFourierTerms);
Vector fourier_eigenvalues(double b, int terms = kFourierTerms);

class FeatureGram final : public KernelMatrix {
 public:
  explicit FeatureGram(Matrix features) : phi_(std::move(features)) {}
  Index size() const override { return phi_.rows(); }
  double diagonal(Index i) const override { return phi_.row(i).squaredNorm(); }
  void compute_row(Index i, double* out) const override;

 private:
  Matrix phi_;
};

}  // namespace apibrm::theory
