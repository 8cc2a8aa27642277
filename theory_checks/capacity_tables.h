// `apibrm check capacity`'s tables, described once (core/table.h): capacity_spectrum.csv (the
// eigenvalues of K/n) and capacity_fit.csv (the decay fit λ_i ~ i^−b, α = 1/b; the manifest's
// results are its rows, one object per kernel).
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

}  // namespace apibrm::theory
