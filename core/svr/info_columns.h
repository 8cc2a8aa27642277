// The solver's Info (solution.h) as columns, named once: iterations.csv, learning_curve.csv, the
// manifests and Python's info dicts take them from here (core/table.h).
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include <vector>

#include "core/svr/solution.h"
#include "core/table.h"

namespace apibrm::svr {

struct InfoColumns {
  Column<Info> status, solver_iterations, objective, dual_gap, kkt_violation, n_margin, n_error, n_remaining, n_support;
  std::vector<Column<Info>> all() const {
    return {status, solver_iterations, objective, dual_gap, kkt_violation, n_margin, n_error, n_remaining, n_support};
  }
};

// ensures: every field of Info but solve_seconds (a timing, in the manifests' `timings`).
const InfoColumns& info_columns();

}  // namespace apibrm::svr
