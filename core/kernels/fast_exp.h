// exp(−d) for d ≥ 0, vectorisable: the exponential of the RBF kernels' fast paths (the rows of
// FeatureKernelMatrix, the certified greedy action of core/rl/certified_greedy.h).
//   n = round(−d / ln 2) by the 1.5·2⁵² shift, r = −d − n ln 2 (Cody-Waite, two parts),
//   e^r by its Taylor polynomial of degree 13 (|r| ≤ ½ ln 2: truncation below 10⁻¹⁷), times 2ⁿ
//   written into the exponent bits; 0 for d > 700 (e^−700 ≈ 10⁻³⁰⁴).
// Within 1 ulp of std::exp on [0, 700] (tests/core/kernels/fast_exp_test.cc). exp_neg is inline and
// branch-free so that loops around it vectorise; exp_neg_array is compiled for AVX-512, AVX2 and
// the baseline and picks one at run time: the same polynomial and operations in each, and core/ is
// compiled with -ffp-contract=off (no multiply-add is fused), so the same bits on every machine.
//   requires: d ≥ 0 (a squared distance times γ); exp_neg_array: n ≥ 0 entries at d and out.
//   ensures:  exp_neg(d) ∈ [0, 1], within 1 ulp of std::exp(−d) for d ≤ 700, 0 beyond (a NaN d
//             gives 0 too: the callers check their inputs for non-finite values).
#pragma once

#include <bit>
#include <cstdint>
#include <initializer_list>

namespace apibrm {

inline double exp_neg(double d) {
  const double x = -d, shifter = 0x1.8p52;
  const double t = x * 1.4426950408889634 + shifter;
  const double n = t - shifter;
  const double r = (x - n * 0.693147180369123816490) - n * 1.90821492927058770002e-10;
  double p = 1.0 / 6227020800.0;
  for (double c : {1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0,
                   1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0})
    p = p * r + c;
  const std::uint64_t bits = (std::bit_cast<std::uint64_t>(t) << 52) + (std::uint64_t{1023} << 52);
  return d <= 700.0 ? p * std::bit_cast<double>(bits) : 0.0;
}

// out[k] = exp_neg(d[k]) for k < n (out may be d).
void exp_neg_array(const double* d, double* out, long n);

}  // namespace apibrm
