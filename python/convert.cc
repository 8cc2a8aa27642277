#include "python/convert.h"

#include <cmath>

#include "config/choices.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/mdp/domain.h"
#include "core/parallel.h"
#include "experiments/transitions_csv.h"

namespace apibrm::python {

namespace {

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The object as an array of real numbers (bool, integers, floats), else an InputError naming it.
py::array real_array(const py::handle& obj, const std::string& name) {
  py::array a = py::array::ensure(obj);
  if (!a) throw InputError(name + ": not an array of numbers");
  const char kind = a.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f')
    throw InputError(name + ": dtype " + py::str(a.dtype()).cast<std::string>() + " is not a real number type (float64 is read in place)");
  return a;
}

}  // namespace

MatrixArg::MatrixArg(const py::handle& obj, const std::string& name, Index cols, bool allow_empty) {
  const py::array a = real_array(obj, name);
  if (a.ndim() != 1 && a.ndim() != 2)
    throw InputError(name + ": shape " + shape_of(a) + ", a 1-D (n) or 2-D (n x d) array is needed");
  rows_ = static_cast<Index>(a.shape(0));
  cols_ = a.ndim() == 1 ? 1 : static_cast<Index>(a.shape(1));
  if (cols > 0 && cols_ != cols)
    throw InputError(name + ": shape " + shape_of(a) + ", " + std::to_string(cols) + " columns are needed (one per state variable)");
  if (!allow_empty && (rows_ == 0 || cols_ == 0)) throw InputError(name + ": the array is empty");
  data_ = py::array_t<double, py::array::f_style | py::array::forcecast>::ensure(a);
  if (!data_) throw InputError(name + ": cannot be read as float64");
  const MatrixView m = view();
  for (Index i = 0; i < rows_; ++i)  // a NaN row is refused, never read as a state (REFERENCE, "The Python module")
    if (!m.row(i).allFinite()) throw InputError(name + ": row " + std::to_string(i) + " has a NaN or infinite value");
}

Vector vector_arg(const py::handle& obj, const std::string& name, Index n) {
  const py::array a = real_array(obj, name);
  if (a.ndim() != 1) throw InputError(name + ": shape " + shape_of(a) + ", a 1-D array is needed");
  if (n >= 0 && a.shape(0) != n)
    throw InputError(name + ": length " + std::to_string(a.shape(0)) + ", " + std::to_string(n) + " is needed");
  const auto f = py::array_t<double, py::array::forcecast>::ensure(a);
  const Vector v = Eigen::Map<const Vector>(f.data(), static_cast<Index>(f.shape(0)));
  for (Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i))) throw InputError(name + ": entry " + std::to_string(i) + " is a NaN or infinite value");
  return v;
}

std::vector<long> integer_arg(const py::handle& obj, const std::string& name, Index n) {
  py::array a = py::array::ensure(obj);
  if (!a) throw InputError(name + ": not an array of integers");
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw InputError(name + ": dtype " + py::str(a.dtype()).cast<std::string>() + ", integers are needed");
  if (a.ndim() != 1) throw InputError(name + ": shape " + shape_of(a) + ", a 1-D array is needed");
  if (n >= 0 && a.shape(0) != n)
    throw InputError(name + ": length " + std::to_string(a.shape(0)) + ", " + std::to_string(n) + " is needed");
  const auto f = py::array_t<long, py::array::forcecast>::ensure(a);
  return {f.data(), f.data() + f.shape(0)};
}

Config config_arg(const py::handle& config) {
  Config c = Config::defaults();
  if (config.is_none()) {
  } else if (py::isinstance<py::str>(config)) {
    c = Config::from_file(config.cast<std::string>());
  } else if (py::isinstance<py::dict>(config)) {
    const std::string text = py::module_::import("json").attr("dumps")(config).cast<std::string>();
    c = Config::from_json(nlohmann::json::parse(text), "config");
  } else {
    throw ConfigError("config: a path to a TOML file, a dict of sections or None, not " + py::str(config.get_type()).cast<std::string>());
  }
  check_choices(c);
  return c;
}

DomainParams domain_params_arg(const py::dict& params) {
  DomainParams p;
  for (const auto& [k, v] : params) {
    const std::string key = py::str(k);
    if (py::isinstance<py::bool_>(v)) p[key] = v.cast<bool>() ? 1.0 : 0.0;
    else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) p[key] = v.cast<double>();
    else if (py::isinstance<py::str>(v)) p[key] = v.cast<std::string>();
    else if (const py::array a = py::array::ensure(v); a && a.ndim() == 0) p[key] = real_array(a, "domain." + key).attr("item")().cast<double>();
    else {
      const Vector list = vector_arg(v, "domain." + key);
      p[key] = std::vector<double>(list.data(), list.data() + list.size());
    }
  }
  return p;
}

