#include "experiments/check_command.h"

#include <cmath>
#include <filesystem>
#include <array>
#include <functional>
#include <map>
#include <type_traits>
#include <fstream>
#include <numeric>
#include <iostream>
#include <random>
#include <sstream>

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "experiments/run_folder.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/bounds.h"
#include "theory_checks/mixing.h"

namespace apibrm::experiments {

namespace {

long parse_integer(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || v != std::floor(v) || !std::isfinite(v))
    throw ConfigError(flag + " " + text + ": must be an integer");
  return static_cast<long>(v);
}

double parse_number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) throw ConfigError(flag + " " + text + ": must be a finite number");
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

// A numeric CSV with a header row; `columns` selects by name (all columns when empty).
Matrix read_path_csv(const std::string& file, const std::vector<std::string>& columns) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file (needs a header row and one row per time step)");
  const std::vector<std::string> header = split(line, ',');
  std::vector<size_t> pick;
  if (columns.empty()) {
    for (size_t c = 0; c < header.size(); ++c) pick.push_back(c);
  } else {
    for (const std::string& name : columns) {
      size_t c = 0;
      while (c < header.size() && header[c] != name) ++c;
      if (c == header.size()) throw InputError(file + ": no column '" + name + "' in the header");
      pick.push_back(c);
    }
  }
  std::vector<std::vector<double>> rows;
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    std::vector<double> row;
    for (size_t c : pick) {
      if (c >= cells.size()) throw InputError(file + ":" + std::to_string(lineno) + ": has " + std::to_string(cells.size()) + " columns, the header " + std::to_string(header.size()));
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || end != cells[c].c_str() + cells[c].size() || !std::isfinite(v))
        throw InputError(file + ":" + std::to_string(lineno) + ": column '" + header[c] + "' = '" + cells[c] + "' is not a finite number");
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(file + ": no data rows");
  Matrix m(static_cast<Index>(rows.size()), static_cast<Index>(pick.size()));
  for (size_t t = 0; t < rows.size(); ++t)
    for (size_t c = 0; c < pick.size(); ++c) m(static_cast<Index>(t), static_cast<Index>(c)) = rows[t][c];
  return m;
}

// Flags of a check: `values` take one argument, `switches` none; other words go to `positional`
// (at most one). Unknown flags are ConfigErrors that list the known ones.
void parse_flags(const std::vector<std::string>& args, const std::string& command,
                 const std::map<std::string, std::function<void(const std::string&)>>& values,
                 const std::map<std::string, std::function<void()>>& switches, std::string* positional) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (auto v = values.find(a); v != values.end()) {
      if (i + 1 >= args.size()) throw ConfigError(a + ": missing value");
      v->second(args[++i]);
    } else if (auto w = switches.find(a); w != switches.end()) {
      w->second();
    } else if (!a.empty() && a[0] == '-') {
      std::string known;
      for (const auto& [k, f] : values) known += (known.empty() ? "" : ", ") + k;
      for (const auto& [k, f] : switches) known += ", " + k;
      throw ConfigError(a + ": unknown option of '" + command + "' (known: " + known + ")");
    } else if (positional && positional->empty()) {
      *positional = a;
    } else {
      throw ConfigError(a + ": unexpected argument of '" + command + "'");
    }
  }
}

std::string csv_number(double v) { return std::isnan(v) ? "" : fmt(v); }

