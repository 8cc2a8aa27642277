#include "experiments/check_common.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Cholesky>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "experiments/run_folder.h"
#include "theory_checks/bellman_residual.h"

namespace apibrm::experiments {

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

}  // namespace apibrm::experiments
