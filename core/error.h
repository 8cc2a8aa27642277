// Exceptions for caller misuse and bad input (docs/ARCHITECTURE.md, "Conventions"). Non-convergence is never an exception:
// solvers report it in their Info status.
//   ConfigError — a configuration value is unknown, of the wrong type or out of range (names the key).
//   InputError  — an input file or argument is malformed (names the file and line).
// The command line maps both to exit code 2 with one line on stderr.
//   NumericalError — a computation met a non-finite value (NaN, ±inf) where it starts: a domain
//                 step, a kernel row, a solve, an evaluation. The command line exits 1 with
//                 "numerical failure: " and the message (the step, the sample, the values); a run
//                 writes nothing (experiments/run_folder.h).
//   std::logic_error — a broken invariant or a misuse of the API (a programming error): exit 1,
//                 "internal error: " and what was violated.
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

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError("<path>: a folder, not a file (<what>)") when path exists and is not a regular
// file: a folder opens as an empty stream, and the reader would report something else.
void require_file(const std::string& path, const std::string& what);

// Throws ConfigError("<field> = <value>: must be <allowed>") unless ok.
void require(bool ok, const std::string& field, double value, const std::string& allowed);

}  // namespace apibrm