int check_mixing(const std::vector<std::string>& args) {
  std::string input, out;
  std::vector<std::string> columns;
  bool overwrite = false;
  theory::MixingOptions o;
  auto integer = [](const char* flag, auto& target) { return [flag, &target](const std::string& v) { target = static_cast<std::remove_reference_t<decltype(target)>>(parse_integer(flag, v)); }; };
  parse_flags(args, "apibrm check mixing",
              {{"--input", [&](const std::string& v) { input = v; }},
               {"--columns", [&](const std::string& v) { columns = split(v, ','); }},
               {"--max-lag", integer("--max-lag", o.max_lag)},
               {"--memory", integer("--memory", o.memory)},
               {"--bins", integer("--bins", o.bins)},
               {"--bootstrap", integer("--bootstrap", o.bootstrap)},
               {"--seed", integer("--seed", o.seed)},
               {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, nullptr);
  if (input.empty()) throw ConfigError("--input: 'apibrm check mixing' needs a trajectory CSV");
  const Matrix path = read_path_csv(input, columns);
  const theory::MixingEstimate e = theory::estimate_mixing(path, o);
  std::ostringstream table;
  table << "lag,beta_hat,ci_low,ci_high\n";
  for (size_t l = 0; l < e.lags.size(); ++l)
    table << e.lags[l] << "," << fmt(e.beta(static_cast<Index>(l))) << "," << csv_number(e.ci_low(static_cast<Index>(l))) << ","
          << csv_number(e.ci_high(static_cast<Index>(l))) << "\n";
  const std::string estimator = e.finite ? "plugin" : "histogram";
  std::ostringstream fit;
  fit << "beta0,beta1,beta1_ci_low,beta1_ci_high,lags_used,noise_floor,estimator,bins,memory,n\n"
      << (e.fit.lags_used ? fmt(e.fit.beta0) : "") << "," << (e.fit.lags_used ? fmt(e.fit.beta1) : "") << ","
      << csv_number(e.beta1_low) << "," << csv_number(e.beta1_high) << "," << e.fit.lags_used << "," << fmt(e.noise_floor)
      << "," << estimator << "," << e.bins << "," << o.memory << "," << path.rows() << "\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check mixing";
  manifest["input"] = input;
  manifest["options"] = {{"max_lag", o.max_lag}, {"memory", o.memory}, {"bins", o.bins}, {"bootstrap", o.bootstrap},
                         {"level", o.level}, {"columns", columns}};
  manifest["seed"] = o.seed;
  manifest["results"] = {{"n", path.rows()}, {"variables", path.cols()}, {"estimator", estimator}, {"bins", e.bins},
                         {"noise_floor", e.noise_floor}, {"beta0", e.fit.beta0}, {"beta1", e.fit.beta1},
                         {"lags_used", e.fit.lags_used}};
  manifest["files"] = {"mixing.csv", "mixing_fit.csv"};
  const std::filesystem::path target = out.empty() ? RunFolder::first_free(std::filesystem::path("runs") / ("mixing-" + std::filesystem::path(input).stem().string()))
                                                   : std::filesystem::path(out);
  RunFolder folder(target, overwrite);
  folder.write("mixing.csv", table.str());
  folder.write("mixing_fit.csv", fit.str());
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  std::cout << "apibrm check mixing: " << input << ", " << path.rows() << " steps x " << path.cols() << " variables, "
            << (e.finite ? "plug-in estimator on the path's values" : "histogram estimator, " + std::to_string(e.bins) + " bins per variable")
            << ", memory " << o.memory << "\n  lag  beta_hat   " << std::to_string(static_cast<int>(o.level * 100)) << "% interval\n";
  for (size_t l = 0; l < e.lags.size(); ++l) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %3d  %.5f  [%.5f, %.5f]\n", e.lags[l], e.beta(static_cast<Index>(l)), e.ci_low(static_cast<Index>(l)),
                  e.ci_high(static_cast<Index>(l)));
    std::cout << buf;
  }
  std::cout << "  noise floor (blocks n/2 apart) " << fmt(e.noise_floor) << "\n";
  if (e.fit.lags_used > 0)
    std::cout << "  result: beta(a) <= " << fmt(e.fit.beta0) << " exp(-" << fmt(e.fit.beta1) << " a), rate interval [" << fmt(e.beta1_low)
              << ", " << fmt(e.beta1_high) << "], from " << e.fit.lags_used << " lags above twice the noise floor\n";
  else
    std::cout << "  result: no lag is above twice the noise floor: the rate is not identifiable from this path\n";
  std::cout << "  wrote " << target.string() << "/ (manifest.json, mixing.csv, mixing_fit.csv)\n";
  return 0;
}

