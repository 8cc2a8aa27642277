// Concentrability on a user's samples (Definition 4.2, eq. 4.14): ĉ(m) = ‖dμ_m/dν‖_{2,ν} by
// histogram density ratios, as `apibrm check concentrability` computes it, and the two samplers
// that check draws μ_m = ρ(P^π)^m and ν with. A sample is a dict {features (n × d: φ(s)),
// actions (n), mass (the sub-probability's total, 1 unless trajectories ended)}.
#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "python/bindings.h"
#include "python/convert.h"
#include "theory_checks/concentrability_histogram.h"
#include "theory_checks/concentrability_table.h"

namespace apibrm::python {

namespace {

theory::StateActionSample sample_arg(const py::handle& obj, const std::string& name) {
  if (!py::isinstance<py::dict>(obj)) throw InputError(name + ": a dict {features, actions, mass} is needed");
  const py::dict d = obj.cast<py::dict>();
  if (!d.contains("features") || !d.contains("actions")) throw InputError(name + ": needs 'features' and 'actions'");
  theory::StateActionSample s;
  const MatrixArg f(d["features"], name + ".features", -1, true);
  s.features = f.view();
  if (!s.features.allFinite()) throw InputError(name + ".features: a NaN or infinite value");
  for (long a : integer_arg(d["actions"], name + ".actions", f.rows())) {
    if (a < 0) throw InputError(name + ".actions: a negative action");
    s.actions.push_back(static_cast<Action>(a));
  }
  s.mass = d.contains("mass") ? d["mass"].cast<double>() : 1.0;
  if (!(s.mass >= 0 && s.mass <= 1)) throw InputError(name + ".mass: must be in [0, 1]");
  return s;
}

py::dict sample_dict(const theory::StateActionSample& s) {
  py::dict d;
  d["features"] = s.features;
  d["actions"] = s.actions;
  d["mass"] = s.mass;
  return d;
}

struct ConcentrabilityArgs {
  std::vector<int> bins;
  int bootstrap;
  long nu_block;
  std::uint64_t seed;
  Threads threads;
};

// The rows of concentrability.csv for μ_0..μ_M against ν; the interval of (m, b) from the seed
// seed·1000003 + m·|bins| + b, as the command line draws it.
py::dict concentrability(const py::object& mu, const py::object& nu_obj, const ConcentrabilityArgs& a) {
  std::vector<theory::StateActionSample> mus;
  if (py::isinstance<py::dict>(mu)) mus.push_back(sample_arg(mu, "mu"));
  else for (const py::handle& x : mu) mus.push_back(sample_arg(x, "mu[" + std::to_string(mus.size()) + "]"));
  const theory::StateActionSample nu = sample_arg(nu_obj, "nu");
  if (nu.features.rows() == 0) throw InputError("nu: the sample is empty");
  if (a.bins.empty()) throw ConfigError("bins: give at least one number of bins per coordinate");
  for (int b : a.bins) require(b >= 1 && b <= 1000, "bins", b, "in [1, 1000]");
  require(a.bootstrap >= 0 && a.bootstrap <= 10000, "bootstrap", a.bootstrap, "in [0, 10000]");
  require(a.nu_block >= 1, "nu_block", static_cast<double>(a.nu_block), ">= 1");
  for (const auto& s : mus)
    if (s.features.cols() != nu.features.cols() && s.features.rows() > 0) throw InputError("mu: its features have another dimension than nu's");
  const long nb = static_cast<long>(a.bins.size());
  std::vector<theory::HistogramConcentrability> h(mus.size() * a.bins.size());
  std::vector<std::array<double, 2>> ci(h.size());
  {
    const ThreadScope scope(a.threads);
    const py::gil_scoped_release release;
    std::vector<theory::CellHistogram> cells;
    for (int b : a.bins) cells.emplace_back(nu, b);
    parallel_for(static_cast<long>(h.size()), [&](long i) {
      const auto& m = mus[static_cast<size_t>(i / nb)];
      const auto& c = cells[static_cast<size_t>(i % nb)];
      h[static_cast<size_t>(i)] = theory::histogram_concentrability(m, c);
      ci[static_cast<size_t>(i)] = theory::histogram_concentrability_interval(m, nu, c, a.nu_block, a.bootstrap, a.seed * 1000003ULL + static_cast<std::uint64_t>(i));
    });
  }
  // concentrability.csv's columns (theory_checks/concentrability_table.h), one array each.
  py::dict d;
  for (const auto& c : theory::concentrability_table().columns()) {
    py::list column;
    for (size_t i = 0; i < h.size(); ++i) {
      const theory::ConcentrabilityRow row{static_cast<long>(i) / nb, a.bins[i % a.bins.size()], h[i], ci[i], mus[i / a.bins.size()].mass};
      column.append(cell_object(c.get(row)));
    }
    d[py::str(c.name)] = py::array(column);
  }
  return d;
}

}  // namespace

void bind_theory_samples(py::module_& m) {
  m.def(
      "concentrability",
      [](const py::object& mu, const py::object& nu, const std::vector<int>& bins, int bootstrap, long nu_block, std::uint64_t seed, Threads threads) {
        return concentrability(mu, nu, {bins, bootstrap, nu_block, seed, threads});
      },
      py::arg("mu"), py::arg("nu"), py::arg("bins") = std::vector<int>{1, 2, 4, 8, 16}, py::arg("bootstrap") = 200, py::arg("nu_block") = 1,
      py::arg("seed") = 1, py::arg("threads") = py::none(),
      "c_hat = ||d mu/d nu||_2,nu by histogram ratios on cells of `bins` equal intervals per feature coordinate (Definition 4.2, "
      "eq. 4.14; a lower bound), for one sample mu or a list mu_0..mu_M, with the basic bootstrap interval (nu resampled in "
      "blocks of nu_block consecutive points: its episodes). Returns concentrability.csv's columns as arrays (docs/REFERENCE.md, "
      "\"Output files\").");
  m.def(
      "propagate_distribution",
      [](const Domain& d, const py::object& policy, int m_max, long trajectories, std::uint64_t seed) {
        require(m_max >= 0 && m_max <= 1000, "m_max", m_max, "in [0, 1000]");
        require(trajectories >= 1 && trajectories <= limits::kMaxSamples, "trajectories", static_cast<double>(trajectories), "in [1, 1e8]");
        const auto pi = policy_arg(policy, d, nullptr);
        Rng rng(seed);
        py::list out;
        for (const auto& s : theory::propagate_distribution(d, *pi, m_max, trajectories, rng)) out.append(sample_dict(s));
        return out;
      },
      py::arg("domain"), py::arg("policy") = "uniform", py::arg("m_max") = 10, py::arg("trajectories") = 20000, py::arg("seed") = 1,
      "mu_0..mu_{m_max}: the (phi(s_m), a_m) of `trajectories` runs of pi from the initial states (a_0 ~ pi), with the mass of "
      "those still running. 'apibrm check concentrability' draws them from the seed experiment.seed * 7919 + 31.");
  m.def(
      "uniform_transition_sample",
      [](const Domain& d, long n, int steps, std::uint64_t seed) {
        require(n >= 1 && n <= limits::kMaxSamples, "n", static_cast<double>(n), "in [1, 1e8]");
        require(steps >= 1, "steps", steps, ">= 1");
        Rng rng(seed);
        return sample_dict(theory::uniform_transition_sample(d, n, steps, rng));
      },
      py::arg("domain"), py::arg("n"), py::arg("steps") = 20, py::arg("seed") = 1,
      "nu: n transitions of the uniform behaviour in episodes of `steps`, as (phi(s), a). 'apibrm check concentrability' draws "
      "it from the seed experiment.seed * 7919 + 29.");
}

}  // namespace apibrm::python
