#include "theory_checks/capacity.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/parallel.h"
#include "theory_checks/statistics.h"

namespace apibrm::theory {

Vector gram_spectrum(const Matrix& K) {
  if (K.rows() == 0 || K.rows() != K.cols()) throw InputError("gram_spectrum: K must be square and non-empty");
  if (!K.allFinite()) throw InputError("gram_spectrum: K has a NaN or infinite entry");
  const Matrix S = 0.5 * (K + K.transpose()) / static_cast<double>(K.rows());
  Eigen::SelfAdjointEigenSolver<Matrix> es(S, Eigen::EigenvaluesOnly);
  Vector ev = es.eigenvalues().reverse();
  return ev.cwiseMax(0.0);
}

DecayFit fit_eigen_decay(const Vector& spectrum, int first, int last) {
  const int n = static_cast<int>(spectrum.size());
  if (n < 8) throw InputError("fit_eigen_decay: at least 8 eigenvalues are needed");
  DecayFit f;
  f.first = first > 0 ? first : 2;
  if (last > 0) {
    f.last = std::min(last, n);
  } else {
    f.last = 1;
    const int cap = std::max(f.first + 2, n / 4);
    for (int i = 1; i <= std::min(cap, n); ++i)
      if (spectrum(i - 1) > 1e-8 * spectrum(0)) f.last = i;
  }
  if (f.last - f.first + 1 < 3) throw InputError("fit_eigen_decay: the window [" + std::to_string(f.first) + ", " + std::to_string(f.last) + "] has fewer than 3 eigenvalues above the floor");
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (int i = f.first; i <= f.last; ++i) {
    if (spectrum(i - 1) <= 0) continue;
    const double x = std::log(static_cast<double>(i)), y = std::log(spectrum(i - 1));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    m += 1;
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  f.b = -slope;
  f.alpha = f.b > 0 ? 1.0 / f.b : std::numeric_limits<double>::infinity();
  return f;
}

CapacityEstimate estimate_capacity(Index n, const std::function<Matrix(const std::vector<Index>&)>& gram, int replicates,
                                   std::uint64_t seed, double level) {
  require(replicates >= 0, "replicates", replicates, ">= 0");
  require(level > 0 && level < 1, "level", level, "in (0, 1)");
  std::vector<Index> all(static_cast<size_t>(n));
  std::iota(all.begin(), all.end(), Index{0});
  CapacityEstimate est;
  est.spectrum = gram_spectrum(gram(all));
  est.fit = fit_eigen_decay(est.spectrum);
  est.alpha_low = est.alpha_high = std::nan("");
  if (replicates == 0) return est;
  // Half-samples drawn in replicate order from one stream, then fitted in parallel into their own
  // slots (NaN: the fit failed), so the interval does not depend on --threads.
  Rng rng(seed);
  std::vector<std::vector<Index>> halves(static_cast<size_t>(replicates), all);
  for (std::vector<Index>& idx : halves) {
    std::shuffle(idx.begin(), idx.end(), rng);
    idx.resize(static_cast<size_t>(n / 2));
    std::sort(idx.begin(), idx.end());
  }
  std::vector<double> fits(halves.size(), std::nan(""));
  parallel_for(replicates, [&](long r) {
    try {
      fits[static_cast<size_t>(r)] = fit_eigen_decay(gram_spectrum(gram(halves[static_cast<size_t>(r)]))).alpha;
    } catch (const InputError&) {
    }
  });
  std::vector<double> alphas;
  for (double a : fits)
    if (!std::isnan(a)) alphas.push_back(a);
  if (alphas.empty()) return est;
  est.alpha_low = quantile(alphas, 0.5 * (1 - level));
  est.alpha_high = quantile(alphas, 1 - 0.5 * (1 - level));
  return est;
}

}  // namespace apibrm::theory
