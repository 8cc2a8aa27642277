// The capacity exponent from the effective dimension N(λ) (effective_dimension.h).
#include "theory_checks/effective_dimension.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/parallel.h"

namespace apibrm::theory {

namespace {

constexpr int kPoints = 9;
constexpr int kBlocks = 20;
constexpr Index kNestedFrom = 2048;

std::vector<double> slope_weights(const std::vector<double>& lambdas) {
  std::vector<double> x(lambdas.size()), w(lambdas.size());
  for (size_t j = 0; j < x.size(); ++j) x[j] = std::log(lambdas[j]);
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double sxx = 0;
  for (double v : x) sxx += (v - mean) * (v - mean);
  for (size_t j = 0; j < x.size(); ++j) w[j] = (x[j] - mean) / sxx;
  return w;
}

Vector eigenvalues_of(const Matrix& gram) {
  Eigen::SelfAdjointEigenSolver<Matrix> es(gram, Eigen::EigenvaluesOnly);
  return es.eigenvalues().reverse().cwiseMax(0.0);
}

double residual_over(const PivotedCholesky& f, const std::vector<Index>& rows) {
  double s = 0;
  for (Index t : rows) s += f.residual(t);
  return s;
}

// α̂, its block-jackknife bias correction and interval over the samples `rows` (in sample order).
DimensionFit fit_rows(const PivotedCholesky& f, const std::vector<Index>& rows, double level) {
  DimensionFit fit;
  const Index n = static_cast<Index>(rows.size());
  fit.points = n;
  fit.lambdas = effective_dimension_lambdas(n);
  fit.lambda_low = fit.lambdas.front();
  fit.lambda_high = fit.lambdas.back();
  const Matrix gram = coordinate_gram(f, rows);
  fit.spectrum = eigenvalues_of(gram / static_cast<double>(n));
  fit.dims = effective_dimension(fit.spectrum, fit.lambdas);
  fit.alpha_uncorrected = effective_dimension_slope(fit.lambdas, fit.dims);
  const double tail = residual_over(f, rows) / static_cast<double>(n);
  for (size_t j = 0; j < fit.lambdas.size(); ++j) fit.dims_upper.push_back(fit.dims[j] + tail / fit.lambdas[j]);
  const std::vector<double> w = slope_weights(fit.lambdas);
  for (size_t j = 0; j < w.size(); ++j) fit.alpha_truncation += std::abs(w[j]) * std::log(fit.dims_upper[j] / fit.dims[j]);
  std::vector<double> leave_out(kBlocks);
  parallel_for(kBlocks, [&](long k) {  // slot k only: the same numbers on every thread count
    const size_t lo = rows.size() * static_cast<size_t>(k) / kBlocks, hi = rows.size() * static_cast<size_t>(k + 1) / kBlocks;
    const std::vector<Index> block(rows.begin() + static_cast<long>(lo), rows.begin() + static_cast<long>(hi));
    const Vector mu = eigenvalues_of((gram - coordinate_gram(f, block)) / static_cast<double>(n - static_cast<Index>(block.size())));
    leave_out[static_cast<size_t>(k)] = effective_dimension_slope(fit.lambdas, effective_dimension(mu, fit.lambdas));
  });
  const double mean = std::accumulate(leave_out.begin(), leave_out.end(), 0.0) / kBlocks;
  double ss = 0;
  for (double a : leave_out) ss += (a - mean) * (a - mean);
  fit.alpha = kBlocks * fit.alpha_uncorrected - (kBlocks - 1) * mean;
  fit.standard_error = std::sqrt((kBlocks - 1.0) / kBlocks * ss);
  const double t = boost::math::quantile(boost::math::students_t(kBlocks - 1), 0.5 + 0.5 * level);
  fit.conservative = fit.alpha_truncation > 0.1 * t * fit.standard_error;
  const double widen = fit.conservative ? fit.alpha_truncation : 0.0;
  fit.alpha_low = fit.alpha - t * fit.standard_error - widen;
  fit.alpha_high = fit.alpha + t * fit.standard_error + widen;
  return fit;
}

// The rule on the trajectory of fits, each exponent moved by up to its truncation bound (worst case).
std::string verdict_of(const std::vector<const DimensionFit*>& fits) {
  bool falling = true, steady = true;
  for (size_t k = 1; k < fits.size(); ++k) {
    const double a = fits[k]->alpha, b = fits[k - 1]->alpha, ta = fits[k]->alpha_truncation, tb = fits[k - 1]->alpha_truncation;
    falling = falling && a + ta < 0.9 * (b - tb);
    steady = steady && std::abs(a - b) + ta + tb <= 0.05 * std::abs(b);
  }
  return falling ? "super-polynomial" : steady ? "power law" : "undecided";
}

}  // namespace

std::vector<double> effective_dimension_lambdas(Index n) {
  const double low = std::log(static_cast<double>(n)) / static_cast<double>(n);
  std::vector<double> out;
  for (int j = 0; j < kPoints; ++j) out.push_back(low * std::pow(10.0, static_cast<double>(j) / (kPoints - 1)));
  return out;
}

std::vector<double> effective_dimension(const Vector& mu, const std::vector<double>& lambdas) {
  std::vector<double> out;
  for (double l : lambdas) out.push_back((mu.array() / (mu.array() + l)).sum());
  return out;
}

double effective_dimension_slope(const std::vector<double>& lambdas, const std::vector<double>& dims) {
  const std::vector<double> w = slope_weights(lambdas);
  double s = 0;
  for (size_t j = 0; j < w.size(); ++j) s -= w[j] * std::log(dims[j]);
  return s;
}

double effective_dimension_tolerance(Index n) { return 1e-2 * std::log(static_cast<double>(n)); }

DimensionFit fit_effective_dimension(const PivotedCholesky& factor, double level) {
  require(level > 0 && level < 1, "level", level, "in (0, 1)");
  const Index n = factor.residual.size();
  if (n < 64) throw InputError("effective dimension: at least 64 samples are needed, got " + std::to_string(n));
  if (factor.rank < 8) throw InputError("effective dimension: the kernel matrix has rank " + std::to_string(factor.rank) + " < 8");
  std::vector<Index> all(static_cast<size_t>(n));
  std::iota(all.begin(), all.end(), Index{0});
  return fit_rows(factor, all, level);
}

DimensionEstimate estimate_effective_dimension(const PivotedCholesky& factor, std::uint64_t seed, double level) {
  DimensionEstimate e;
  e.fit = fit_effective_dimension(factor, level);
  const Index n = factor.residual.size();
  e.rank = factor.rank;
  e.residual_trace = factor.residual_trace() / static_cast<double>(n);
  std::vector<Index> all(static_cast<size_t>(n));
  std::iota(all.begin(), all.end(), Index{0});
  Rng rng(seed);
  if (n < kNestedFrom) {
    e.verdict = "not judged";
    return e;
  }
  std::vector<Index> order(all);
  std::shuffle(order.begin(), order.end(), rng);
  for (Index part : {Index{16}, Index{4}}) {
    std::vector<Index> sub(order.begin(), order.begin() + n / part);
    std::sort(sub.begin(), sub.end());  // sample order, for the jackknife's blocks
    e.nested.push_back(fit_rows(factor, sub, level));
  }
  e.verdict = verdict_of({&e.nested[0], &e.nested[1], &e.fit});
  return e;
}

}  // namespace apibrm::theory
