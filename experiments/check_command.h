// `apibrm check NAME [options]` (DESIGN.md §6): the theory checks of theory_checks/ on the command line.
//   apibrm check mixing --input PATH.csv [--columns a,b,...] [--max-lag L] [--memory d] [--bins k]
//                       [--bootstrap B] [--seed N] [--out DIR] [--overwrite]
//     β-mixing coefficients of a user's trajectory (a header row, one row per time step, one column
//     per state variable; --columns picks some, e.g. the state columns of trials.csv). Writes
//     mixing.csv (lag, beta_hat, ci_low, ci_high), mixing_fit.csv (the exponential rate) and
//     manifest.json into DIR (default runs/mixing-<input name>), atomically.
//   apibrm check mixing-calibration [--max-n N] [--seed N]
//     the estimators against the exact β(a), a = 1..10, on three finite chains and two Gaussian
//     AR(1) processes for n = 10³ .. N (default 10⁶): a Markdown table on stdout.
#pragma once

#include <string>
#include <vector>

namespace apibrm::experiments {

int check_command(const std::vector<std::string>& args);

}  // namespace apibrm::experiments
