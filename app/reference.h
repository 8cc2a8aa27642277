// The generated part of docs/REFERENCE.md: every command with its flags (the command table), every
// config key with its type, default and meaning (config_keys()), every domain with its parameters
// and evaluation defaults (domain_specs()). `apibrm help --markdown` prints it; a test checks that
// docs/REFERENCE.md contains it unchanged (tests/reference_test.py, which also regenerates it).
#pragma once

#include <string>

namespace apibrm::app {

std::string keys_markdown();
std::string domains_markdown();
// "## Commands", "## Configuration keys", "## Domains", in that order.
std::string reference_markdown();

}  // namespace apibrm::app
