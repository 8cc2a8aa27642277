#include "experiments/check_common.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "experiments/common.h"
#include "experiments/run_folder.h"
#include "theory_checks/mixing.h"

namespace apibrm::experiments {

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
  const std::string written = write_check_folder(out, "mixing-" + std::filesystem::path(input).stem().string(), overwrite,
                                                 {{"mixing.csv", table.str()}, {"mixing_fit.csv", fit.str()}}, manifest);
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
  std::cout << "  wrote " << written << "\n";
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

}  // namespace apibrm::experiments
