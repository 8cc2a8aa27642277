// The columns the checks' tables share, named once (core/table.h): a sample size, the quantity a row
// measures, an interval's ends, a histogram's bins. Each table's own description says which interval it is.
#pragma once

#include "core/table.h"

namespace apibrm::theory {

struct CheckDocs {
  ColumnDoc n, quantity, ci_low, ci_high, bins;
};
const CheckDocs& check_docs();

}  // namespace apibrm::theory
