// The sweep's CSV tables, each described once (core/table.h): sweep.csv (one row per run),
// summary.csv (one row per cell and phase) and selection.csv (the chosen cells). Their columns
// depend on the grid (one per axis key) and on the runs' results (one per result field); REFERENCE
// passes the placeholders kAxisKey and kResultField for them. The fixed
// columns' docs are SweepDocs, which the readers of sweep.csv and of the failure records use.
#pragma once

#include <string>
#include <vector>

#include "core/table.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_table.h"
#include "theory_checks/statistics.h"

namespace apibrm::experiments {

inline const std::vector<std::string> kAxisKey{"<axis key>"}, kResultField{"<result field>"};

struct SweepDocs {
  ColumnDoc phase, status, error, folder, config_hash;
  ColumnDoc selection, role, cell;  // selection.csv's, which the claims ledger reads back
  ColumnDoc decision, decided_at, look_n, look_low, look_high, cap_half_width, seeds_needed;  // --confirm-looks
};
const SweepDocs& sweep_docs();

struct SweepCsvRow {
  const RunSpec& spec;
  const RunRecord& record;
  const Cell& cell;  // the sweep cell (experiments::Cell, sweep_plan.h)
};
Table<SweepCsvRow> sweep_csv_table(const std::vector<std::string>& axis_keys, const std::vector<std::string>& result_keys);

struct SummaryRow {
  Phase phase;
  const Cell& cell;  // the sweep cell (experiments::Cell, sweep_plan.h)
  int runs = 0, ok = 0, failed = 0;
  std::vector<theory::Estimate> estimates;  // one per result key
};
Table<SummaryRow> summary_table(const std::vector<std::string>& axis_keys, const std::vector<std::string>& result_keys);

// One quantity (the metric or a constraint) of a selection's chosen cell.
struct SelectionRow {
  const Chosen& chosen;
  const Constraint* constraint = nullptr;  // none: the selection's metric
  std::string quantity, cell;              // cell: its name, empty when none is eligible
  std::vector<double> screen;              // the chosen cell's screening values
  theory::Estimate confirm;                // its confirmation estimate
};
const Table<SelectionRow>& selection_table();
// A chosen cell's sequential decision as selection.csv and the report print it: above, below,
// undecided, pending, not judged, or "" without --confirm-looks.
std::string decision_text(const Chosen& c);

}  // namespace apibrm::experiments
