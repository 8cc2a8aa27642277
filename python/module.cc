// `import apibrm`: the learner, the domains and the theory checks from Python, on NumPy arrays, over
// the same C++ code as the command line (docs/REFERENCE.md, "The Python module").
// Errors (translate, below): what the command line exits 2 for raises ValueError (FileNotFoundError
// for a missing file) with the same message, an option named as a keyword; NumericalError raises
// RuntimeError("numerical failure: ..."); any other C++ exception RuntimeError("internal error: ..."). Long calls release the GIL and take threads=N
// (--threads: 0 is every core; the numbers do not depend on it).
#include <cstdint>
#include <exception>
#include <string>

#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "python/bindings.h"
#include "python/convert.h"

namespace {

// Python's face of the error contract (core/error.h): UserError → ValueError (MissingFileError →
// FileNotFoundError), with an option named as a keyword; NumericalError → RuntimeError("numerical
// failure: ..."); any other C++ exception → RuntimeError("internal error: ..."). Python's own
// exceptions (pybind11's error_already_set, cast errors) pass through.
void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const pybind11::error_already_set&) {
    throw;
  } catch (const pybind11::builtin_exception&) {
    throw;
  } catch (const apibrm::MissingFileError& e) {
    PyErr_SetString(PyExc_FileNotFoundError, e.what());
  } catch (const apibrm::ConfigError& e) {
    PyErr_SetString(PyExc_ValueError, e.in_python().c_str());
  } catch (const apibrm::UserError& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const apibrm::NumericalError& e) {
    PyErr_SetString(PyExc_RuntimeError, (std::string("numerical failure: ") + e.what()).c_str());
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
  }
}

// Throws one exception of each kind, so that tests/python/test_errors.py sees the translation.
void raise_kind(const std::string& kind) {
  if (kind == "config") throw apibrm::ConfigError("svr.C = -1: must be > 0");
  if (kind == "option") throw apibrm::ConfigError::option("max_lag", " = 0: must be >= 1");
  if (kind == "input") throw apibrm::InputError("x.csv:3: not a number");
  if (kind == "missing") throw apibrm::MissingFileError("x.csv: no such file (a path)");
  if (kind == "numerical") throw apibrm::NumericalError("online step 5: reward nan");
  if (kind == "logic") throw std::logic_error("a broken invariant");
  if (kind == "runtime") throw std::runtime_error("something else");
  throw apibrm::ConfigError::option("kind", " = \"" + kind + "\": must be config, option, input, missing, numerical, logic or runtime");
}

}  // namespace

PYBIND11_MODULE(apibrm, m) {
  namespace py = pybind11;
  m.doc() =
      "API-BRM-epsilon (approximate policy iteration with epsilon-insensitive Bellman residual minimisation): "
      "the domains, the learner, the SVR solvers and the theory checks of the apibrm command line, on NumPy arrays.";
  m.attr("__version__") = APIBRM_VERSION_STRING;
  py::register_exception_translator(translate);
  m.def(
      "set_threads",
      [](int n) {
        if (n < 0 || n > apibrm::limits::kMaxThreads)
          throw apibrm::ConfigError("threads = " + std::to_string(n) + ": must be between 0 (every core) and " +
                                    std::to_string(apibrm::limits::kMaxThreads));
        apibrm::set_threads(n);
      },
      py::arg("threads"),
        "The default thread count of the parallel parts (0: every core); a call's threads= overrides it for that call.");
  m.def("threads", &apibrm::threads, "The thread count the parallel parts use now.");
  // The in-place rule of convert.h, testable: the address MatrixArg reads and whether it copied.
  m.def(
      "_matrix_view",
      [](const py::object& a) {
        const apibrm::python::MatrixArg view(a, "array");
        const py::array source = py::array::ensure(a);
        const bool copied = !source || view.view().data() != static_cast<const double*>(source.data());
        return py::make_tuple(reinterpret_cast<std::uintptr_t>(view.view().data()), copied);
      },
      py::arg("array"), "(address, copied): how a call reads a path or a state array (tests/python/test_errors.py).");
  m.def("_raise", &raise_kind, py::arg("kind"), "Throws a C++ exception of one kind (tests of the error translation).");
  apibrm::python::bind_domains(m);
  apibrm::python::bind_learner(m);
  apibrm::python::bind_solvers(m);
  apibrm::python::bind_theory(m);
  apibrm::python::bind_theory_samples(m);
}
