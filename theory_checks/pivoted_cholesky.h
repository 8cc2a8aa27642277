// A partial spectrum of a positive semi-definite kernel matrix K (n × n) without forming it: the
// pivoted Cholesky factorisation K ≈ GᵀG (G: m × n, column t the coordinates of sample t on the
// span of the first m pivots; Harbrecht, Peters & Schneider 2012). Each step takes the sample with
// the largest residual diagonal r_t = K_tt − ‖G_t‖² as the next pivot p, asks K for its row, and
// adds one coordinate to every sample: G_mt = (K_pt − ⟨G_t, G_p⟩) / √r_p. The residual R = K − GᵀG
// is positive semi-definite with trace Σ_t r_t, so for every i the eigenvalues obey
//   λ_i(GᵀG) ≤ λ_i(K) ≤ λ_i(GᵀG) + Σ_t r_t                      (Weyl)
// and a function of the spectrum with slope at most L moves by at most L Σ_t r_t (effective_dimension.h).
// It stops when Σ_t r_t ≤ trace_tolerance, at max_rank pivots, or when the largest r_t is below 10⁻¹²
// of the largest diagonal (the numerical rank: further pivots would divide round-off by round-off). Cost O(n m²) and m·n doubles.
// Samples are processed in fixed chunks whatever the thread count, each sample's coordinate computed
// the same way, so G does not depend on --threads.
//   requires: K positive semi-definite with finite entries; max_rank ≥ 1, trace_tolerance ≥ 0 (ConfigError).
//   ensures:  rank ≤ min(max_rank, n); residual ≥ 0 entry-wise, of size n; coordinates() is
//             rank × n; every pivot's residual was > 0 when taken; progress(rank) after each pivot.
#pragma once

#include <functional>

#include "core/kernels/kernel_matrix.h"

namespace apibrm::theory {

struct PivotedCholesky {
  Matrix storage;   // max_rank × n; rows [0, rank) in use
  Index rank = 0;
  Vector residual;  // r_t = K_tt − ‖G_t‖²
  std::vector<Index> pivots;

  auto coordinates() const { return storage.topRows(rank); }
  double residual_trace() const { return residual.sum(); }
};

PivotedCholesky pivoted_cholesky(const KernelMatrix& K, Index max_rank, double trace_tolerance,
                                 const std::function<void(Index rank)>& progress = {});

// Σ_{t ∈ rows} G_t G_tᵀ (rank × rank), summed over fixed chunks in order (thread-count independent).
Matrix coordinate_gram(const PivotedCholesky& f, const std::vector<Index>& rows);

}  // namespace apibrm::theory
