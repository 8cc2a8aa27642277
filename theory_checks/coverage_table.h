// `apibrm check coverage`'s coverage.csv and replications.csv, described once (core/table.h); the
// manifest's results are coverage.csv's rows.
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include <string>
#include <vector>

#include "core/table.h"
#include "theory_checks/coverage.h"

namespace apibrm::theory {

struct CoverageColumns {
  Column<CoverageRow> estimator, case_name, parameter, n, nominal, reps, truth, coverage, wilson_low, wilson_high, mean_width, mean_bias,
      failed;
};
const CoverageColumns& coverage_columns();
const Table<CoverageRow>& coverage_table();
// replications.csv (`check coverage --replications`): one row per replication and parameter, its
// numbers written exactly, so that the rows merged from chunks (read_replications, coverage_rows)
// are the rows of one run.
const Table<CoverageReplication>& replications_table();
// A replications.csv read back (InputError naming the file and line: another header, a row with
// the wrong number of cells, a number that is not one, an empty file).
std::vector<CoverageReplication> read_replications(const std::string& path);

}  // namespace apibrm::theory
