#include "experiments/check_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "experiments/run_folder.h"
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

std::string csv_number(double v) { return std::isnan(v) ? "" : fmt(v); }

int check_mixing(const std::vector<std::string>& args) {
  std::string input, out;
  std::vector<std::string> columns;
  bool overwrite = false;
  theory::MixingOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw ConfigError(a + ": missing value");
      return args[++i];
    };
    if (a == "--input") input = value();
    else if (a == "--columns") columns = split(value(), ',');
    else if (a == "--max-lag") o.max_lag = static_cast<int>(parse_integer(a, value()));
    else if (a == "--memory") o.memory = static_cast<int>(parse_integer(a, value()));
    else if (a == "--bins") o.bins = static_cast<int>(parse_integer(a, value()));
    else if (a == "--bootstrap") o.bootstrap = static_cast<int>(parse_integer(a, value()));
    else if (a == "--seed") o.seed = static_cast<std::uint64_t>(parse_integer(a, value()));
    else if (a == "--out") out = value();
    else if (a == "--overwrite") overwrite = true;
    else throw ConfigError(a + ": unknown option of 'apibrm check mixing' (known: --input, --columns, --max-lag, --memory, --bins, --bootstrap, --seed, --out, --overwrite)");
  }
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
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw ConfigError(a + ": missing value");
      return args[++i];
    };
    if (a == "--set") sets.push_back(value());
    else if (a == "--seed") sets.push_back("experiment.seed=" + value());
    else if (a == "--max-k") max_k = parse_integer(a, value());
    else if (a == "--out") out = value();
    else if (a == "--overwrite") overwrite = true;
    else if (!a.empty() && a[0] == '-') throw ConfigError(a + ": unknown option of 'apibrm check bound' (known: --set, --seed, --max-k, --out, --overwrite)");
    else if (config_path.empty()) config_path = a;
    else throw ConfigError(a + ": only one config file is accepted");
  }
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

}  // namespace

int check_command(const std::vector<std::string>& args) {
  if (args.empty()) throw ConfigError("check: missing NAME (known: mixing, mixing-calibration, bound)");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "mixing") return check_mixing(rest);
  if (args[0] == "mixing-calibration") return check_mixing_calibration(rest);
  if (args[0] == "bound") return check_bound(rest);
  throw ConfigError("check " + args[0] + ": unknown check (known: mixing, mixing-calibration, bound)");
}

}  // namespace apibrm::experiments
