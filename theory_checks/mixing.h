// β-mixing coefficients of a stationary sample path (thesis Assumption 4.2 and eq. 4.2; §4.8 "estimate
// the β-mixing coefficients from one sample path"; McDonald, Shalizi & Schervish [58]).
//   β(a) = E sup_B |P(B | σ(X_{≤0})) − P(B)| over B ∈ σ(X_{≥a}); for a stationary Markov chain
//   β(a) = Σ_x π(x) TV(P^a(x, ·), π) = TV(law(X_0, X_a), π ⊗ π).
// Exact values: finite ergodic chains, and the stationary Gaussian AR(1) X_t = φ X_{t−1} + √(1−φ²) e_t,
//   β(a) = ∫ φ(x) TV(N(ρx, 1 − ρ²), N(0, 1)) dx with ρ = φ^a (a one-dimensional quadrature; the TV
//   of two normals is exact through the crossing points of their densities).
// Estimators: the plug-in estimator on a finite state space,
//   β̂(a) = ½ Σ_{u,v} |p̂_a(u, v) − p̂(u) p̂'(v)|  over the pairs (B_t, B'_{t+a}) of memory-d blocks
//   B_t = (X_{t−d+1}, ..., X_t), B'_{t+a} = (X_{t+a}, ..., X_{t+a+d−1});
// and on real-valued (scalar or vector) paths the same on the path discretised into equal-frequency
// bins per real column (a column of at most 64 values keeps them), k = max(2, ⌊n^{1/(2dD+2)}⌋) for
// D real columns and memory d (the rule; `bins` overrides it): the extrapolated estimator (default) counts
// 2k and k bins and extrapolates to zero width, the histogram estimator counts k (mixing_symbols.h,
// DEVIATIONS T22). Its sampling bias is measured by the same estimator
// on pairs of far-apart blocks (the `noise_floor`). The exponential rate β(a) ≈ β̄₀ exp(−β̄₁ a), a
// description (DEVIATIONS T20), is fitted by least squares on log β̃(a), the bootstrap's bias-corrected
// estimates, over the lags whose interval excludes 0, with the bootstrap's interval of the same fit
// on each replicate corrected alike; without a bootstrap, on log β̂(a) over the lags where
// β̂(a) > 2 × noise_floor. Intervals: the chain or the moving-block bootstrap (below; blocks of
// max(10 L, n^{1/3}) steps; pairs never straddle two blocks).
// requires: P row-stochastic and irreducible (stationary_distribution, exact_beta_finite_chain);
//             |φ| < 1 (AR(1)); lags ≥ 1; s1, s2 > 0; a non-empty, finite path of
//             T ≥ 4·(max_lag + memory) rows (InputError otherwise); options valid (max_lag ≥ 1,
//             memory ≥ 1, bins ≥ 0, bootstrap ≥ 0, level in (0, 1), order > 0; ConfigError naming the option).
//   ensures:  β̂(a) ∈ [0, 1] for a = 1..max_lag, with ci_low ≤ ci_high (NaN without bootstrap);
//             exact β ∈ [0, 1], non-increasing in the lag; fit.lags_used = 0 when no lag's interval
//             excludes 0 (no lag exceeds twice the noise floor, without a bootstrap): the rate is then
//             not identifiable, beta0/beta1 meaningless;
//             the same estimate for the same seed whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "theory_checks/mixing_rate_test.h"
#include "theory_checks/mixing_symbols.h"
#include "theory_checks/stationarity.h"

