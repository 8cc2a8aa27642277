// Log-log slopes of a measured rate (Theorems 4.2 and 4.4: residual or loss against n), with a
// studentised bootstrap over the repetitions at each n (docs/DEVIATIONS.md T11).
// requires: n and y of one length, n > 0; per_n one non-empty vector per size in ns; bootstrap ≥ 0.
// ensures:  NaN slope with fewer than 2 usable points; bootstrap_slope[0] the slope of the means,
//           [1] ≤ [2] its interval (NaN without bootstrap); the same for the same rng state.
#pragma once

#include <array>
#include <vector>

#include "core/types.h"

namespace apibrm::theory {

// Least-squares slope of log y on log n over the points with n ≥ n0 and y > 0 (NaN if < 2 points).
double loglog_slope(const std::vector<double>& n, const std::vector<double>& y, double n0);

// {slope of the per-n means, the 95 % interval}: repetitions resampled independently at every n,
// `bootstrap` times. The interval is the studentised (bootstrap-t) one, [ŝ − t*_{0.975} se,
// ŝ − t*_{0.025} se], with se the delta-method standard error of the slope (se² = Σ_k w_k² s_k² /
// (r_k mean_k²), w_k the least-squares weights of log n_k) and t* = (ŝ* − ŝ)/se* over the
// replicates; the percentile interval where a standard error is 0 or undefined (one repetition per
// n). NaN bounds when bootstrap is 0. `percentile`: the 2.5 / 97.5 % quantiles of the replicates'
// slopes (the earlier interval, for comparison: `check coverage --intervals percentile`).
enum class SlopeInterval { studentised, percentile };
std::array<double, 3> bootstrap_slope(const std::vector<double>& ns, const std::vector<std::vector<double>>& per_n, double n0,
                                      long bootstrap, Rng& rng, SlopeInterval kind = SlopeInterval::studentised);

}  // namespace apibrm::theory
