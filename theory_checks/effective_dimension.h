// The capacity exponent α of Assumption 4.3 (eq. 3.3) from the effective dimension
//   N(λ) = tr(K (K + nλ)⁻¹) = Σ_i μ_i / (μ_i + λ),   μ_i the eigenvalues of K/n,
// which the rate proofs use directly (Caponnetto & De Vito 2007: μ_i ∝ i^{−1/α} ⇔ N(λ) ∝ λ^{−α}).
//   Range: λ from λ_lo = log(n)/n to 10 λ_lo, 9 points equally spaced in log λ: the λ ≳ log n / n where
//     N̂ concentrates around the population N (Rudi, Camoriano & Rosasco 2015). The target is the
//     population's slope over that range, α_n = −d log N / d log λ (least squares), which tends to α
//     for a power-law spectrum and to 0 for a Gaussian kernel's (N ∝ log(1/λ)^d).
//   Spectrum: a pivoted Cholesky factor of K (pivoted_cholesky.h) stopped when its residual trace is
//     at most 10⁻² n λ_lo, so N̂ on the range is bracketed within [N̂_G, N̂_G + 0.01] (N̂_G the
//     factor's), or at max_rank pivots with a wider bracket [N̂_G, U]. Since α̂ = −Σ_j w_j log N̂(λ_j),
//     the bracket moves it by at most alpha_truncation = Σ_j |w_j| log(U_j / N̂_G(λ_j)); when that
//     exceeds a tenth of the interval's half-width the interval is widened by it on both sides and
//     marked conservative (more pivots make it a confidence interval again).
//   Bias and interval: N is concave in the covariance operator, so N̂ is biased low by O(1/n) at
//     fixed λ. The delete-a-block jackknife over g = 20 contiguous blocks of the samples in sample order
//     (Künsch 1989: blocks keep a dependent path's correlation) corrects it and gives the interval:
//       α̂ = g α̂(all) − (g − 1) mean_k α̂(−k),  se² = (g − 1)/g Σ_k (α̂(−k) − mean)²,  α̂ ± t_{g−1} se,
//     each α̂(−k) on the same λ points, from the factor's Gram minus block k's (no new factorisation).
//   Verdict: α̂ on the nested sub-samples of n/16, n/4 and n points (each with its own range): falling
//     by more than 10 % at both steps is "super-polynomial" (α = 0⁺: a Gaussian kernel's local exponent
//     d / log(1/λ) falls by log 4 / log(n / log n), 15-25 % per step for n in 10³..10⁵); changing by at
//     most 5 % at both steps is "power law"; otherwise "undecided"; each exponent moved by up to its
//     alpha_truncation against the rule (a truncated factor cannot make a verdict). Below n = 2048 it
//     is not judged.
//   requires: a factor of at least 8 pivots of a sample of n ≥ 64 points (InputError otherwise); level in (0, 1).
//   ensures:  lambda_low < lambda_high; the curve's N at each λ within [N, N_upper]; alpha_low ≤
//             alpha ≤ alpha_high; estimates are identical for every --threads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "theory_checks/pivoted_cholesky.h"

namespace apibrm::theory {

// The λ points of the range at sample size n.
std::vector<double> effective_dimension_lambdas(Index n);
// N(λ) = Σ μ_i / (μ_i + λ) for each λ.
std::vector<double> effective_dimension(const Vector& mu, const std::vector<double>& lambdas);
// −(least-squares slope of log N on log λ).
double effective_dimension_slope(const std::vector<double>& lambdas, const std::vector<double>& dims);

struct DimensionFit {
  Index points = 0;
  double lambda_low = 0.0, lambda_high = 0.0;
  double alpha = 0.0, alpha_low = 0.0, alpha_high = 0.0;
  double alpha_uncorrected = 0.0, standard_error = 0.0;  // before the jackknife; its se
  double alpha_truncation = 0.0;  // the bound Σ_j |w_j| log(U_j / N̂_j) on the factor's effect on α̂
  bool conservative = false;      // the interval widened by alpha_truncation
  std::vector<double> lambdas, dims, dims_upper;
  Vector spectrum;  // the factor's eigenvalues of K/n over these points, descending
};

struct DimensionEstimate {
  Index rank = 0;
  double residual_trace = 0.0;  // of K/n
  DimensionFit fit;             // all n points
  std::vector<DimensionFit> nested;  // n/16, n/4 (empty below 2048 points)
  std::string verdict;          // super-polynomial, power law, undecided, not judged
};

// α̂ and its interval from a factor of K over all its samples [0, n) in sample order (the fit
// estimate_effective_dimension reports as `fit`, without the nested sub-samples of the verdict).
DimensionFit fit_effective_dimension(const PivotedCholesky& factor, double level = 0.95);

// α̂ from a factor of K over its samples [0, n) in sample order; the seed draws the nested sub-samples.
DimensionEstimate estimate_effective_dimension(const PivotedCholesky& factor, std::uint64_t seed, double level = 0.95);

// The residual-trace tolerance that stops the factor for n samples (10⁻² n λ_lo · n: K, not K/n).
double effective_dimension_tolerance(Index n);

}  // namespace apibrm::theory
