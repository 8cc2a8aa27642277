// Pieces the `apibrm check` commands share (experiments/check_*.cc): flag parsing, numeric CSV
// input, log-log slopes, and the checks' entry points that check_command.cc dispatches to.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.h"
#include "experiments/common.h"

namespace apibrm::experiments {

long parse_integer(const std::string& flag, const std::string& text);
double parse_number(const std::string& flag, const std::string& text);
std::vector<std::string> split(const std::string& text, char sep);

// A numeric CSV with a header row; `columns` selects by name (all columns when empty). InputError
// names the file, line and column of a bad cell.
Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns);

// Flags of a check: `values` take one argument, `switches` none; other words go to `positional`
// (at most one; none allowed when it is null). Unknown flags are ConfigErrors that list the known ones.
void parse_flags(const std::vector<std::string>& args, const std::string& command,
                 const std::map<std::string, std::function<void(const std::string&)>>& values,
                 const std::map<std::string, std::function<void()>>& switches, std::string* positional);

// A CSV cell: the number, or empty for NaN.
std::string csv_number(double v);

// Log-log least-squares slope of y on n, over the points with n ≥ n0 and y > 0 (NaN if < 2 points).
double loglog_slope(const std::vector<double>& n, const std::vector<double>& y, double n0);

// Writes `files` and manifest.json (its "files" set to their names) atomically into `out`, or into
// the first free runs/<default_name> when out is empty. Returns "DIR/ (name, ..., manifest.json)".
std::string write_check_folder(const std::string& out, const std::string& default_name, bool overwrite,
                               const std::vector<std::pair<std::string, std::string>>& files, nlohmann::json manifest);

// The base Gram matrix over all state-action pairs of a finite domain (index s·|A| + a).
Matrix pair_gram(const Setup& setup, Index num_states, int num_actions);
// ‖Q‖²_H of the minimum-norm interpolant of a tabulated Q (num_states × |A|) on those pairs: qᵀ K⁻¹ q.
double interpolant_norm2(const Setup& setup, const Matrix& q);

// The checks (one file each).
int check_mixing(const std::vector<std::string>& args);              // check_mixing.cc
int check_mixing_calibration(const std::vector<std::string>& args);  // check_mixing.cc
int check_bound(const std::vector<std::string>& args);               // check_bound.cc
int check_rate(const std::vector<std::string>& args);                // check_rate.cc
int check_capacity(const std::vector<std::string>& args);            // check_capacity.cc
int check_concentrability(const std::vector<std::string>& args);     // check_concentrability.cc
int check_claims(const std::vector<std::string>& args);              // check_claims.cc

}  // namespace apibrm::experiments
