// The symbols the β-mixing plug-in (mixing.h) counts, from a path of real or finite-valued columns,
// and the bin-sweep extrapolation that makes its target the path's own β (docs/DEVIATIONS.md T22).
// A column with at most `finite_max_values` distinct values keeps its values (a discrete column, e.g.
// an action); every other column is cut into equal-frequency bins at its empirical quantiles j/k.
// Cutting is a function of the state, so the binned path's β_k is below the path's own β (data
// processing) and rises to it as the bins shrink; on a smooth joint density its deficit falls as
// C k^{−r}: r = 1.5 on the Gaussian AR(1) (its copula density is unbounded in two corners; the
// deficit at k = 8, 16, 32, 64 is measured in T22), r = 2 to 3 where the density is bounded (the
// circle). The default r = 2 over-corrects neither: it removes 61 % of AR(1)'s deficit at 2k. The
// extrapolated estimator counts the path at 2k bins (the fine symbols) and at k (each real column's
// bins merged in pairs: the coarse symbols, equal-frequency again) and returns the Richardson step
//   β̂_∞(a) = β̂_2k(a) + (β̂_2k(a) − β̂_k(a)) / (2^r − 1),
// whose deficit is o(k^{−r}) where the expansion holds. The histogram estimator is β̂_k alone.
// With `bins` > 0, k = bins; else the rule k = max(2, ⌊n^{1/(2dD+2)}⌋) for D real columns and memory d
// (a kept discrete column does not count: its values multiply the cells by a constant, not a power of n).
//   requires: path finite (checked by the caller); finite_max_values ≥ 1; bins ≥ 0; order > 0.
//   ensures:  fine, coarse: one symbol per row; coarse = fine on a path with no real column (then
//             bins = 0); the fine symbol determines the coarse one.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace apibrm::theory {

enum class RealEstimator { extrapolated, histogram };
RealEstimator parse_real_estimator(const std::string& s);  // ConfigError naming --real-estimator
std::string to_string(RealEstimator e);

struct PathSymbols {
  std::vector<long> fine, coarse;
  int bins = 0;          // k per real column (the coarse level; the fine one has 2k when extrapolated)
  int real_columns = 0;  // 0: every column kept its values (the plug-in on a finite path)
  double step = 0.0;     // 1 / (2^r − 1) when extrapolated, else 0 (β̂ = β̂_fine)
};

PathSymbols symbolise_path(const Eigen::Ref<const Matrix>& path, int memory, int bins, RealEstimator estimator, double order,
                           int finite_max_values);

// The combination β̂_fine + step · (β̂_fine − β̂_coarse), clipped to [0, 1] (step 0: β̂_fine).
Vector extrapolate_beta(const Vector& fine, const Vector& coarse, double step);

// β(1..max_lag) of the stationary chain P observed through `merge` (state u → merge[u] < merged):
//   β(a) = ½ Σ_{U,V} |Σ_{merge(u)=U, merge(v)=V} π(u) P^a(u, v) − π_M(U) π_M(V)|.
Vector exact_beta_merged(const Matrix& P, const std::vector<long>& merge, long merged, int max_lag);

}  // namespace apibrm::theory