namespace {

// Finite entries of an n × D array, else the InputError names the array and the row.
void require_finite(const MatrixView& m, const std::string& name) {
  for (Index i = 0; i < m.rows(); ++i)
    if (!m.row(i).allFinite()) throw InputError(name + ": row " + std::to_string(i) + " has a NaN or infinite value");
}

std::vector<long> terminals_of(const py::dict& d, Index n) {
  if (!d.contains("terminals")) return std::vector<long>(static_cast<size_t>(n), 0);
  py::array a = py::array::ensure(d["terminals"]);
  if (a && a.dtype().kind() == 'b') a = a.attr("astype")("int64");
  std::vector<long> t = integer_arg(a ? py::object(a) : py::object(d["terminals"]), "terminals", n);
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] != 0 && t[i] != 1) throw InputError("terminals: row " + std::to_string(i) + " is " + std::to_string(t[i]) + ", must be 0 or 1");
  return t;
}

}  // namespace

Dataset dataset_arg(const py::handle& transitions, const Domain& domain) {
  if (py::isinstance<py::str>(transitions)) return experiments::read_transitions_csv(transitions.cast<std::string>(), domain);
  if (!py::isinstance<py::dict>(transitions))
    throw InputError("transitions: the path of a transitions.csv or a dict of arrays (states, actions, rewards, next_states, terminals)");
  const py::dict d = transitions.cast<py::dict>();
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    if (key != "states" && key != "actions" && key != "rewards" && key != "next_states" && key != "terminals")
      throw InputError("transitions: unknown key '" + key + "' (known: states, actions, rewards, next_states, terminals)");
  }
  for (const char* key : {"states", "actions", "rewards", "next_states"})
    if (!d.contains(key)) throw InputError(std::string("transitions: missing '") + key + "'");
  const int D = domain.state_dim();
  const MatrixArg states(d["states"], "states", D), next(d["next_states"], "next_states", D);
  const Index n = states.rows();
  if (n > limits::kMaxSamples) throw InputError("transitions: more than 1e8 transitions");
  if (next.rows() != n) throw InputError("next_states: " + std::to_string(next.rows()) + " rows, states has " + std::to_string(n));
  require_finite(states.view(), "states");
  require_finite(next.view(), "next_states");
  const std::vector<long> actions = integer_arg(d["actions"], "actions", n);
  const Vector rewards = vector_arg(d["rewards"], "rewards", n);
  const std::vector<long> terminals = terminals_of(d, n);
  Dataset data(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const long a = actions[static_cast<size_t>(i)];
    if (a < 0 || a >= domain.num_actions())
      throw InputError("actions: row " + std::to_string(i) + " is " + std::to_string(a) + ", not in 0.." + std::to_string(domain.num_actions() - 1));
    if (!std::isfinite(rewards(i))) throw InputError("rewards: row " + std::to_string(i) + " is not finite");
    data[static_cast<size_t>(i)] = {states.view().row(i).transpose(), static_cast<Action>(a), rewards(i), next.view().row(i).transpose(),
                                    terminals[static_cast<size_t>(i)] == 1};
  }
  return data;
}

py::dict dataset_dict(const Dataset& data, int state_dim) {
  const Index n = static_cast<Index>(data.size());
  Matrix s(n, state_dim), sn(n, state_dim);
  Vector r(n);
  py::array_t<long> a(n), term(n);
  auto av = a.mutable_unchecked<1>();
  auto tv = term.mutable_unchecked<1>();
  for (Index i = 0; i < n; ++i) {
    const Transition& t = data[static_cast<size_t>(i)];
    s.row(i) = t.state.transpose();
    sn.row(i) = t.next_state.transpose();
    r(i) = t.reward;
    av(i) = t.action;
    tv(i) = t.terminal ? 1 : 0;
  }
  py::dict d;
  d["states"] = s;
  d["actions"] = a;
  d["rewards"] = r;
  d["next_states"] = sn;
  d["terminals"] = term;
  return d;
}

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

ThreadScope::ThreadScope(Threads threads) : previous_(threads_setting()) {
  if (!threads) return;
  if (*threads < 0 || *threads > limits::kMaxThreads)
    throw ConfigError("threads = " + std::to_string(*threads) + ": must be between 0 (every core) and " + std::to_string(limits::kMaxThreads));
  set_threads(*threads);
}

ThreadScope::~ThreadScope() { set_threads(previous_); }

py::object cell_object(const Cell& c) {
  if (std::holds_alternative<long>(c)) return py::int_(std::get<long>(c));
  if (std::holds_alternative<double>(c)) return py::float_(std::get<double>(c));
  if (std::holds_alternative<std::string>(c)) return py::str(std::get<std::string>(c));
  return py::none();
}

}  // namespace apibrm::python
