// bound.csv (`apibrm check bound`), described once (core/table.h): Theorem 4.3's bound in its FMS
// 2010 form and in the thesis' form against the measured loss, one row per K; the manifest's result
// rows are its rows.
// requires: a row's references valid while the row is written (rows are views of the result).
// ensures:  each function returns the same static table on every call (built on first use; per
//           domain for the tables with state columns); every getter total on such a row, NaN or
//           "not measured" an empty cell (core/table.h).
#pragma once

#include "core/table.h"
#include "theory_checks/bounds.h"

namespace apibrm::theory {

struct BoundRow {
  const BoundCheck& check;
  double lead = 0.0;  // 2γ/(1 − γ)², the factor of both forms' terms
};
const Table<BoundRow>& bound_table();
// The holds_* columns' docs; the manifest's holds_fms, holds_thesis: for every K.
struct BoundDocs {
  ColumnDoc holds_fms, holds_thesis;
};
const BoundDocs& bound_docs();

}  // namespace apibrm::theory
