// Test helpers on finite domains: a Q-function and a policy given as tables over the states (the
// library's TableQFunction and TablePolicy of core/rl/tabulate.h).
#pragma once

#include "core/rl/tabulate.h"

namespace apibrm::testing_support {

using TableQ = TableQFunction;
using TablePolicy = apibrm::TablePolicy;

}  // namespace apibrm::testing_support
