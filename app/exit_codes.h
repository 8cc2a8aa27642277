// The command line's face of the error contract (core/error.h; docs/REFERENCE.md, "Errors, limits
// and fuzzing"): an exception becomes one line on stderr and an exit code.
//   UserError (ConfigError, InputError, MissingFileError), std::filesystem::filesystem_error → 2
//   NumericalError → 1 "numerical failure: ..."; std::bad_alloc → 1 "out of memory"
//   Interrupted → 128 + signal; any other exception → 1 "internal error: ..."
#pragma once

#include <exception>
#include <ostream>

namespace apibrm::app {

// requires: error holds an exception. Writes its line ("apibrm: ...") to err; returns the exit code.
int report_error(std::exception_ptr error, std::ostream& err);

}  // namespace apibrm::app
