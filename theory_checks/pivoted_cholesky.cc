// The pivoted Cholesky factorisation of a kernel matrix (pivoted_cholesky.h).
#include "theory_checks/pivoted_cholesky.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace apibrm::theory {

namespace {

constexpr Index kChunk = 2048;
// A pivot whose residual is below this fraction of the largest diagonal is round-off (numerical rank).
constexpr double kRoundOff = 1e-12;

long chunks(Index n) { return static_cast<long>((n + kChunk - 1) / kChunk); }

}  // namespace

PivotedCholesky pivoted_cholesky(const KernelMatrix& K, Index max_rank, double trace_tolerance,
                                 const std::function<void(Index rank)>& progress) {
  require(max_rank >= 1, "max_rank", static_cast<double>(max_rank), ">= 1");
  require(trace_tolerance >= 0, "trace_tolerance", trace_tolerance, ">= 0");
  const Index n = K.size();
  PivotedCholesky f;
  f.residual.resize(n);
  for (Index t = 0; t < n; ++t) f.residual(t) = K.diagonal(t);
  if (!f.residual.allFinite()) throw NumericalError("pivoted_cholesky: the kernel's diagonal has a NaN or infinite entry");
  max_rank = std::min(max_rank, n);
  f.storage.resize(max_rank, n);  // pages are touched only as rows fill
  Vector row(n);
  const double floor = kRoundOff * (n > 0 ? f.residual.maxCoeff() : 0.0);
  while (f.rank < max_rank) {
    Index p = 0;
    const double top = f.residual.maxCoeff(&p);
    if (!(top > floor) || f.residual.sum() <= trace_tolerance) break;
    K.compute_row(p, row.data());
    const Index m = f.rank;
    const Vector gp = f.storage.col(p).head(m);
    const double scale = 1.0 / std::sqrt(top);
    parallel_for(chunks(n), [&](long c) {
      const Index lo = c * kChunk, hi = std::min(n, lo + kChunk);
      for (Index t = lo; t < hi; ++t) {
        const double g = (row(t) - f.storage.col(t).head(m).dot(gp)) * scale;
        f.storage(m, t) = g;
        f.residual(t) = std::max(0.0, f.residual(t) - g * g);
      }
    });
    f.residual(p) = 0.0;
    f.pivots.push_back(p);
    ++f.rank;
    if (progress) progress(f.rank);
  }
  return f;
}

Matrix coordinate_gram(const PivotedCholesky& f, const std::vector<Index>& rows) {
  const Index m = f.rank;
  const long parts = chunks(static_cast<Index>(rows.size()));
  std::vector<Matrix> slots(static_cast<size_t>(parts));
  parallel_for(parts, [&](long c) {
    const size_t lo = static_cast<size_t>(c * kChunk), hi = std::min(rows.size(), lo + static_cast<size_t>(kChunk));
    Matrix block(m, static_cast<Index>(hi - lo));
    for (size_t k = lo; k < hi; ++k) block.col(static_cast<Index>(k - lo)) = f.storage.col(rows[k]).head(m);
    slots[static_cast<size_t>(c)] = block * block.transpose();
  });
  Matrix gram = Matrix::Zero(m, m);
  for (const Matrix& s : slots) gram += s;
  return gram;
}

}  // namespace apibrm::theory
