// The theory checks on a user's own data (thesis Chapter 4; docs/REFERENCE.md, "The checks"):
//   mixing           β̂(a) of a sample path (Assumption 4.2, eq. 4.2), as `apibrm check mixing`;
//   beta_ar1, beta_chain  the exact β(a) of a Gaussian AR(1) and of a finite chain;
//   bellman_residual ‖Q − T^π Q‖ (eq. 3.23): exact on a finite domain, else the U-statistic through
//                    the generative model, as `apibrm check rate` measures it;
//   capacity         α̂ of a Gram matrix from its effective dimension or eigenvalue decay (Assumption 4.3, eq. 3.3);
//   capacity_grams   the base and Bellman Gram matrices of a data set (eq. 3.40);
//   rate_fit         the log-log slope of an error against n with its studentised interval (Thm 4.2, 4.4).
#include <map>

#include "config/setup.h"
#include "core/error.h"
#include "core/mdp/tabular_mdp.h"
#include "core/rl/tabulate.h"
#include <optional>

#include "python/bindings.h"
#include "python/convert.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/capacity.h"
#include "theory_checks/capacity_grams.h"
#include "theory_checks/capacity_tables.h"
#include "theory_checks/effective_dimension.h"
#include "theory_checks/mixing.h"
#include "theory_checks/mixing_tables.h"
#include "theory_checks/rate_tables.h"
#include "theory_checks/slopes.h"