int check_mixing_calibration(const std::vector<std::string>& args) {
  long max_n = 1000000;
  std::uint64_t seed = 1;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (i + 1 >= args.size()) throw ConfigError(a + ": missing value or unknown option (known: --max-n N, --seed N)");
    if (a == "--max-n") max_n = parse_integer(a, args[++i]);
    else if (a == "--seed") seed = static_cast<std::uint64_t>(parse_integer(a, args[++i]));
    else throw ConfigError(a + ": unknown option of 'apibrm check mixing-calibration' (known: --max-n, --seed)");
  }
  require(max_n >= 1000, "--max-n", static_cast<double>(max_n), ">= 1000");
  struct Process {
    std::string name;
    Matrix P;      // finite chains
    double phi;    // AR(1) when P is empty
  };
  Matrix a(2, 2), b(3, 3), c = Matrix::Zero(5, 5);
  a << 0.8, 0.2, 0.35, 0.65;
  b << 0.5, 0.4, 0.1, 0.1, 0.6, 0.3, 0.3, 0.2, 0.5;
  for (int i = 0; i < 5; ++i) {
    c(i, i) = 0.6;
    c(i, (i + 1) % 5) = 0.3;
    c(i, (i + 4) % 5) = 0.1;
  }
  const std::vector<Process> procs = {{"2-state chain", a, 0}, {"3-state chain", b, 0}, {"5-state lazy ring", c, 0},
                                      {"AR(1) phi = 0.5", Matrix(), 0.5}, {"AR(1) phi = 0.8", Matrix(), 0.8}};
  std::cout << "max over a = 1..10 of |beta_hat(a) - beta(a)| (plug-in on the chains, histogram on AR(1)), seed " << seed << "\n\n| n |";
  for (const auto& p : procs) std::cout << " " << p.name << " |";
  std::cout << "\n|---|";
  for (size_t k = 0; k < procs.size(); ++k) std::cout << "---|";
  std::cout << "\n";
  for (long n = 1000; n <= max_n; n *= 10) {
    std::cout << "| 10^" << static_cast<int>(std::round(std::log10(static_cast<double>(n)))) << " |";
    for (size_t k = 0; k < procs.size(); ++k) {
      const Process& p = procs[k];
      Rng rng(seed * 1000003ULL + k);
      Matrix path(n, 1);
      Vector exact(10);
      if (p.P.size() > 0) {
        exact = theory::exact_beta_finite_chain(p.P, 10);
        const Vector pi = theory::stationary_distribution(p.P);
        std::discrete_distribution<int> start(pi.data(), pi.data() + pi.size());
        std::vector<std::discrete_distribution<int>> rows;
        for (Index i = 0; i < p.P.rows(); ++i) {
          const Vector r = p.P.row(i).transpose();
          rows.emplace_back(r.data(), r.data() + r.size());
        }
        int x = start(rng);
        for (long t = 0; t < n; ++t) {
          path(t, 0) = x;
          x = rows[static_cast<size_t>(x)](rng);
        }
      } else {
        for (int l = 0; l < 10; ++l) exact(l) = theory::exact_beta_gaussian_ar1(p.phi, l + 1);
        std::normal_distribution<double> g(0.0, 1.0);
        double x = g(rng);
        for (long t = 0; t < n; ++t) {
          path(t, 0) = x;
          x = p.phi * x + std::sqrt(1 - p.phi * p.phi) * g(rng);
        }
      }
      theory::MixingOptions o;
      o.bootstrap = 0;
      const theory::MixingEstimate e = theory::estimate_mixing(path, o);
      char buf[32];
      std::snprintf(buf, sizeof buf, " %.4f |", (e.beta - exact).cwiseAbs().maxCoeff());
      std::cout << buf << std::flush;
    }
    std::cout << "\n";
  }
  return 0;
}

