// Exceptions for caller misuse and bad input (docs/ARCHITECTURE.md, "Conventions"). Non-convergence is never an exception:
// solvers report it in their Info status.
//   ConfigError — a configuration value is unknown, of the wrong type or out of range (names the key).
//   InputError  — an input file or argument is malformed (names the file and line).
// The command line maps both to exit code 2 with one line on stderr.
#pragma once

#include <stdexcept>
#include <string>

namespace apibrm {

class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws ConfigError("<field> = <value>: must be <allowed>") unless ok.
void require(bool ok, const std::string& field, double value, const std::string& allowed);

}  // namespace apibrm
