// `apibrm check capacity`'s tables, described once (core/table.h): capacity_spectrum.csv (the
// eigenvalues of K/n), capacity_dimension.csv (the effective dimension N(λ) over the fit's range,
// for all n points and the nested sub-samples) and capacity_fit.csv (α with its interval under the
// method used: the effective dimension's slope, effective_dimension.h, or the window fit of the
// eigenvalue decay λ_i ~ i^−b, α = 1/b, capacity.h; the manifest's results are its rows, one object
// per kernel).
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call; every getter total on such a
//           row, NaN or "not measured" an empty cell (core/table.h): the other method's columns empty.
#pragma once

#include <string>

#include "core/table.h"
#include "theory_checks/capacity.h"
#include "theory_checks/effective_dimension.h"

namespace apibrm::theory {

struct SpectrumRow {
  const std::string& kernel;  // base or bellman
  Index i = 0;                // 1-based
  double eigenvalue = 0.0;
};
const Table<SpectrumRow>& capacity_spectrum_table();

struct DimensionRow {
  const std::string& kernel;
  const DimensionFit& fit;
  size_t j = 0;  // the λ point
};
const Table<DimensionRow>& capacity_dimension_table();

struct CapacityFitRow {
  const std::string& kernel;
  Index size = 0;
  const CapacityEstimate* window = nullptr;        // the window fit, or
  const DimensionEstimate* dimension = nullptr;    // the effective dimension's (neither: no fit)
};
const Table<CapacityFitRow>& capacity_fit_table();
// The fit's α column (check coverage's capacity cases estimate it).
const ColumnDoc& capacity_alpha_doc();

}  // namespace apibrm::theory