namespace apibrm::python {

namespace {

py::dict mixing(const py::object& path, const theory::MixingOptions& o, const std::vector<long>& episodes, Threads threads) {
  const MatrixArg p(path, "path");
  theory::MixingEstimate e;
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    e = theory::estimate_mixing(p.view(), o, episodes);
  }
  // mixing.csv's columns as arrays, then mixing_fit.csv's fields (theory_checks/mixing_tables.h).
  py::dict d;
  for (const auto& c : theory::mixing_lags_table().columns()) {
    std::vector<double> column;
    for (size_t l = 0; l < e.lags.size(); ++l) {
      const Cell v = c.get({e, l});
      column.push_back(std::holds_alternative<long>(v) ? static_cast<double>(std::get<long>(v)) : std::get<double>(v));
    }
    d[py::str(c.name)] = py::array(py::cast(column));
  }
  d[py::str(theory::mixing_lags_table().columns().front().name)] = e.lags;
  const theory::MixingFitRow fit{e, o.memory, p.rows()};
  for (const auto& c : theory::mixing_fit_table().columns()) d[py::str(c.name)] = cell_object(c.get(fit));
  return d;
}

// π as a states × actions table on a finite domain.
TabularPolicy tabulate_policy(const Policy& pi, const Domain& d, Index ns) {
  TabularPolicy t(ns, pi.num_actions());
  for (Index s = 0; s < ns; ++s) t.row(s) = pi.distribution(d.state_of_index(s)).transpose();
  return t;
}

py::dict bellman_residual(const Domain& d, const py::object& q, const py::object& policy, const py::object& states,
                          const py::object& actions, int draws, std::uint64_t seed, double level) {
  const QHat* qhat = py::isinstance<QHat>(q) ? &q.cast<const QHat&>() : nullptr;
  const std::optional<TabularMdp> mdp = d.tabular();
  py::dict out;
  if (states.is_none()) {
    if (!mdp) throw InputError("bellman_residual: states and actions (a sample from nu) are needed on the continuous domain " + d.name());
    const Index ns = mdp->num_states();
    const Matrix table = qhat ? tabulate(*qhat->q, d, ns) : Matrix(MatrixArg(q, "q", d.num_actions()).view());
    if (table.rows() != ns) throw InputError("q: " + std::to_string(table.rows()) + " rows, the domain has " + std::to_string(ns) + " states");
    const auto pi = policy_arg(policy, d, qhat);
    const theory::ResidualNorms r = theory::bellman_residual(*mdp, table, tabulate_policy(*pi, d, ns));
    out["sup"] = r.sup;
    out["l1"] = r.l1;
    out["l2"] = r.l2;
    return out;
  }
  if (!qhat) throw InputError("q: a QHat (fit_offline, QHat.load) is needed with states and actions");
  const MatrixArg s(states, "states", d.state_dim());
  const std::vector<long> a = integer_arg(actions, "actions", s.rows());
  std::vector<std::pair<State, Action>> points;
  for (Index i = 0; i < s.rows(); ++i) {
    if (a[static_cast<size_t>(i)] < 0 || a[static_cast<size_t>(i)] >= d.num_actions()) throw InputError("actions: row " + std::to_string(i) + " is not an action");
    points.emplace_back(s.view().row(i).transpose(), static_cast<Action>(a[static_cast<size_t>(i)]));
  }
  const auto pi = policy_arg(policy, d, qhat);
  Rng rng(seed);
  theory::ResidualEstimate e;
  {
    const py::gil_scoped_release release;
    e = theory::estimate_bellman_residual(d, *qhat->q, *pi, points, draws, rng, level);
  }
  for (const auto& [k, v] : std::map<std::string, double>{{"l2_squared", e.l2_squared}, {"l2_squared_half", e.l2_squared_half}, {"l2", e.l2},
                                                          {"naive_l2_squared", e.naive_l2_squared}, {"sup", e.sup}, {"l1", e.l1}})
    out[k.c_str()] = v;
  out["points"] = e.points;
  out["draws"] = e.draws;
  return out;
}

py::dict capacity(const py::object& gram, const std::string& method, int replicates, std::uint64_t seed, double level, Index max_rank,
                  Threads threads) {
  const MatrixArg g(gram, "gram");
  if (g.rows() != g.cols()) throw InputError("gram: a square n x n Gram matrix is needed");
  if (method != "effective-dimension" && method != "window") throw ConfigError("method = " + method + ": must be effective-dimension or window");
  require(replicates >= 0 && replicates <= 10000, "replicates", replicates, "in [0, 10000]");
  require(max_rank >= 8, "max_rank", static_cast<double>(max_rank), ">= 8");
  const Matrix G = g.view();
  theory::CapacityEstimate w;
  theory::DimensionEstimate e;
  {
    const ThreadScope scope(threads);
    const py::gil_scoped_release release;
    if (method == "window")
      w = theory::estimate_capacity(G.rows(), [&G](const std::vector<Index>& idx) { return G(idx, idx).eval(); }, replicates, seed, level);
    else
      e = theory::estimate_effective_dimension(theory::pivoted_cholesky(DenseKernelMatrix(G), max_rank, theory::effective_dimension_tolerance(G.rows())),
                                               seed, level);
  }
  // capacity_fit.csv's columns (theory_checks/capacity_tables.h; after kernel and size), the spectrum.
  const std::string kernel;
  const auto& columns = theory::capacity_fit_table().columns();
  const bool window = method == "window";
  py::dict d = dict_of<theory::CapacityFitRow>({columns.begin() + 2, columns.end()}, {kernel, G.rows(), window ? &w : nullptr, window ? nullptr : &e});
  d["spectrum"] = window ? w.spectrum : e.fit.spectrum;
  return d;
}

py::dict rate_fit(const py::object& n, const py::object& err, double n0, long bootstrap, std::uint64_t seed, const std::string& interval) {
  const Vector ns = vector_arg(n, "n"), es = vector_arg(err, "err", ns.size());
  if (interval != "studentised" && interval != "percentile") throw ConfigError("interval = " + interval + ": must be studentised or percentile");
  require(bootstrap >= 0 && bootstrap <= 100000, "bootstrap", static_cast<double>(bootstrap), "in [0, 100000]");
  if (ns.size() == 0) throw InputError("rate_fit: no rows (n and err are empty)");
  std::map<double, std::vector<double>> groups;  // the repetitions at each n, in ascending n
  for (Index i = 0; i < ns.size(); ++i) {
    if (!(ns(i) > 0) || !std::isfinite(es(i))) throw InputError("rate_fit: row " + std::to_string(i) + " needs n > 0 and a finite error");
    groups[ns(i)].push_back(es(i));
  }
  std::vector<double> sizes;
  std::vector<std::vector<double>> per_n;
  for (auto& [size, values] : groups) {
    sizes.push_back(size);
    per_n.push_back(std::move(values));
  }
  Rng rng(seed);
  const auto s = theory::bootstrap_slope(sizes, per_n, n0, bootstrap, rng,
                                         interval == "studentised" ? theory::SlopeInterval::studentised : theory::SlopeInterval::percentile);
  // rate_fit.csv's slope and interval (theory_checks/rate_tables.h), and the sizes fitted.
  const theory::RateFitColumns& c = theory::rate_fit_columns();
  theory::RateAnalysis a;
  a.fit = s;
  const theory::RateFitRow row{&a, "", n0, std::nan(""), std::nan(""), std::nan("")};
  py::dict d = dict_of<theory::RateFitRow>({c.slope, c.ci_low, c.ci_high}, row);
  d["sizes"] = sizes;
  return d;
}

void bind_mixing(py::module_& m) {
  const theory::MixingOptions k{};
  m.def(
      "mixing",
      [](const py::object& path, int max_lag, int memory, int bins, int bootstrap, std::uint64_t seed, double level,
         const std::string& interval, Threads threads, const std::optional<std::vector<long>>& episodes,
         const std::optional<std::string>& test_rate, const std::string& real_estimator, double order) {
        theory::MixingOptions o;
        o.max_lag = max_lag;
        o.memory = memory;
        o.bins = bins;
        o.bootstrap = bootstrap;
        o.seed = seed;
        o.level = level;
        o.interval = theory::parse_mixing_interval(interval);
        o.real = theory::parse_real_estimator(real_estimator);
        o.order = order;
        if (test_rate) o.test_rate = theory::parse_mixing_rate_null(*test_rate);
        if (test_rate && bootstrap == 0) throw ConfigError("test_rate: needs the bootstrap's replicates (bootstrap > 0)");
        return mixing(path, o, episodes.value_or(std::vector<long>{}), threads);
      },
      py::arg("path"), py::arg("max_lag") = k.max_lag, py::arg("memory") = k.memory, py::arg("bins") = k.bins,
      py::arg("bootstrap") = k.bootstrap, py::arg("seed") = k.seed, py::arg("level") = k.level,
      py::arg("interval") = theory::to_string(k.interval), py::arg("threads") = py::none(), py::arg("episodes") = py::none(), py::arg("test_rate") = py::none(),
      py::arg("real_estimator") = theory::to_string(k.real), py::arg("order") = k.order,
      "beta-mixing coefficients of a stationary path (Assumption 4.2, eq. 4.2), as 'apibrm check mixing': path is T (1-D) or "
      "T x D, one row per step (float64 in Fortran order, or 1-D, is read in place); episodes: one label per row (e.g. "
      "transitions.csv's episode column), pairs then taken within an episode only; test_rate: \"B0,B,KAPPA\", the test of "
      "H0 beta(a) <= B0 exp(-B a^KAPPA) at every lag; real_estimator: extrapolated (2 bins and bins, extrapolated to zero width "
      "with order) or histogram, for real-valued columns. Returns mixing.csv's columns (lag, beta_hat, "
      "ci_low, ci_high) as arrays and mixing_fit.csv's values (beta0, beta1 of beta(a) <= beta0 exp(-beta1 a), its interval, "
      "lags_used, noise_floor, estimator, bins, n, interval, segments, stationarity_p, stationarity_pieces, rate_test_p, rate_test_lag, rate_test_upper).");
  m.def("beta_ar1", [](double phi, int max_lag) {
        require(std::abs(phi) < 1, "phi", phi, "in (-1, 1)");
        Vector b(max_lag);
        for (int a = 1; a <= max_lag; ++a) b(a - 1) = theory::exact_beta_gaussian_ar1(phi, a);
        return b;
      }, py::arg("phi"), py::arg("max_lag") = 10,
      "The exact beta(1..max_lag) of the stationary Gaussian AR(1) X_t = phi X_{t-1} + sqrt(1 - phi^2) e_t.");
  m.def("beta_chain", [](const py::object& P, int max_lag) {
        const Matrix p = MatrixArg(P, "P").view();
        if (p.rows() != p.cols()) throw InputError("P: a square transition matrix is needed");
        for (Index i = 0; i < p.rows(); ++i)
          if ((p.row(i).array() < 0).any() || !p.row(i).allFinite() || std::abs(p.row(i).sum() - 1) > 1e-9)
            throw InputError("P: row " + std::to_string(i) + " is not a probability distribution (entries >= 0 summing to 1)");
        require(max_lag >= 1, "max_lag", max_lag, ">= 1");
        return theory::exact_beta_finite_chain(p, max_lag);
      },
        py::arg("P"), py::arg("max_lag") = 10, "The exact beta(1..max_lag) of the stationary chain with transition matrix P.");
}

}  // namespace