namespace apibrm::theory {

// π of an ergodic transition matrix (rows sum to 1).
Vector stationary_distribution(const Matrix& P);
// β(1..max_lag) of the stationary chain with transition matrix P.
Vector exact_beta_finite_chain(const Matrix& P, int max_lag);
// β(a) of the stationary Gaussian AR(1) with coefficient phi (|phi| < 1).
double exact_beta_gaussian_ar1(double phi, int lag);
// Total variation between N(m1, s1²) and N(m2, s2²), exactly.
double tv_normals(double m1, double s1, double m2, double s2);

// The bootstrap interval of β̂(a) (docs/DEVIATIONS.md T9):
//   percentile  the 2.5 / 97.5 % quantiles q_lo, q_hi of the moving-block replicates β̂*;
//   basic       the bias-corrected [β̂ − (q_hi − β̂), β̂ − (q_lo − β̂)] of the same replicates;
//   chain       the parametric bootstrap from the fitted chain of the memory-d blocks of the symbols
//               (the path's values, or its bins; at most 256 blocks): replicates β̂* of paths drawn
//               from P̂, and the interval [β̂ − (q_hi − β_P̂), β̂ − (q_lo − β_P̂)] with β_P̂ the fitted
//               chain's exact β; the plug-in's upward bias is in β̂* − β_P̂ and is removed. With more
//               than 256 blocks it is `basic`. On binned paths the interval is for the β of the
//               discretised path, which is below the path's own β (coverage: `check coverage`).
// The bounds are clipped at 0.
enum class MixingInterval { percentile, basic, chain };
MixingInterval parse_mixing_interval(const std::string& s);  // ConfigError naming --interval
std::string to_string(MixingInterval i);

struct MixingOptions {
  int max_lag = 10;
  int memory = 1;            // d
  int bins = 0;              // per variable; 0: the rule above
  int bootstrap = 200;       // replicates (0: no intervals)
  double level = 0.95;
  std::uint64_t seed = 1;
  MixingInterval interval = MixingInterval::chain;
  int finite_max_values = 64;  // a column with at most this many values keeps them; a path of such columns is finite
  // Real-valued columns (mixing_symbols.h): the bin sweep extrapolated to zero width (default), or the
  // histogram at k bins; `order` is the r of the extrapolation's deficit C k^{−r}.
  RealEstimator real = RealEstimator::extrapolated;
  double order = 2.0;
  int stationarity_flips = 999;  // sign flips of the stationarity test (stationarity.h)
  // When set, called after each bootstrap replicate with (done, bootstrap), one call at a time.
  std::function<void(long done, long total)> progress;
  // When set (and bootstrap > 0): the test of H₀ β(a) ≤ β₀ exp(−b a^κ) (mixing_rate_test.h).
  std::optional<MixingRateNull> test_rate;
};

struct RateFit {
  double beta0 = 0.0, beta1 = 0.0;  // β(a) ≈ β̄₀ exp(−β̄₁ a)
  int lags_used = 0;                // 0: no lag's interval excludes 0 (rate not identifiable)
};

struct MixingEstimate {
  std::vector<int> lags;
  Vector beta, ci_low, ci_high;
  Vector beta_corrected;  // β̂ − (mean β̂* − β_world), the bootstrap's bias-corrected estimate (NaN without bootstrap)
  double noise_floor = 0.0;
  MixingInterval interval = MixingInterval::basic;  // the interval used (chain falls back to basic on large state spaces)
  bool finite = false;   // plug-in on the path's own values (true) or on bins of its real columns (false)
  int bins = 0;          // k per real column (the extrapolated estimator counts 2k and k)
  RealEstimator real = RealEstimator::extrapolated;
  bool extrapolated = false;  // the bin sweep's extrapolation was made (a real column and real = extrapolated)
  RateFit fit;
  double beta1_low = 0.0, beta1_high = 0.0;  // bootstrap interval of β̄₁
  long segments = 1;                         // the episodes the pairs were taken within
  StationarityTest stationarity;             // first against second halves of the pieces
  MixingRateTest rate_test;                  // run when options.test_rate is set
};

// Symbols: one integer per time step (a finite-state path, or a discretised one).
// β̂(1..max_lag) with memory-d blocks.
Vector plugin_beta(const std::vector<long>& symbols, int max_lag, int memory = 1);

// path: T × D (one row per time step; a column-major view, so a NumPy array in Fortran order or a
// 1-D one is read in place); episodes: one label per row (maximal runs of one label are the
// segments, e.g. the episodes of transitions.csv) or empty (one path). Pairs are taken within a
// segment only; the bootstrap resamples segments (episodes) or blocks inside them, the chain
// bootstrap simulates segments of the data's lengths from the fitted chain's stationary law. Throws InputError
// on an empty, too short or non-finite path, on labels not one per row, and when no segment holds a
// pair at max_lag.
MixingEstimate estimate_mixing(const Eigen::Ref<const Matrix>& path, const MixingOptions& options,
                               const std::vector<long>& episodes = {});

// Least squares of log β(a) on a over the lags of index i ∈ lags (lag i + 1; β(i) > 0 there); one
// lag: the line through β̄₀ = 1. No lag: lags_used = 0.
RateFit fit_exponential_rate_over(const Vector& beta, const std::vector<int>& lags);
// The same over the lags where β(a) > 2 × floor (the fit without a bootstrap).
RateFit fit_exponential_rate(const Vector& beta, double floor);

}  // namespace apibrm::theory
