// The SVR solvers from Python (docs/ARCHITECTURE.md, "The math contract"):
//   svr_fit        the batch dual (3.52) with all c_t = 1, C_t = C: LIBSVM's ε-SVR (svm-train -s 3),
//                  solved by SMO as `apibrm svr` solves it (or by the primal Newton, §3.13);
//   IncrementalSvr the exact incremental and decremental solver (§3.12, C.7) on points with the
//                  RBF kernel exp(−γ‖x − x'‖²): after every add, remove or update its solution is the
//                  batch solution of the samples it holds.
#include <algorithm>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "core/kernels/feature_kernel.h"
#include "core/kernels/kernel_matrix.h"
#include "core/kernels/sample_stores.h"
#include "core/svr/info_columns.h"
#include "core/svr/incremental.h"
#include "core/svr/primal_newton.h"
#include "core/svr/smo.h"
#include "python/bindings.h"
#include "python/convert.h"

namespace apibrm::python {

namespace {

py::dict info_dict(const svr::Info& i) { return dict_of(svr::info_columns().all(), i); }

py::array sets_array(const std::vector<svr::SvSet>& sets) {
  py::array_t<int> out(static_cast<py::ssize_t>(sets.size()));
  auto v = out.mutable_unchecked<1>();
  for (size_t i = 0; i < sets.size(); ++i) v(static_cast<py::ssize_t>(i)) = static_cast<int>(sets[i]);
  return out;
}

// A fitted ε-SVR: f(x) = Σ_t β_t k(x_t, x) + b.
struct SvrModel {
  std::string kernel;  // rbf, linear or precomputed
  double gamma = 0.0;
  Index dim = 0;       // features per point (0 when precomputed)
  std::shared_ptr<const FeatureKernelMatrix> train;  // the training points' kernel (nullptr when precomputed)
  svr::Solution solution;
};

Vector predict(const SvrModel& m, const py::object& points) {
  if (!m.train) {
    const MatrixArg k(points, "K", m.solution.beta.size());
    return k.view() * m.solution.beta + Vector::Constant(k.rows(), m.solution.bias);
  }
  const MatrixArg z(points, "X", m.dim);
  Vector out(z.rows());
  for (Index i = 0; i < z.rows(); ++i) out(i) = m.train->against(z.view().row(i).transpose()).dot(m.solution.beta) + m.solution.bias;
  return out;
}

struct SvrArgs {
  std::string kernel = "rbf";
  double C = 1.0, epsilon = 0.1, cache_mb = 100.0;
  py::object gamma, tolerance, delta;
  bool shrinking = true, primal = false, float_rows = true;
};

svr::Solution solve(const KernelMatrix& k, const svr::Problem& problem, const SvrArgs& a) {
  const auto cache = static_cast<std::size_t>(a.cache_mb * 1024 * 1024);
  if (a.primal) {
    svr::PrimalSettings o;
    if (!a.delta.is_none()) o.delta = a.delta.cast<double>();
    if (!a.tolerance.is_none()) o.tolerance = a.tolerance.cast<double>();
    o.cache_bytes = cache;
    return svr::solve_primal_newton(k, problem, o);
  }
  svr::SmoSettings o;
  if (!a.tolerance.is_none()) o.tolerance = a.tolerance.cast<double>();
  o.shrinking = a.shrinking;
  o.cache_bytes = cache;
  o.float_rows = a.float_rows;  // true: as `apibrm svr` (LIBSVM's Qfloat for computed rows)
  return svr::solve_smo(k, problem, o);
}

SvrModel svr_fit(const py::object& data, const py::object& y, const SvrArgs& a) {
  if (a.kernel != "rbf" && a.kernel != "linear" && a.kernel != "precomputed")
    throw ConfigError("kernel = " + a.kernel + ": must be rbf, linear or precomputed (-t 2, 0, 4)");
  require(a.C > 0, "C", a.C, "> 0");
  require(a.epsilon >= 0, "epsilon", a.epsilon, ">= 0");
  require(a.cache_mb > 0, "cache_mb", a.cache_mb, "> 0");
  if (!a.tolerance.is_none()) require(a.tolerance.cast<double>() > 0, "tolerance", a.tolerance.cast<double>(), "> 0");
  if (!a.delta.is_none() && !a.primal) throw ConfigError("delta: only with primal=True (the dual solver has no Delta)");
  if (!a.delta.is_none()) require(a.delta.cast<double>() > a.epsilon, "delta", a.delta.cast<double>(), "> epsilon, or inf");
  const MatrixArg d(data, a.kernel == "precomputed" ? "K" : "X");
  const Vector target = vector_arg(y, "y", d.rows());
  if (!d.view().allFinite() || !target.allFinite()) throw InputError("svr_fit: a NaN or infinite value in the data");
  SvrModel m{a.kernel, a.gamma.is_none() ? 1.0 / static_cast<double>(d.cols()) : a.gamma.cast<double>(), 0, nullptr, {}};
  require(m.gamma > 0, "gamma", m.gamma, "> 0");
  std::shared_ptr<const KernelMatrix> k;
  if (a.kernel == "precomputed") {
    if (d.rows() != d.cols()) throw InputError("K: a square n x n Gram matrix is needed");
    k = std::make_shared<DenseKernelMatrix>(Matrix(d.view()));
  } else {
    m.dim = d.cols();
    m.train = std::make_shared<FeatureKernelMatrix>(Matrix(d.view()), a.kernel == "linear" ? FeatureKernelMatrix::Type::linear : FeatureKernelMatrix::Type::rbf, m.gamma);
    k = m.train;
  }
  const svr::Problem problem = svr::Problem::uniform(target, a.C, a.epsilon, true);
  const py::gil_scoped_release release;
  m.solution = solve(*k, problem, a);
  return m;
}

// The incremental solver with the points it holds (the store must outlive the solver).
struct Incremental {
  Incremental(double gamma, double C, double epsilon, bool bias) : store(gamma), svr(store, {epsilon, bias}), gamma(gamma), C(C) {
    require(gamma > 0, "gamma", gamma, "> 0");
    require(C > 0, "C", C, "> 0");
  }
  PointSampleStore store;
  svr::IncrementalSvr svr;
  std::unordered_map<svr::SampleId, Vector> x;
  double gamma, C;
  Index dim = -1;
  svr::SampleId known(long id) const {
    if (id < 0 || !svr.contains(static_cast<svr::SampleId>(id))) throw py::key_error("sample " + std::to_string(id) + ": not in the solver");
    return static_cast<svr::SampleId>(id);
  }
};

long incremental_add(Incremental& s, const py::object& point, double y, const py::object& box) {
  const Vector p = vector_arg(point, "x", s.dim);
  if (!p.allFinite() || !std::isfinite(y)) throw InputError("add: a NaN or infinite value");
  const double C = box.is_none() ? s.C : box.cast<double>();
  require(C > 0, "C", C, "> 0");
  const svr::SampleId id = s.store.insert(p);
  s.dim = p.size();
  s.x[id] = p;
  s.svr.add(id, y, 1.0, C);
  return static_cast<long>(id);
}

// f(x) = Σ_t β_t exp(−γ‖x − x_t‖²) + b over the support vectors (β_t ≠ 0), gathered once.
Vector incremental_predict(const Incremental& s, const py::object& points) {
  const MatrixArg z(points, "X", s.dim);
  const Vector beta = s.svr.betas();
  std::vector<Index> support;
  for (Index t = 0; t < beta.size(); ++t)
    if (beta(t) != 0.0) support.push_back(t);
  Matrix sv(static_cast<Index>(support.size()), std::max<Index>(s.dim, 0));
  for (size_t k = 0; k < support.size(); ++k) sv.row(static_cast<Index>(k)) = s.x.at(s.svr.ids()[static_cast<size_t>(support[k])]).transpose();
  Vector out = Vector::Constant(z.rows(), s.svr.bias());
  for (Index i = 0; i < z.rows(); ++i)
    for (size_t k = 0; k < support.size(); ++k)
      out(i) += beta(support[k]) * std::exp(-s.gamma * (z.view().row(i) - sv.row(static_cast<Index>(k))).squaredNorm());
  return out;
}

void bind_incremental(py::module_& m) {
  py::class_<Incremental>(m, "IncrementalSvr",
                          "The exact incremental / decremental epsilon-SVR (thesis §3.12, C.7) with the RBF kernel exp(-gamma |x - x'|^2): "
                          "after every add, remove or update the solution equals svr_fit's on the same samples.")
      .def(py::init<double, double, double, bool>(), py::arg("gamma"), py::arg("C") = 1.0, py::arg("epsilon") = 0.1, py::arg("bias") = true)
      .def("add", &incremental_add, py::arg("x"), py::arg("y"), py::arg("C") = py::none(), "A new sample (x, y); returns its id.")
      .def("remove", [](Incremental& s, long id) { const auto k = s.known(id); s.svr.remove(k); s.store.erase(k); s.x.erase(k); }, py::arg("id"))
      .def("update", [](Incremental& s, long id, double y) { s.svr.update_target(s.known(id), y); }, py::arg("id"), py::arg("y"),
           "A new target for a sample (remove, then add again).")
      .def("predict", &incremental_predict, py::arg("X"))
      .def_property_readonly("ids", [](const Incremental& s) { return s.svr.ids(); })
      .def_property_readonly("beta", [](const Incremental& s) { return s.svr.betas(); }, "beta_t = alpha_t - alpha*_t, in the order of ids")
      .def_property_readonly("bias", [](const Incremental& s) { return s.svr.bias(); })
      .def_property_readonly("sets", [](const Incremental& s) { return sets_array(s.svr.solution().sets); }, "0 remaining, 1 margin, 2 error")
      .def_property_readonly("info", [](const Incremental& s) { return info_dict(s.svr.info()); })
      .def("__len__", [](const Incremental& s) { return s.svr.size(); });
}

}  // namespace

void bind_solvers(py::module_& m) {
  py::class_<SvrModel>(m, "SvrModel", "A fitted epsilon-SVR: f(x) = sum_t beta_t k(x_t, x) + b.")
      .def_property_readonly("beta", [](const SvrModel& s) { return s.solution.beta; })
      .def_property_readonly("bias", [](const SvrModel& s) { return s.solution.bias; })
      .def_property_readonly("rho", [](const SvrModel& s) { return -s.solution.bias; }, "LIBSVM's rho = -b")
      .def_property_readonly("sets", [](const SvrModel& s) { return sets_array(s.solution.sets); }, "0 remaining, 1 margin, 2 error")
      .def_property_readonly("gamma", [](const SvrModel& s) { return s.gamma; })
      .def_property_readonly("info", [](const SvrModel& s) { return info_dict(s.solution.info); })
      .def("predict", &predict, py::arg("X"), "f at each row of X (or of K_test, m x n, for a precomputed kernel)");
  m.def(
      "svr_fit",
      [](const py::object& data, const py::object& y, const std::string& kernel, double C, double epsilon, const py::object& gamma,
         const py::object& tolerance, bool shrinking, double cache_mb, bool primal, const py::object& delta, bool float_rows) {
        return svr_fit(data, y, {kernel, C, epsilon, cache_mb, gamma, tolerance, delta, shrinking, primal, float_rows});
      },
      py::arg("X"), py::arg("y"), py::arg("kernel") = "rbf", py::arg("C") = 1.0, py::arg("epsilon") = 0.1, py::arg("gamma") = py::none(),
      py::arg("tolerance") = py::none(), py::arg("shrinking") = true, py::arg("cache_mb") = 100.0, py::arg("primal") = false,
      py::arg("delta") = py::none(), py::arg("float_rows") = true,
      "epsilon-SVR (the dual 3.52 with c_t = 1), as 'apibrm svr' with LIBSVM's flags: kernel rbf/linear/precomputed (-t 2/0/4; "
      "X is then the n x n Gram K), C (-c), epsilon (-p), gamma (-g, default 1/#features), tolerance (-e), shrinking (-h), "
      "cache_mb (-m), primal and delta (--primal, --delta: the finite Newton on l_{eps,Delta}, §3.13). float_rows: computed kernel "
      "rows cached in float as LIBSVM and apibrm svr do (False: exact double rows, for tight tolerances).");
  bind_incremental(m);
}

}  // namespace apibrm::python
