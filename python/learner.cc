// The learner from Python: fit_offline (Algorithm 1, offline API-BRMε on a data set, thesis §3.14
// and §5.4 Method-1), the Q̂ it returns (eq. 3.69-3.72: Q̂(s, a) = Σ_u α_u κ(z, z_u) + b), model.json
// in and out, and run (`apibrm run` without the command line).
#include <filesystem>
#include <optional>

#include "config/evaluation_settings.h"
#include "config/learner_options.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/rl/api_brm.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "core/rl/result_columns.h"
#include "core/rl/sampling.h"
#include "core/svr/info_columns.h"
#include "experiments/model_file.h"
#include "experiments/run_experiment.h"
#include "experiments/run_folder.h"
#include "experiments/run_results.h"
#include "experiments/saved_q.h"
#include "python/bindings.h"
#include "python/convert.h"

namespace apibrm::python {

namespace {

// iterations.csv's learner columns (core/rl/result_columns.h, core/svr/info_columns.h).
py::dict iteration_dict(const PolicyIterationRecord& r) {
  const RecordColumns& k = record_columns();
  const auto info = [](const PolicyIterationRecord& x) -> const svr::Info& { return x.svr; };
  std::vector<Column<PolicyIterationRecord>> columns{k.iteration, k.transitions, k.samples, k.points, k.rank};
  for (const auto& c : svr::info_columns().all()) columns.push_back(via<PolicyIterationRecord>(c, info));
  return dict_of(columns, r);
}

QHat fit_offline(const py::object& transitions, const py::object& config, const py::object& seed, Threads threads) {
  Config c = config_arg(config);
  if (!seed.is_none()) c.set("experiment.seed=" + std::to_string(seed.cast<long>()));
  if (py::isinstance<py::str>(transitions)) c.set("sampling.transitions=\"" + transitions.cast<std::string>() + "\"");
  if (c.string("experiment.algorithm") != "api_brm")
    throw ConfigError("experiment.algorithm = \"" + c.string("experiment.algorithm") +
                      "\": fit_offline learns API-BRM-epsilon; apibrm.run runs the baselines");
  auto setup = std::make_shared<Setup>(make_setup(c));
  const Dataset data = dataset_arg(transitions, *setup->domain);
  const ApiBrmOptions options = api_options(c, setup->domain->tabular().has_value());
  ApiBrmResult result;
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    result = offline_api_brm(data, *setup->map, *setup->kernel, setup->domain->discount(), options);
  }
  QHat q{std::make_shared<const Config>(c), setup, result.q, result.q, "api_brm", setup->seed, 0, py::list()};
  for (const PolicyIterationRecord& r : result.iterations) q.iterations.append(iteration_dict(r));
  return q;
}

QHat load(const std::string& path) {
  experiments::SavedQ s = experiments::read_saved_q(path);
  auto setup = std::make_shared<Setup>(std::move(s.setup));
  QHat q{std::make_shared<const Config>(s.config), setup, s.q, std::dynamic_pointer_cast<const KernelQFunction>(s.q), s.algorithm,
         s.seed, s.evaluation_point, py::list()};
  return q;
}

void save(const QHat& q, const std::string& path) {
  if (!q.kernel_q) throw InputError(path + ": only API-BRM-epsilon's kernel Q-hat is saved as model.json (this one is " + q.algorithm + "'s)");
  experiments::write_file_atomic(path, experiments::model_json(*q.config, *q.kernel_q, q.seed, q.evaluation_point));
}

// The states of values() and greedy(): n × state_dim rows, or one 1-D state (one = true, n = 1).
struct StatesArg {
  MatrixArg m;
  bool one;
  Index rows() const { return one ? 1 : m.rows(); }
  State state(Index i) const { return one ? State(m.view().col(0)) : State(m.view().row(i).transpose()); }
};

StatesArg states_arg(const QHat& q, const py::object& states) {
  const py::array a = py::array::ensure(states);
  const bool one = a && a.ndim() == 1;
  StatesArg s{MatrixArg(states, "states", one ? -1 : q.domain().state_dim()), one};
  if (one && s.m.rows() != q.domain().state_dim()) throw InputError("states: a state has " + std::to_string(q.domain().state_dim()) + " variables");
  return s;
}

// Q(s, ·) for every row of states (n × A), or one state's A values for a 1-D state.
py::object values(const QHat& q, const py::object& states, Threads threads) {
  const StatesArg s = states_arg(q, states);
  Matrix out(s.rows(), q.domain().num_actions());
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    parallel_for(s.rows(), [&](long i) { out.row(i) = q.q->values(s.state(i)).transpose(); });
  }
  if (s.one) return py::cast(Vector(out.row(0).transpose()));
  return py::cast(out);
}

