// concentrability.csv (`apibrm check concentrability`, Python's concentrability), described once
// (core/table.h): one row per step m and partition; the manifest's result rows are its rows.
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include <array>

#include "core/table.h"
#include "theory_checks/concentrability_histogram.h"

namespace apibrm::theory {

struct ConcentrabilityRow {
  long m = 0;
  int bins = 0;
  const HistogramConcentrability& h;
  std::array<double, 2> ci;  // the bootstrap interval (NaN without)
  double mass = 0.0;         // μ_m's mass (the trajectories still running)
};
const Table<ConcentrabilityRow>& concentrability_table();

}  // namespace apibrm::theory