int check_bound(const std::vector<std::string>& args) {
  std::string config_path, out;
  std::vector<std::string> sets;
  long max_k = 10;
  bool overwrite = false;
  parse_flags(args, "apibrm check bound",
              {{"--set", [&](const std::string& v) { sets.push_back(v); }},
               {"--seed", [&](const std::string& v) { sets.push_back("experiment.seed=" + v); }},
               {"--max-k", [&](const std::string& v) { max_k = parse_integer("--max-k", v); }},
               {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, &config_path);
  require(max_k >= 1 && max_k <= 50, "--max-k", static_cast<double>(max_k), "in [1, 50]");
  Config config = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const auto& s : sets) config.set(s);
  config.set("api.iterations=" + std::to_string(max_k));
  if (config.string("experiment.method") != "offline") throw ConfigError("experiment.method: 'apibrm check bound' runs offline API-BRMe (\"offline\")");
  if (config.string("api.next_state_policy") != "greedy") throw ConfigError("api.next_state_policy: the bound check needs \"greedy\" next-state policies");
  Setup setup = make_setup(config);
  const std::optional<TabularMdp> mdp = setup.domain->tabular();
  if (!mdp) throw ConfigError("domain.name = \"" + setup.domain->name() + "\": the bound check needs a finite domain (exact quantities)");
  const ApiBrmOptions options = api_options(config, true);
  // The same data as `apibrm run` with this config and seed.
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(setup.domain->num_actions());
  const Dataset data = collect_episodes(*setup.domain, behaviour, static_cast<int>(config.integer("sampling.episodes")),
                                        static_cast<int>(config.integer("sampling.steps")), rng);
  const ApiBrmResult result = offline_api_brm(data, *setup.map, *setup.kernel, setup.domain->discount(), options);
  const Index ns = mdp->num_states();
  const int na = mdp->num_actions();
  // ν: the empirical state-action distribution of the data; ρ: uniform.
  Vector nu = Vector::Zero(ns * na);
  for (const Transition& t : data) nu(setup.domain->tabular_index(t.state) * na + t.action) += 1.0;
  nu /= nu.sum();
  const Vector rho = Vector::Constant(ns * na, 1.0 / static_cast<double>(ns * na));
  double r_max = mdp->rewards().cwiseAbs().maxCoeff();
  if (r_max == 0) r_max = 1;
  std::vector<Matrix> qs;
  std::vector<TabularPolicy> pis;
  Matrix previous = Matrix::Zero(ns, na);  // Q̂_0 ≡ 0: π_0 = greedy(0), all action 0 (DEVIATIONS A1)
  for (const PolicyIterationRecord& rec : result.iterations) {
    pis.push_back(TabularMdp::to_stochastic(TabularMdp::greedy(previous), na));
    previous = tabulate(*rec.q, *setup.domain, ns);
    qs.push_back(previous);
  }
  std::ostringstream csv, summary;
  csv << "K,loss,residual_l2_last,rhs_fms,r_fms,c_pi_fms,residual_part_fms,rhs_thesis,r_thesis,c_pi_thesis,residual_part_thesis,"
         "horizon_part,holds_fms,holds_thesis\n";
  summary << "apibrm check bound: Theorem 4.3 on " << setup.domain->name() << ", seed " << setup.seed << ", " << data.size()
          << " transitions; rho uniform, nu the data's state-action distribution, R_max " << fmt(r_max) << "\n"
          << "   K   loss        ||eps_K-1||_2,nu   bound (FMS 2010)   bound (thesis)   holds\n";
  nlohmann::json rows = nlohmann::json::array();
  bool all_fms = true, all_thesis = true;
  for (int K = 1; K <= static_cast<int>(qs.size()); ++K) {
    const theory::BoundCheck b = theory::check_api_bound(*mdp, std::vector<Matrix>(qs.begin(), qs.begin() + K),
                                                         std::vector<TabularPolicy>(pis.begin(), pis.begin() + K), rho, nu, r_max);
    const bool hf = b.loss <= b.fms.rhs, ht = b.loss <= b.thesis.rhs;
    all_fms = all_fms && hf;
    all_thesis = all_thesis && ht;
    const double lead = 2 * mdp->gamma() / std::pow(1 - mdp->gamma(), 2);
    csv << K << "," << fmt(b.loss) << "," << fmt(b.residual_l2.back()) << "," << fmt(b.fms.rhs) << "," << fmt(b.fms.r) << ","
        << fmt(b.fms.concentrability) << "," << fmt(b.fms.rhs - lead * b.fms.horizon_term) << "," << fmt(b.thesis.rhs) << ","
        << fmt(b.thesis.r) << "," << fmt(b.thesis.concentrability) << "," << fmt(b.thesis.rhs - lead * b.thesis.horizon_term) << ","
        << fmt(lead * b.fms.horizon_term) << "," << (hf ? 1 : 0) << "," << (ht ? 1 : 0) << "\n";
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %2d   %-10.5g  %-17.5g  %-17.5g  %-15.5g  %s\n", K, b.loss, b.residual_l2.back(), b.fms.rhs,
                  b.thesis.rhs, hf && ht ? "both" : hf ? "FMS only" : ht ? "thesis only" : "neither");
    summary << buf;
    rows.push_back({{"K", K}, {"loss", b.loss}, {"rhs_fms", b.fms.rhs}, {"rhs_thesis", b.thesis.rhs}});
  }
  summary << "  result: the bound " << (all_fms ? "holds" : "FAILS") << " (FMS 2010 form) and " << (all_thesis ? "holds" : "FAILS")
          << " (thesis form) for K = 1.." << qs.size() << "\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check bound";
  manifest["config"] = config.to_json();
  manifest["seed"] = setup.seed;
  manifest["results"] = {{"rows", rows}, {"holds_fms", all_fms}, {"holds_thesis", all_thesis}, {"r_max", r_max}};
  manifest["files"] = {"bound.csv"};
  const std::filesystem::path target = out.empty() ? RunFolder::first_free(std::filesystem::path("runs") / ("bound-seed" + std::to_string(setup.seed)))
                                                   : std::filesystem::path(out);
  RunFolder folder(target, overwrite);
  folder.write("bound.csv", csv.str());
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  std::cout << summary.str() << "  wrote " << target.string() << "/ (bound.csv, manifest.json)\n";
  return 0;
}