// The library's greedy action (the certified fast path of a kernel Q̂, the lowest index on ties),
// as GreedyPolicy acts in every run and `apibrm simulate --model`.
py::object greedy(const QHat& q, const py::object& states, Threads threads) {
  const StatesArg s = states_arg(q, states);
  std::vector<long> out(static_cast<size_t>(s.rows()));
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    parallel_for(s.rows(), [&](long i) { out[static_cast<size_t>(i)] = q.q->greedy_action(s.state(i)); });
  }
  if (s.one) return py::int_(out[0]);
  return py::array(py::cast(out));
}

// A config value in TOML syntax for Config::set: numbers, booleans, strings, lists of numbers.
std::string toml_value(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long>());
  if (py::isinstance<py::float_>(v)) return py::repr(py::float_(v.cast<double>())).cast<std::string>();  // the shortest round trip
  if (py::isinstance<py::str>(v)) return "\"" + v.cast<std::string>() + "\"";
  std::string list;
  for (const py::handle& x : v) list += (list.empty() ? "" : ", ") + py::repr(py::float_(x.cast<double>())).cast<std::string>();
  return "[" + list + "]";
}

// The score of greedy(Q̂) on the config's evaluation grid, as `apibrm evaluate` computes it.
py::dict evaluate(const QHat& q, const py::object& seed, const py::dict& evaluation, Threads threads) {
  Config c = *q.config;
  for (const auto& [k, v] : evaluation) c.set("evaluation." + py::str(k).cast<std::string>() + "=" + toml_value(v));
  const long s = seed.is_none() ? q.seed : seed.cast<long>();
  require(s >= 0, "seed", static_cast<double>(s), ">= 0");
  const ContinuousSettings cs = continuous_settings(c, q.domain());
  EvaluationResult ev;
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    ev = evaluate_policy(q.domain(), GreedyPolicy(q.q, q.domain().num_actions()), cs.eval, {static_cast<std::uint64_t>(s), q.evaluation_point});
  }
  // The manifest's evaluation fields, and evaluation.csv's columns as arrays (states: the n × d matrix).
  py::dict d;
  const EvaluationColumns& e = evaluation_columns();
  for (const auto* c : {&e.score, &e.balancing_steps, &e.survived_fraction, &e.goal_fraction}) d[py::str(c->name)] = cell_object(c->get(ev));
  d[py::str(experiments::result_fields().evaluation_states.name)] = cs.eval.initial_states.size();
  Matrix states(static_cast<Index>(ev.per_state.size()), q.domain().state_dim());
  for (size_t i = 0; i < ev.per_state.size(); ++i) states.row(static_cast<Index>(i)) = ev.per_state[i].state.transpose();
  py::dict per;  // evaluation.csv's rows
  per["states"] = states;
  for (const auto* c : {&e.mean_return, &e.mean_steps, &e.state_survived_fraction, &e.state_goal_fraction}) {
    std::vector<double> column;
    for (const InitialStateResult& r : ev.per_state) column.push_back(std::get<double>(c->get(r)));
    per[py::str(c->name)] = py::array(py::cast(column));
  }
  d["per_state"] = per;
  return d;
}