std::shared_ptr<const Policy> policy_arg(const py::handle& policy, const Domain& d, const QHat* fallback) {
  const int na = d.num_actions();
  if (policy.is_none()) {
    if (!fallback) throw InputError("policy: none given and no Q-hat to take the greedy policy of");
    return std::make_shared<GreedyPolicy>(fallback->q, na);
  }
  if (py::isinstance<QHat>(policy)) return std::make_shared<GreedyPolicy>(policy.cast<const QHat&>().q, na);
  if (py::isinstance<py::str>(policy)) {
    const std::string name = policy.cast<std::string>();
    if (name == "uniform") return std::make_shared<UniformPolicy>(na);
    if (name == "pi0") return std::make_shared<GreedyPolicy>(std::make_shared<ZeroQFunction>(na), na);
    throw ConfigError("policy = " + name + ": must be uniform, pi0, a QHat or a states x actions array");
  }
  const std::optional<TabularMdp> mdp = d.tabular();
  if (!mdp) throw InputError("policy: an array is a policy only on a finite domain");
  const MatrixArg t(policy, "policy", na);
  if (t.rows() != mdp->num_states()) throw InputError("policy: " + std::to_string(t.rows()) + " rows, the domain has " + std::to_string(mdp->num_states()) + " states");
  return std::make_shared<TablePolicy>(d, TabularPolicy(t.view()));
}

