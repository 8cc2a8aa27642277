// `apibrm check capacity`'s tables, described once (core/table.h): capacity_spectrum.csv (the
// eigenvalues of K/n) and capacity_fit.csv (the decay fit λ_i ~ i^−b, α = 1/b; the manifest's
// results are its rows, one object per kernel).
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include <string>

#include "core/table.h"
#include "theory_checks/capacity.h"

namespace apibrm::theory {

struct SpectrumRow {
  const std::string& kernel;  // base or bellman
  Index i = 0;                // 1-based
  double eigenvalue = 0.0;
};
const Table<SpectrumRow>& capacity_spectrum_table();

struct CapacityFitRow {
  const std::string& kernel;
  Index size = 0;
  const CapacityEstimate* estimate = nullptr;  // none: no fit (the fit columns empty)
};
const Table<CapacityFitRow>& capacity_fit_table();
// The fit's α column (check coverage's capacity cases estimate it).
const ColumnDoc& capacity_alpha_doc();

}  // namespace apibrm::theory
