#include "theory_checks/mixing_calibration.h"

#include <cmath>
#include <random>

#include "theory_checks/mixing.h"

namespace apibrm::theory {

std::vector<CalibrationProcess> calibration_processes() {
  Matrix a(2, 2), b(3, 3), c = Matrix::Zero(5, 5);
  a << 0.8, 0.2, 0.35, 0.65;
  b << 0.5, 0.4, 0.1, 0.1, 0.6, 0.3, 0.3, 0.2, 0.5;
  for (int i = 0; i < 5; ++i) {
    c(i, i) = 0.6;
    c(i, (i + 1) % 5) = 0.3;
    c(i, (i + 4) % 5) = 0.1;
  }
  return {{"2-state chain", a, 0}, {"3-state chain", b, 0}, {"5-state lazy ring", c, 0},
          {"AR(1) phi = 0.5", Matrix(), 0.5}, {"AR(1) phi = 0.8", Matrix(), 0.8}};
}

Vector exact_beta(const CalibrationProcess& p, int lags) {
  if (p.P.size() > 0) return exact_beta_finite_chain(p.P, lags);
  Vector exact(lags);
  for (int l = 0; l < lags; ++l) exact(l) = exact_beta_gaussian_ar1(p.phi, l + 1);
  return exact;
}

Matrix simulate_path(const CalibrationProcess& p, long n, Rng& rng) {
  Matrix path(n, 1);
  if (p.P.size() > 0) {
    const Vector pi = stationary_distribution(p.P);
    std::discrete_distribution<int> start(pi.data(), pi.data() + pi.size());
    std::vector<std::discrete_distribution<int>> rows;
    for (Index i = 0; i < p.P.rows(); ++i) {
      const Vector r = p.P.row(i).transpose();
      rows.emplace_back(r.data(), r.data() + r.size());
    }
    int x = start(rng);
    for (long t = 0; t < n; ++t) {
      path(t, 0) = x;
      x = rows[static_cast<size_t>(x)](rng);
    }
    return path;
  }
  std::normal_distribution<double> g(0.0, 1.0);
  double x = g(rng);
  for (long t = 0; t < n; ++t) {
    path(t, 0) = x;
    x = p.phi * x + std::sqrt(1 - p.phi * p.phi) * g(rng);
  }
  return path;
}

}  // namespace apibrm::theory