void bind_qhat(py::module_& m) {
  py::class_<QHat>(m, "QHat", "A learnt Q-hat (eq. 3.69: Q(s, a) = sum_u alpha_u kappa(z, z_u) + b, z = (phi(s), psi(a))).")
      .def("values", &values, py::arg("states"), py::arg("threads") = py::none(),
           "Q(s, .) for each row of states (n x state_dim -> n x num_actions), or for one 1-D state.")
      .def("greedy", &greedy, py::arg("states"), py::arg("threads") = py::none(),
           "argmax_a Q(s, a) for each row (an int for one 1-D state): the greedy action every run takes, the lowest index on ties.")
      .def_property_readonly("support", [](const QHat& q) { return q.kernel_q ? py::cast(q.kernel_q->points()) : py::none(); },
                             "the expansion's points z_u, one row each (m x dim z)")
      .def_property_readonly("alpha", [](const QHat& q) { return q.kernel_q ? py::cast(q.kernel_q->alpha()) : py::none(); },
                             "the weights alpha_u of the points (eq. 3.70)")
      .def_property_readonly("bias", [](const QHat& q) { return q.kernel_q ? py::cast(q.kernel_q->bias()) : py::none(); })
      .def_property_readonly("iterations", [](const QHat& q) { return q.iterations; },
                             "fit_offline: one dict per policy iteration (samples, n_support, objective, kkt_violation, status, ...)")
      .def_property_readonly("domain", [](const QHat& q) { return std::shared_ptr<Domain>(q.setup, q.setup->domain.get()); })
      .def_property_readonly("config", [](const QHat& q) { return json_loads(q.config->to_json().dump()); })
      .def_property_readonly("config_hash", [](const QHat& q) { return q.config->hash(); })
      .def_readonly("algorithm", &QHat::algorithm)
      .def_readonly("seed", &QHat::seed)
      .def("evaluate", &evaluate, py::arg("seed") = py::none(), py::arg("evaluation") = py::dict(), py::arg("threads") = py::none(),
           "The score of greedy(Q-hat) on the config's evaluation grid (continuous domains), as 'apibrm evaluate': score, "
           "balancing_steps, survived_fraction, goal_fraction, evaluation_states and per_state (evaluation.csv's rows). "
           "evaluation={'runs': 2, ...} changes evaluation.* keys; seed defaults to the model's.")
      .def("save", &save, py::arg("path"), "Write model.json (the command line's format: apibrm evaluate reads it), atomically.")
      .def_static("load", &load, py::arg("path"), "Read a model.json, linear_model.json or fqi_model.json a run wrote.")
      .def("__repr__", [](const QHat& q) {
        return "apibrm.QHat(" + q.algorithm + ", " + q.domain().name() +
               (q.kernel_q ? ", " + std::to_string(q.kernel_q->num_points()) + " points" : std::string()) + ")";
      });
}

py::dict run(const py::object& config, const py::object& seed, const py::object& out, bool overwrite, Threads threads) {
  Config c = config_arg(config);
  if (!seed.is_none()) c.set("experiment.seed=" + std::to_string(seed.cast<long>()));
  const std::filesystem::path target = out.is_none() ? std::filesystem::path() : experiments::output_path("out", out.cast<std::string>());
  experiments::RunOutput output;
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    // The folder first: an existing or unwritable out is refused before the run, not after it.
    std::optional<experiments::RunFolder> folder;
    if (!target.empty()) folder.emplace(target, overwrite, "out");
    output = experiments::run_experiment(c, {target, nullptr});
    if (folder) {
      for (const auto& [name, content] : output.files) folder->write(name, content);
      folder->commit();
    }
  }
  return json_loads(output.files.at("manifest.json"))["results"].cast<py::dict>();
}

}  // namespace

void bind_learner(py::module_& m) {
  bind_qhat(m);
  m.def("fit_offline", &fit_offline, py::arg("transitions"), py::arg("config") = py::none(), py::arg("seed") = py::none(),
        py::arg("threads") = py::none(),
        "Offline API-BRM-epsilon (Algorithm 1) on a data set: the path of a transitions.csv or a dict of arrays (states, actions, "
        "rewards, next_states, terminals). config: None (the defaults), a TOML path or a dict of sections; it names the domain, the "
        "kernel, the SVR (eq. 3.52) and api.iterations. Returns the last Q-hat_K. A transitions.csv gives the model.json "
        "'apibrm run CONFIG --set sampling.transitions=PATH' writes.");
  m.def("load_model", &load, py::arg("path"), "The same as QHat.load.");
  m.def("run", &run, py::arg("config") = py::none(), py::arg("seed") = py::none(), py::arg("out") = py::none(),
        py::arg("overwrite") = false, py::arg("threads") = py::none(),
        "One experiment, as 'apibrm run': returns the results of its manifest.json as a dict; with out=DIR the run folder is "
        "written there atomically (refused if it exists, unless overwrite=True).");
  m.def(
      "collect_transitions",
      [](const Domain& d, long n, int steps, std::uint64_t seed) {
        if (n < 1 || n > limits::kMaxSamples) throw ConfigError("n = " + std::to_string(n) + ": must be in [1, 1e8]");
        if (steps < 1) throw ConfigError("steps = " + std::to_string(steps) + ": must be >= 1");
        Rng rng(seed);
        return dataset_dict(collect_transitions(d, UniformPolicy(d.num_actions()), n, steps, rng), d.state_dim());
      },
      py::arg("domain"), py::arg("n"), py::arg("steps") = 20, py::arg("seed") = 1,
      "n transitions of the uniform behaviour in episodes of `steps` from the initial states (sampling.steps; thesis §5.4), "
      "drawn from apibrm.Rng(seed): the data 'apibrm check capacity' and 'check rate' draw with the same seed.");
}

}  // namespace apibrm::python
