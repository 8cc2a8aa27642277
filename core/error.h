// The error contract (docs/ARCHITECTURE.md, "Conventions"; docs/REFERENCE.md, "Errors, limits and
// fuzzing"). Non-convergence is never an exception: solvers report it in their Info status.
//   UserError      — the base of every error the user's input causes (never a std::logic_error):
//     ConfigError  — a configuration value, flag or keyword is unknown, of the wrong type or out of
//                    range; names the key, or an option of a call in each face's vocabulary
//                    (option(): "--max-lag" on the command line, "max_lag" in Python);
//     InputError   — an input file or argument is malformed (names the file and line), or an output
//                    cannot be written;
//       MissingFileError — a named input file that does not exist.
//   The command line maps every UserError to exit code 2 with one line on stderr; Python raises
//   ValueError (FileNotFoundError for a MissingFileError).
//   NumericalError — a computation met a non-finite value (NaN, ±inf) where it starts: a domain
//                 step, a kernel row, a solve, an evaluation. The command line exits 1 with
//                 "numerical failure: " and the message; Python raises RuntimeError with the same
//                 text; a run writes nothing (experiments/run_folder.h).
//   std::logic_error and every other exception — a broken invariant or a misuse of the API (a
//                 programming error): exit 1, "internal error: " and what was violated; Python
//                 RuntimeError("internal error: ...").
//   requires: option names in snake_case; require's field a config key.
//   ensures:  every message is one line naming the key, option or file; require and
//             require_option return only when ok; require_file only when path is a regular file.
#pragma once

#include <stdexcept>
#include <string>

namespace apibrm {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigError : public UserError {
 public:
  explicit ConfigError(const std::string& message) : UserError(message) {}
  // An option of a call: name in snake_case ("max_lag"), rest what follows it (" = 0: must be >= 1").
  // what() reads "--max-lag = 0: must be >= 1" (the command line's flag); in_python() "max_lag = 0: ...".
  static ConfigError option(const std::string& name, const std::string& rest);
  const std::string& option_name() const { return option_; }  // "" unless made by option()
  std::string in_python() const;                                // what(), with the option as a keyword

 private:
  std::string option_, rest_;
};

class InputError : public UserError {
 public:
  using UserError::UserError;
};

class MissingFileError : public InputError {
 public:
  using InputError::InputError;
};

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "--max-lag" for "max_lag".
std::string flag_of(const std::string& option);

// Throws MissingFileError("<path>: no such file (<what>)") when path does not exist, and
// InputError("<path>: a folder, not a file (<what>)") when it is not a regular file (a folder
// opens as an empty stream, and the reader would report something else).
void require_file(const std::string& path, const std::string& what);

// Throws ConfigError("<field> = <value>: must be <allowed>") unless ok (field: a config key).
void require(bool ok, const std::string& field, double value, const std::string& allowed);
// The same for an option of a call (ConfigError::option: "--max-lag" on the command line, "max_lag" in Python).
void require_option(bool ok, const std::string& option, double value, const std::string& allowed);

}  // namespace apibrm