void bind_theory(py::module_& m) {
  bind_mixing(m);
  m.def("bellman_residual", &bellman_residual, py::arg("domain"), py::arg("q"), py::arg("policy") = py::none(), py::arg("states") = py::none(),
        py::arg("actions") = py::none(), py::arg("draws") = 4, py::arg("seed") = 1, py::arg("level") = 0.95,
        "The Bellman residual BR = Q - T^pi Q (eq. 3.23). Without states: exact on a finite domain (q a QHat or a states x "
        "actions table), {sup, l1, l2} with nu uniform. With states and actions (a sample from nu): through the generative "
        "model with `draws` next states per point, the unbiased U-statistic of ||BR||^2_2,nu and its half-width (l2_squared, "
        "l2_squared_half, l2, naive_l2_squared, sup, l1), drawn from apibrm.Rng(seed). policy: None (greedy of q), 'uniform', "
        "'pi0', a QHat or a table.");
  m.def("capacity", &capacity, py::arg("gram"), py::arg("method") = "effective-dimension", py::arg("replicates") = 50, py::arg("seed") = 1,
        py::arg("level") = 0.95, py::arg("max_rank") = 2000, py::arg("threads") = py::none(),
        "The capacity exponent alpha (Assumption 4.3, eq. 3.3) of gram as 'apibrm check capacity' computes it: method "
        "'effective-dimension' (the slope of N(lambda) = tr K(K + n lambda)^-1 over lambda in [log n/n, 10 log n/n] from a pivoted "
        "Cholesky factor of at most max_rank pivots, its block-jackknife 95% interval and the verdict) or 'window' (the eigenvalue-decay "
        "fit lambda_i ~ i^-b, alpha = 1/b, with its half-sample spread over `replicates`).");
  m.def("capacity_grams", [](const py::object& transitions, const py::object& config) {
        const Config c = config_arg(config);
        const Setup setup = make_setup(c);
        const theory::CapacityGrams g = theory::capacity_grams(setup, dataset_arg(transitions, *setup.domain));
        return py::make_tuple(g.base, g.bellman);
      }, py::arg("transitions"), py::arg("config") = py::none(),
      "(base, bellman): the base-kernel Gram K(z_t, z_u) of the data's state-action points and the Bellman-kernel Gram (eq. 3.40) of "
      "its per-transition samples under pi0, as 'apibrm check capacity' builds them.");
  m.def("rate_fit", &rate_fit, py::arg("n"), py::arg("err"), py::arg("n0") = 0.0, py::arg("bootstrap") = 1000, py::arg("seed") = 7,
        py::arg("interval") = "studentised",
        "The log-log slope of err against n (Theorems 4.2, 4.4) over the rows with n >= n0, the repetitions at each n "
        "resampled `bootstrap` times: {slope, ci_low, ci_high, sizes}. seed 7 is 'apibrm check rate''s residual fit.");
}

}  // namespace apibrm::python
