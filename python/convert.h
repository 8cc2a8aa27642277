// NumPy arrays, Python dicts and configs in, Eigen and the library's types out, for the module's
// bindings. Every conversion error is an InputError (or a ConfigError for a config) naming the
// argument, so Python sees the same ValueError the command line reports with exit code 2.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/domains/params.h"
#include "core/mdp/domain.h"
#include "core/mdp/transition.h"
#include "core/table.h"
#include "core/types.h"

namespace apibrm::python {

namespace py = pybind11;

using MatrixView = Eigen::Map<const Matrix>;

// A real 1-D (n) or 2-D (n × d) array as an n × d column-major matrix: read in place when it is
// float64 and in Fortran order (a 1-D contiguous array is), else one converted copy (a C-ordered
// 2-D array, integers). `cols` > 0 requires that many columns (a 1-D array is n × 1).
class MatrixArg {
 public:
  MatrixArg(const py::handle& obj, const std::string& name, Index cols = -1, bool allow_empty = false);
  MatrixView view() const { return {data_.data(), rows_, cols_}; }
  Index rows() const { return rows_; }
  Index cols() const { return cols_; }

 private:
  py::array_t<double, py::array::f_style | py::array::forcecast> data_;
  Index rows_ = 0, cols_ = 0;
};

// A 1-D real array (or a list) of length n (any length when n < 0), copied into a Vector.
Vector vector_arg(const py::handle& obj, const std::string& name, Index n = -1);
// A 1-D integer array (or a list of ints): booleans and floats are refused.
std::vector<long> integer_arg(const py::handle& obj, const std::string& name, Index n = -1);

// A config: None (the defaults), a path to a TOML file, or a dict of sections
// {"svr": {"C": 10}} as `apibrm config` prints it; check_choices applied.
Config config_arg(const py::handle& config);
// **params of make_domain: numbers, strings, lists of numbers (True/False as 1/0).
DomainParams domain_params_arg(const py::dict& params);

// Transitions: the path of a transitions.csv, or a dict of arrays with the keys of
// collect_transitions (states n × D, actions n, rewards n, next_states n × D, terminals n,
// optional: 0), checked as read_transitions_csv checks a file.
Dataset dataset_arg(const py::handle& transitions, const Domain& domain);
py::dict dataset_dict(const Dataset& data, int state_dim);

// nlohmann JSON text as Python objects (json.loads).
py::object json_loads(const std::string& text);

// threads= of a call: None keeps the count apibrm.set_threads gave (every core unless set); N sets
// it for the call (0: every core).
using Threads = std::optional<int>;

// --threads for one call: sets the thread count of core/parallel.h and restores it after.
class ThreadScope {
 public:
  explicit ThreadScope(Threads threads);
  ~ThreadScope();
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  int previous_;
};

// One row of a result as a dict keyed by its columns' names (core/table.h): an empty cell is None.
py::object cell_object(const Cell& c);
template <class Row>
py::dict dict_of(const std::vector<Column<Row>>& columns, const Row& row) {
  py::dict d;
  for (const auto& c : columns) d[py::str(c.name)] = cell_object(c.get(row));
  return d;
}

}  // namespace apibrm::python
