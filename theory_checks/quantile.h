// The empirical quantile every bootstrap interval of the checks uses: the values sorted, NaN dropped,
// and linear interpolation between the order statistics at position q (n − 1) (Hyndman & Fan's
// type 7, NumPy's default). NaN when no value is left.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace apibrm::theory {

inline double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace apibrm::theory
