// Log-log slopes of a measured rate (Theorems 4.2 and 4.4: residual or loss against n), with a
// percentile bootstrap over the repetitions at each n.
#pragma once

#include <array>
#include <vector>

#include "core/types.h"

namespace apibrm::theory {

// Least-squares slope of log y on log n over the points with n ≥ n0 and y > 0 (NaN if < 2 points).
double loglog_slope(const std::vector<double>& n, const std::vector<double>& y, double n0);

// {slope of the per-n means, 2.5 %, 97.5 % percentiles}: repetitions resampled independently at
// every n, `bootstrap` times (NaN bounds when bootstrap is 0).
std::array<double, 3> bootstrap_slope(const std::vector<double>& ns, const std::vector<std::vector<double>>& per_n, double n0,
                                      long bootstrap, Rng& rng);

}  // namespace apibrm::theory
