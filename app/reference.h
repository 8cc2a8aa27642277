// The generated part of docs/REFERENCE.md: every command with its flags (the command table), every
// config key with its type, default and meaning (config_keys()), every domain with its parameters
// and evaluation defaults (domain_specs()). `apibrm help --markdown` prints it; `apibrm help
// --markdown-outputs` prints every output table's columns (core/table.h). A test checks that
// docs/REFERENCE.md contains both unchanged (tests/reference_test.py, which also regenerates them).
#pragma once

#include <string>
#include <vector>

#include "core/table.h"

namespace apibrm::app {

std::string keys_markdown();
std::string domains_markdown();
// "## Commands", "## Configuration keys", "## Domains", in that order.
std::string reference_markdown();
// Every CSV table the runs and checks write, as its columns' names, units and meanings.
std::vector<TableDoc> output_table_docs();
// One "#### `file`" table per output table.
std::string outputs_markdown();

}  // namespace apibrm::app
