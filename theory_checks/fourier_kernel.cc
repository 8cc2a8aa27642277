// The Fourier kernel with a known Mercer spectrum (fourier_kernel.h).
#include "theory_checks/fourier_kernel.h"

#include <cmath>
#include <numbers>

namespace apibrm::theory {

Matrix fourier_features(const Vector& x, double b, int terms) {
  Matrix phi(x.size(), 2 * terms + 1);
  phi.col(0).setOnes();
  for (int j = 1; j <= terms; ++j) {
    const double scale = std::sqrt(2 * std::pow(j, -b));
    phi.col(2 * j - 1) = scale * (2 * std::numbers::pi * j * x.array()).cos().matrix();
    phi.col(2 * j) = scale * (2 * std::numbers::pi * j * x.array()).sin().matrix();
  }
  return phi;
}

Vector fourier_eigenvalues(double b, int terms) {
  Vector mu(2 * terms + 1);
  mu(0) = 1.0;
  for (int j = 1; j <= terms; ++j) mu(2 * j - 1) = mu(2 * j) = std::pow(j, -b);
  return mu;
}

void FeatureGram::compute_row(Index i, double* out) const {
  Eigen::Map<Vector>(out, phi_.rows()) = phi_ * phi_.row(i).transpose();
}

}  // namespace apibrm::theory
