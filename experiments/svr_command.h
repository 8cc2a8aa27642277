// `apibrm svr FILE [-s 3] [-t 0|2|4] [-c C] [-p ε] [-g γ] [-e tol] [-h 0|1] [-m MB] [--model OUT]`:
// ε-SVR on a LIBSVM data file with LIBSVM's flag names and defaults (svm-train), solved by our SMO.
// Prints LIBSVM's summary (#iter, nu, obj, rho, nSV, nBSV) and the largest KKT violation, and
// writes a LIBSVM model file that svm-predict reads (default: FILE's base name + ".model").
#pragma once

#include <string>
#include <vector>

namespace apibrm::experiments {

// Returns the process exit code; bad input throws ConfigError / InputError.
int svr_command(const std::vector<std::string>& args);

}  // namespace apibrm::experiments
