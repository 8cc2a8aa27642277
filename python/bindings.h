// The parts of the module `apibrm`, one file each (python/module.cc assembles them):
//   domains.cc        make_domain, Domain (reset, step, actions, is_terminal), the parameter tables;
//   learner.cc        fit_offline and the Q̂ it returns (values, greedy, support, save, load), run,
//                     collect_transitions;
//   solvers.cc        svr_fit (the batch dual, eq. 3.52) and IncrementalSvr (§3.12);
//   theory.cc         mixing, bellman_residual, capacity, capacity_grams, rate_fit;
//   theory_samples.cc concentrability and the samplers of μ_m and ν it is compared on.
#pragma once

#include <memory>

#include <pybind11/pybind11.h>

#include "core/mdp/domain.h"
#include "core/rl/policy.h"
#include "core/rl/q_function.h"
#include "config/config.h"
#include "config/setup.h"

namespace apibrm::python {

namespace py = pybind11;

// A Q̂ as Python holds it: the function and the config and set-up it refers to (the set-up owns
// the domain the state-action map points at), its seed and the point of its last evaluation.
struct QHat {
  std::shared_ptr<const Config> config;
  std::shared_ptr<const Setup> setup;
  std::shared_ptr<const QFunction> q;
  std::shared_ptr<const KernelQFunction> kernel_q;  // API-BRMε's expansion (nullptr for a baseline's Q)
  std::string algorithm = "api_brm";
  long seed = 0;
  long evaluation_point = 0;
  py::list iterations;  // fit_offline: one dict per policy iteration (the solver's Info)
  const Domain& domain() const { return *setup->domain; }
};

// A policy argument: None (greedy of `fallback`, when given), "uniform", "pi0" (greedy(Q ≡ 0), the
// policy the first evaluation of Algorithm 1 evaluates), a QHat (its greedy policy) or, on a
// finite domain, a states × actions array of probabilities.
std::shared_ptr<const Policy> policy_arg(const py::handle& policy, const Domain& domain, const QHat* fallback);

void bind_domains(py::module_& m);
void bind_learner(py::module_& m);
void bind_solvers(py::module_& m);
void bind_theory(py::module_& m);
void bind_theory_samples(py::module_& m);

}  // namespace apibrm::python
