// Capacity of the hypothesis space (thesis Assumption 4.3, the metric-entropy exponent α of eq. 3.3)
// estimated from the eigenvalue decay of a Gram matrix on the sample: if the empirical eigenvalues
// of K/n decay as λ_i ∝ i^{−b}, the entropy exponent is α = 1/b (Steinwart & Christmann, ch. 7).
//   Window (the rule): i from 2 to min(n/4, the last i with λ_i > 1e-8 λ_1), skipping the first
//   eigenvalue (the mean) and the numerical floor. b̂: least squares of log λ_i on log i there.
//   Interval: subsampling without replacement (m = n/2 points, `replicates` times) — the percentile
//   interval of 1/b̂ over the subsamples, each refitted with the same rule.
//   requires: K square, symmetric, finite and non-empty; a spectrum of at least 8 eigenvalues with
//             3 or more in the window (InputError otherwise); replicates ≥ 0, level in (0, 1);
//             gram(idx) square of idx.size().
//   ensures:  spectrum of K's size, descending, ≥ 0; 1 ≤ first < last; α = 1/b; with replicates
//             > 0 an interval [alpha_low, alpha_high] of percentiles (it need not hold α: a spread).
#pragma once

#include <functional>

#include "core/types.h"

namespace apibrm::theory {

// Eigenvalues of the symmetric matrix K/n, descending (negative round-off clipped to 0).
Vector gram_spectrum(const Matrix& K);

struct DecayFit {
  double b = 0.0;        // λ_i ∝ i^{−b}
  double alpha = 0.0;    // 1/b
  int first = 0, last = 0;  // the window, 1-based indices
};

// Fits over [first, last] (1-based); 0 picks the window by the rule above.
DecayFit fit_eigen_decay(const Vector& spectrum, int first = 0, int last = 0);

struct CapacityEstimate {
  DecayFit fit;
  double alpha_low = 0.0, alpha_high = 0.0;
  Vector spectrum;
};

// gram(indices) returns the Gram matrix of those sample points.
CapacityEstimate estimate_capacity(Index n, const std::function<Matrix(const std::vector<Index>&)>& gram, int replicates,
                                   std::uint64_t seed, double level = 0.95);

}  // namespace apibrm::theory
