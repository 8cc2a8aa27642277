// A test of the thesis' mixing assumption (Assumption 4.2 with exponential β-mixing, lines 6308-6333:
// β(a) ≤ β₀ exp(−b a^κ)) on the lags a = 1..L that `check mixing` estimates, one-sided and
// simultaneous over the lags, from the bootstrap replicates its intervals are made of:
//   H₀: β(a) ≤ B(a) = β₀ exp(−b a^κ) for every a = 1..L;
//   s_a  the replicates' standard deviation of β̂*(a), m_a their mean, β_w(a) the β of the law they are
//        drawn from (the fitted chain's exact β for the chain bootstrap, β̂ itself for the block one);
//   β̃(a) = β̂(a) − (m_a − β_w(a)), the bias-corrected estimate;  T = max_a (β̃(a) − B(a)) / s_a;
//   T*_r = max_a (β̂*_r(a) − m_a) / s_a;   p = (1 + #{r: T*_r ≥ T}) / (1 + R).
// Its dual: for the given β₀ and κ, rate_upper = the largest b the test does not reject at `level`
// (T(b) is increasing in b; found by bisection), an upper confidence bound for the rate: +∞ when no
// b is rejected, 0 when b = 0 already is.
// Under H₀, β̃(a) − B(a) ≤ β̃(a) − β(a) at every lag, so T is below the max-t statistic of the
// corrected estimator's errors, whose law the centred replicates approximate (DEVIATIONS T20): the size is at most the nominal one
// where that approximation holds (asymptotically exact when β(a) = B(a) at the lag that decides),
// conservative where β is strictly below B. Where the plug-in sits on a kink (a cell with
// P^a(x, y) = π(y) exactly) the bootstrap misses its bias and the test is too liberal (DEVIATIONS T19).
//   requires: replicates non-empty, each of beta's size; world and beta of one size; beta0 > 0, b ≥ 0, kappa > 0;
//             level in (0, 1).
//   ensures:  p in (0, 1]; worst_lag the lag of the maximum in T (1-based).
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace apibrm::theory {

struct MixingRateNull {
  double beta0 = 1.0, b = 0.0, kappa = 1.0;
};
MixingRateNull parse_mixing_rate_null(const std::string& text);  // "B0,B,KAPPA"; ConfigError naming --test-rate

struct MixingRateTest {
  bool run = false;
  MixingRateNull null;
  double statistic = 0.0, p_value = 1.0;
  int worst_lag = 0;
  double rate_upper = 0.0;
};

MixingRateTest test_mixing_rate(const std::vector<Vector>& replicates, const Vector& world, const Vector& beta, const MixingRateNull& null,
                                double level);

}  // namespace apibrm::theory