// Log-log least-squares slope of y on n, over the points with n ≥ n0.
double loglog_slope(const std::vector<double>& n, const std::vector<double>& y, double n0) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    if (n[i] < n0 || !(y[i] > 0)) continue;
    const double x = std::log(n[i]), v = std::log(y[i]);
    sx += x;
    sy += v;
    sxx += x * x;
    sxy += x * v;
    m += 1;
  }
  if (m < 2) return std::nan("");
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

int check_rate(const std::vector<std::string>& args) {
  std::string config_path, out, c_rule = "fixed";
  std::vector<std::string> sets;
  long n_min = 100, n_max = 6400, reps = 10, bootstrap = 1000;
  double alpha = std::nan(""), n0 = 0;
  bool overwrite = false;
  auto integer = [](const char* flag, long& target) { return [flag, &target](const std::string& v) { target = parse_integer(flag, v); }; };
  parse_flags(args, "apibrm check rate",
              {{"--set", [&](const std::string& v) { sets.push_back(v); }},
               {"--n-min", integer("--n-min", n_min)},
               {"--n-max", integer("--n-max", n_max)},
               {"--reps", integer("--reps", reps)},
               {"--bootstrap", integer("--bootstrap", bootstrap)},
               {"--n0", [&](const std::string& v) { n0 = static_cast<double>(parse_integer("--n0", v)); }},
               {"--c-rule", [&](const std::string& v) { c_rule = v; }},
               {"--alpha", [&](const std::string& v) { alpha = parse_number("--alpha", v); }},
               {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, &config_path);
  require(n_min >= 20, "--n-min", static_cast<double>(n_min), ">= 20");
  require(n_max >= 2 * n_min, "--n-max", static_cast<double>(n_max), ">= 2 x --n-min");
  require(reps >= 2, "--reps", static_cast<double>(reps), ">= 2");
  require(bootstrap >= 0, "--bootstrap", static_cast<double>(bootstrap), ">= 0");
  if (c_rule != "fixed" && c_rule != "lambda") throw ConfigError("--c-rule " + c_rule + ": must be fixed (svr.C) or lambda (Theorem 4.2's λ_n)");
  if (c_rule == "lambda") require(alpha > 0 && alpha < 1, "--alpha", alpha, "in (0, 1) (needed by --c-rule lambda)");
  Config base = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const auto& s : sets) base.set(s);
  Setup setup = make_setup(base);
  const std::optional<TabularMdp> mdp = setup.domain->tabular();
  if (!mdp) throw ConfigError("domain.name = \"" + setup.domain->name() + "\": 'apibrm check rate' needs a finite domain (exact residuals)");
  const Index ns = mdp->num_states();
  const int na = mdp->num_actions();
  const long steps = base.integer("sampling.steps");
  // π₀ = greedy(Q̂₀ ≡ 0) is the policy the first iteration evaluates (DEVIATIONS A1).
  const TabularPolicy pi0 = TabularMdp::to_stochastic(TabularMdp::greedy(Matrix::Zero(ns, na)), na);
  const Matrix q_pi0 = mdp->evaluate(pi0), q_star = mdp->policy_iteration().q;
  // ‖Q^{π₀}‖²_H of its minimum-norm interpolant on the state-action points: qᵀ K⁻¹ q.
  Matrix Kb(ns * na, ns * na);
  Vector qv(ns * na);
  for (Index s = 0; s < ns; ++s)
    for (int a = 0; a < na; ++a) {
      qv(s * na + a) = q_pi0(s, a);
      for (Index t = 0; t < ns; ++t)
        for (int b = 0; b < na; ++b)
          Kb(s * na + a, t * na + b) = (*setup.kernel)((*setup.map)(setup.domain->state_of_index(s), a), (*setup.map)(setup.domain->state_of_index(t), b));
    }
  const double h_norm2 = qv.dot(Kb.ldlt().solve(qv));
  std::ostringstream csv;
  csv << "n,rep,C,bellman_residual_l2,loss\n";
  std::vector<double> ns_list, br_mean, loss_mean;
  std::vector<std::vector<double>> br_reps, loss_reps;
  for (long n = n_min; n <= n_max; n *= 2) {
    double C = base.number("svr.C");
    if (c_rule == "lambda") {
      const double lambda = std::pow(1.0 / (static_cast<double>(n) * h_norm2), 1.0 / (1.0 + 2.0 * alpha));
      C = 1.0 / (2.0 * static_cast<double>(n) * lambda);
    }
    std::vector<double> brs, losses;
    for (long r = 0; r < reps; ++r) {
      Config c = base;
      c.set("svr.C=" + fmt(C));
      c.set("experiment.seed=" + std::to_string(1000 * n + r + 1));
      const ApiBrmOptions options = api_options(c, true);
      Rng rng(static_cast<std::uint64_t>(1000 * n + r + 1));
      const UniformPolicy behaviour(na);
      Dataset data = collect_episodes(*setup.domain, behaviour, static_cast<int>((n + steps - 1) / steps), static_cast<int>(steps), rng);
      data.resize(static_cast<size_t>(n));
      const ApiBrmResult res = offline_api_brm(data, *setup.map, *setup.kernel, setup.domain->discount(), options);
      Vector nu = Vector::Zero(ns * na);
      for (const Transition& t : data) nu(setup.domain->tabular_index(t.state) * na + t.action) += 1.0;
      Matrix nu_mat(ns, na);
      for (Index s = 0; s < ns; ++s)
        for (int a = 0; a < na; ++a) nu_mat(s, a) = nu(s * na + a) / static_cast<double>(n);
      const Matrix q1 = tabulate(*res.iterations.front().q, *setup.domain, ns);
      const double br = theory::bellman_residual(*mdp, q1, pi0, nu_mat).l2;
      const Matrix qK = mdp->evaluate(TabularMdp::greedy(tabulate(*res.q, *setup.domain, ns)));
      const double loss = (q_star - qK).cwiseAbs().mean();  // ρ uniform
      brs.push_back(br);
      losses.push_back(loss);
      csv << n << "," << r << "," << fmt(C) << "," << fmt(br) << "," << fmt(loss) << "\n";
    }
    ns_list.push_back(static_cast<double>(n));
    br_mean.push_back(std::accumulate(brs.begin(), brs.end(), 0.0) / static_cast<double>(reps));
    loss_mean.push_back(std::accumulate(losses.begin(), losses.end(), 0.0) / static_cast<double>(reps));
    br_reps.push_back(brs);
    loss_reps.push_back(losses);
  }
  // Slopes with a bootstrap over repetitions (resampled independently at every n).
  Rng brng(7);
  std::uniform_int_distribution<long> pick(0, reps - 1);
  auto fit = [&](const std::vector<std::vector<double>>& per_n, const std::vector<double>& mean) {
    const double slope = loglog_slope(ns_list, mean, n0);
    std::vector<double> boot;
    for (long b = 0; b < bootstrap; ++b) {
      std::vector<double> m(per_n.size());
      for (size_t i = 0; i < per_n.size(); ++i) {
        double s = 0;
        for (long r = 0; r < reps; ++r) s += per_n[i][static_cast<size_t>(pick(brng))];
        m[i] = s / static_cast<double>(reps);
      }
      const double sl = loglog_slope(ns_list, m, n0);
      if (std::isfinite(sl)) boot.push_back(sl);
    }
    std::sort(boot.begin(), boot.end());
    auto q = [&](double p) { return boot.empty() ? std::nan("") : boot[static_cast<size_t>(p * static_cast<double>(boot.size() - 1))]; };
    return std::array<double, 3>{slope, q(0.025), q(0.975)};
  };
  const auto br_fit = fit(br_reps, br_mean), loss_fit = fit(loss_reps, loss_mean);
  std::ostringstream fit_csv, summary;
  const double e42 = std::isnan(alpha) ? std::nan("") : -1.0 / (1.0 + 2.0 * alpha), e44 = std::isnan(alpha) ? std::nan("") : -1.0 / (2.0 * (1.0 + 2.0 * alpha));
  fit_csv << "quantity,slope,ci_low,ci_high,n0,theorem,bound_exponent\n"
          << "bellman_residual_l2," << fmt(br_fit[0]) << "," << fmt(br_fit[1]) << "," << fmt(br_fit[2]) << "," << fmt(n0) << ",4.2," << csv_number(e42) << "\n"
          << "loss," << csv_number(loss_fit[0]) << "," << csv_number(loss_fit[1]) << "," << csv_number(loss_fit[2]) << "," << fmt(n0) << ",4.4," << csv_number(e44) << "\n";
  summary << "apibrm check rate: " << setup.domain->name() << ", n = " << n_min << ".." << n_max << " (x2), " << reps
          << " repetitions, C " << (c_rule == "fixed" ? "fixed at " + fmt(base.number("svr.C")) : "from lambda_n, alpha " + fmt(alpha))
          << "; ||Q^pi0||_H^2 = " << fmt(h_norm2) << "\n       n   mean ||Q1 - T^pi0 Q1||_2,nu   mean loss\n";
  for (size_t i = 0; i < ns_list.size(); ++i) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "  %6.0f   %-26.5g  %.5g\n", ns_list[i], br_mean[i], loss_mean[i]);
    summary << buf;
  }
  summary << "  result: Bellman-residual slope " << fmt(br_fit[0]) << " [" << fmt(br_fit[1]) << ", " << fmt(br_fit[2]) << "]"
          << (std::isnan(e42) ? "" : " against -1/(1+2 alpha) = " + fmt(e42)) << "; loss slope " << csv_number(loss_fit[0]) << " ["
          << csv_number(loss_fit[1]) << ", " << csv_number(loss_fit[2]) << "]" << (std::isnan(e44) ? "" : " against -1/(2(1+2 alpha)) = " + fmt(e44)) << "\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check rate";
  manifest["config"] = base.to_json();
  manifest["options"] = {{"n_min", n_min}, {"n_max", n_max}, {"reps", reps}, {"bootstrap", bootstrap}, {"n0", n0}, {"c_rule", c_rule}};
  manifest["results"] = {{"bellman_residual_slope", br_fit[0]}, {"loss_slope", loss_fit[0]}, {"h_norm2", h_norm2}};
  manifest["files"] = {"rate.csv", "rate_fit.csv"};
  const std::filesystem::path target = out.empty() ? RunFolder::first_free(std::filesystem::path("runs") / "rate") : std::filesystem::path(out);
  RunFolder folder(target, overwrite);
  folder.write("rate.csv", csv.str());
  folder.write("rate_fit.csv", fit_csv.str());
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  std::cout << summary.str() << "  wrote " << target.string() << "/ (manifest.json, rate.csv, rate_fit.csv)\n";
  return 0;
}

}  // namespace

int check_command(const std::vector<std::string>& args) {
  if (args.empty()) throw ConfigError("check: missing NAME (known: mixing, mixing-calibration, bound, rate)");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "mixing") return check_mixing(rest);
  if (args[0] == "mixing-calibration") return check_mixing_calibration(rest);
  if (args[0] == "bound") return check_bound(rest);
  if (args[0] == "rate") return check_rate(rest);
  throw ConfigError("check " + args[0] + ": unknown check (known: mixing, mixing-calibration, bound, rate)");
}

}  // namespace apibrm::experiments
