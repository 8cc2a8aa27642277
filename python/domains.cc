// The thesis' benchmarks as generative models (§5.4): apibrm.make_domain(name, **params) with the
// parameters of docs/REFERENCE.md, "Domains"; reset draws an initial state, step one transition.
#include "core/domains/domain_spec.h"
#include "core/domains/registry.h"
#include "core/error.h"
#include "python/bindings.h"
#include "python/convert.h"

namespace apibrm::python {

namespace {

State state_arg(const Domain& d, const py::object& s) { return vector_arg(s, "state", d.state_dim()); }

Action action_arg(const Domain& d, long a) {
  if (a < 0 || a >= d.num_actions())
    throw InputError("action " + std::to_string(a) + ": not in 0.." + std::to_string(d.num_actions() - 1) + " (" + d.name() + ")");
  return static_cast<Action>(a);
}

py::list parameter_table(const std::string& name) {
  py::list rows;
  for (const ParameterSpec& p : domain_spec(name).parameters) {
    py::dict r;
    r["name"] = p.name;
    r["default"] = p.fallback;
    r["unit"] = p.unit;
    r["meaning"] = p.meaning;
    rows.append(r);
  }
  return rows;
}

void bind_rng(py::module_& m) {
  py::class_<Rng>(m, "Rng", "The library's random stream (std::mt19937_64); every stochastic call takes one or a seed.")
      .def(py::init<std::uint64_t>(), py::arg("seed") = 1)
      .def("__repr__", [](const Rng&) { return std::string("apibrm.Rng(mt19937_64)"); });
}

void bind_step_result(py::module_& m) {
  py::class_<StepResult>(m, "StepResult", "One draw of the generative model: next_state, reward, terminal, goal.")
      .def_readonly("next_state", &StepResult::next_state)
      .def_readonly("reward", &StepResult::reward)
      .def_readonly("terminal", &StepResult::terminal)
      .def_readonly("goal", &StepResult::goal)
      .def("__iter__", [](const StepResult& r) { return py::iter(py::make_tuple(r.next_state, r.reward, r.terminal, r.goal)); })
      .def("__repr__", [](const StepResult& r) {
        return "StepResult(reward=" + std::to_string(r.reward) + ", terminal=" + (r.terminal ? "True" : "False") + ")";
      });
}

}  // namespace

void bind_domains(py::module_& m) {
  bind_rng(m);
  bind_step_result(m);
  py::class_<Domain, std::shared_ptr<Domain>>(m, "Domain", "A benchmark's generative model (thesis §5.4); make one with apibrm.make_domain.")
      .def_property_readonly("name", &Domain::name)
      .def_property_readonly("state_dim", &Domain::state_dim)
      .def_property_readonly("num_actions", &Domain::num_actions)
      .def_property_readonly("discount", &Domain::discount, "gamma")
      .def_property_readonly("control_step", &Domain::control_step, "seconds of simulated time per step (1 on finite domains)")
      .def_property_readonly("state_names", &Domain::state_names)
      .def_property_readonly("action_names", &Domain::action_names)
      .def_property_readonly("actions", [](const Domain& d) {
        py::list a;
        for (int i = 0; i < d.num_actions(); ++i) a.append(i);
        return a;
      }, "the action indices 0..num_actions-1")
      .def_property_readonly("finite", [](const Domain& d) { return d.tabular().has_value(); })
      .def("reset", [](const Domain& d, Rng& rng) { return d.initial_state(rng); }, py::arg("rng"),
           "A draw from the initial-state distribution.")
      .def("step", [](const Domain& d, const py::object& s, long a, Rng& rng) { return d.step(state_arg(d, s), action_arg(d, a), rng); },
           py::arg("state"), py::arg("action"), py::arg("rng"),
           "One transition (r, s') ~ P(.|s, a): a StepResult (next_state, reward, terminal, goal). A terminal state absorbs.")
      .def("is_terminal", [](const Domain& d, const py::object& s) { return d.is_terminal(state_arg(d, s)); }, py::arg("state"))
      .def("features", [](const Domain& d, const py::object& s) { return d.features(state_arg(d, s)); }, py::arg("state"),
           "phi(s), the state part of the kernel input z = (phi(s), psi(a))")
      .def("__repr__", [](const Domain& d) { return "apibrm.Domain('" + d.name() + "')"; });
  m.def(
      "make_domain",
      [](const std::string& name, const py::kwargs& params) {
        return std::shared_ptr<Domain>(make_domain(name, domain_params_arg(params)));
      },
      py::arg("name"),
      "A registered domain with parameters as keywords (apibrm.domain_parameters(name) lists them), e.g. "
      "make_domain('inverted_pendulum', noise=0). Unknown names and parameters raise ValueError.");
  m.def("domains", &domain_names, "The registered domain names.");
  m.def("domain_parameters", &parameter_table, py::arg("name"),
        "The parameter table of a domain: dicts of name, default, unit, meaning (docs/REFERENCE.md, 'Domains').");
}

}  // namespace apibrm::python
