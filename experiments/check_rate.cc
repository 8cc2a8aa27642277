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

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "experiments/run_folder.h"
#include "core/rl/evaluation.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/grid_value_iteration.h"

namespace apibrm::experiments {

namespace {

// One repetition's measurements at one n.
struct RateMeasure {
  double residual = 0.0;       // ‖Q̂₁ − T^{π₀}Q̂₁‖_{2,ν}: exact (finite) or the unbiased estimate (continuous)
  double residual_half = 0.0;  // continuous: the 95 % half-width of the squared-norm estimate; 0 when exact
  double loss = std::nan("");  // ‖Q* − Q^{π_K}‖_{1,ρ}, ρ uniform (finite domains only)
  double q_norm2 = 0.0;        // ‖Q̂₁ − b‖²_H
  Index support = 0;           // |S ∪ E| of the first policy evaluation
};

// "lo:hi,lo:hi,...": the reference grid's box over the raw state variables.
theory::GridSpec parse_grid_box(const std::string& text, const Domain& domain) {
  if (text.empty()) throw ConfigError("--reference-box: --reference-nodes needs the box, lo:hi for each of " + std::to_string(domain.state_dim()) + " state variables");
  const std::vector<std::string> parts = split(text, ',');
  if (static_cast<int>(parts.size()) != domain.state_dim())
    throw ConfigError("--reference-box " + text + ": needs lo:hi for each of the " + std::to_string(domain.state_dim()) + " state variables of " + domain.name());
  theory::GridSpec g{Vector(domain.state_dim()), Vector(domain.state_dim()), std::vector<int>(parts.size(), 2)};
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::vector<std::string> ends = split(parts[i], ':');
    if (ends.size() != 2) throw ConfigError("--reference-box " + text + ": '" + parts[i] + "' is not lo:hi");
    g.lo(static_cast<Index>(i)) = parse_number("--reference-box", ends[0]);
    g.hi(static_cast<Index>(i)) = parse_number("--reference-box", ends[1]);
    if (!(g.hi(static_cast<Index>(i)) > g.lo(static_cast<Index>(i)))) throw ConfigError("--reference-box " + text + ": '" + parts[i] + "' needs lo < hi");
  }
  return g;
}

// Percentile bootstrap of the log-log slope of the per-n means: repetitions resampled
// independently at every n. {slope, low, high}.
std::array<double, 3> bootstrap_slope(const std::vector<double>& ns, const std::vector<std::vector<double>>& per_n, double n0,
                                      long bootstrap, Rng& rng) {
  std::vector<double> mean;
  for (const auto& v : per_n) mean.push_back(std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()));
  const double slope = loglog_slope(ns, mean, n0);
  std::vector<double> boot;
  for (long b = 0; b < bootstrap; ++b) {
    std::vector<double> m(per_n.size());
    for (size_t i = 0; i < per_n.size(); ++i) {
      std::uniform_int_distribution<size_t> pick(0, per_n[i].size() - 1);
      double sum = 0;
      for (size_t r = 0; r < per_n[i].size(); ++r) sum += per_n[i][pick(rng)];
      m[i] = sum / static_cast<double>(per_n[i].size());
    }
    const double sl = loglog_slope(ns, m, n0);
    if (std::isfinite(sl)) boot.push_back(sl);
  }
  std::sort(boot.begin(), boot.end());
  auto q = [&](double p) { return boot.empty() ? std::nan("") : boot[static_cast<size_t>(p * static_cast<double>(boot.size() - 1))]; };
  return {slope, q(0.025), q(0.975)};
}

}  // namespace

int check_rate(const std::vector<std::string>& args) {
  std::string config_path, out, c_rule = "fixed";
  std::vector<std::string> sets;
  long n_min = 100, n_max = 6400, reps = 10, bootstrap = 1000, points = 2000, draws = 4;
  long reference_nodes = 0, reference_draws = 10, loss_states = 100, loss_rollouts = 10;
  std::string reference_box;
  double alpha = std::nan(""), n0 = 0, h_norm2_flag = std::nan("");
  bool overwrite = false;
  auto integer = [](const char* flag, long& target) { return [flag, &target](const std::string& v) { target = parse_integer(flag, v); }; };
  parse_flags(args, "apibrm check rate",
              {{"--set", [&](const std::string& v) { sets.push_back(v); }},
               {"--n-min", integer("--n-min", n_min)},
               {"--n-max", integer("--n-max", n_max)},
               {"--reps", integer("--reps", reps)},
               {"--bootstrap", integer("--bootstrap", bootstrap)},
               {"--points", integer("--points", points)},
               {"--draws", integer("--draws", draws)},
               {"--n0", [&](const std::string& v) { n0 = static_cast<double>(parse_integer("--n0", v)); }},
               {"--c-rule", [&](const std::string& v) { c_rule = v; }},
               {"--alpha", [&](const std::string& v) { alpha = parse_number("--alpha", v); }},
               {"--h-norm2", [&](const std::string& v) { h_norm2_flag = parse_number("--h-norm2", v); }},
               {"--reference-box", [&](const std::string& v) { reference_box = v; }},
               {"--reference-nodes", integer("--reference-nodes", reference_nodes)},
               {"--reference-draws", integer("--reference-draws", reference_draws)},
               {"--loss-states", integer("--loss-states", loss_states)},
               {"--loss-rollouts", integer("--loss-rollouts", loss_rollouts)},
               {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, &config_path);
  require(n_min >= 20, "--n-min", static_cast<double>(n_min), ">= 20");
  require(n_max >= 2 * n_min, "--n-max", static_cast<double>(n_max), ">= 2 x --n-min");
  require(reps >= 2, "--reps", static_cast<double>(reps), ">= 2");
  require(bootstrap >= 0, "--bootstrap", static_cast<double>(bootstrap), ">= 0");
  require(points >= 10, "--points", static_cast<double>(points), ">= 10");
  require(draws >= 2, "--draws", static_cast<double>(draws), ">= 2 (the unbiased residual needs two independent next states)");
  if (!std::isnan(h_norm2_flag)) require(h_norm2_flag > 0, "--h-norm2", h_norm2_flag, "> 0");
  if (reference_nodes != 0) require(reference_nodes >= 5 && reference_nodes <= 2001, "--reference-nodes", static_cast<double>(reference_nodes), "in [5, 2001] (0: no reference)");
  require(reference_draws >= 1, "--reference-draws", static_cast<double>(reference_draws), ">= 1");
  require(loss_states >= 1, "--loss-states", static_cast<double>(loss_states), ">= 1");
  require(loss_rollouts >= 1, "--loss-rollouts", static_cast<double>(loss_rollouts), ">= 1");
  if (c_rule != "fixed" && c_rule != "lambda") throw ConfigError("--c-rule " + c_rule + ": must be fixed (svr.C) or lambda (Theorem 4.2's λ_n)");
  if (c_rule == "lambda") require(alpha > 0 && alpha < 1, "--alpha", alpha, "in (0, 1) (needed by --c-rule lambda)");
  Config base = config_path.empty() ? Config::defaults() : Config::from_file(config_path);
  for (const auto& s : sets) base.set(s);
  Setup setup = make_setup(base);
  const std::optional<TabularMdp> mdp = setup.domain->tabular();
  const bool finite = mdp.has_value();
  const bool reference = !finite && reference_nodes > 0;
  if (finite && reference_nodes > 0) throw ConfigError("--reference-nodes: a finite domain has its exact Q*; the reference grid is for continuous domains");
  // Continuous domains without a reference Q*: only Q̂₁ (the evaluation of π₀) is measured, so one
  // iteration suffices.
  if (!finite && !reference) base.set("api.iterations=1");
  const int na = setup.domain->num_actions();
  const int steps = static_cast<int>(base.integer("sampling.steps"));
  // π₀ = greedy(Q̂₀ ≡ 0) is the policy the first iteration evaluates (DEVIATIONS A1).
  const GreedyPolicy pi0_policy(std::make_shared<ZeroQFunction>(na), na);
  const UniformPolicy behaviour(na);
  double h_norm2 = h_norm2_flag;
  TabularPolicy pi0;
  Matrix q_star;
  Index ns = 0;
  std::vector<std::pair<State, Action>> nu_points;  // continuous: a held-out sample from ν
  std::shared_ptr<const theory::GridQFunction> q_star_grid;  // continuous with a reference: Q* on a grid
  std::vector<State> rho_states;                              // and the states of ρ
  double reference_error = 0;                                  // mean |Q*_grid − Q*_coarse| over ρ
  if (finite) {
    ns = mdp->num_states();
    pi0 = TabularMdp::to_stochastic(TabularMdp::greedy(Matrix::Zero(ns, na)), na);
    const Matrix q_pi0 = mdp->evaluate(pi0);
    q_star = mdp->policy_iteration().q;
    // ‖Q^{π₀}‖²_H of its minimum-norm interpolant on the state-action points.
    if (std::isnan(h_norm2)) h_norm2 = interpolant_norm2(setup, q_pi0);
  } else {
    if (c_rule == "lambda" && std::isnan(h_norm2))
      throw ConfigError("--h-norm2: --c-rule lambda on the continuous domain \"" + setup.domain->name() +
                        "\" needs ||Q^pi0||_H^2 (Q^pi0 is not known exactly; the fixed-C sweep's rate.csv reports q_norm2)");
    if (reference) {
      // Q* on the grid (and on a coarser one for its error), ρ = initial states × all actions.
      theory::GridSpec grid = parse_grid_box(reference_box, *setup.domain);
      theory::GridSpec coarse = grid;
      for (size_t i = 0; i < grid.nodes.size(); ++i) {
        grid.nodes[i] = static_cast<int>(reference_nodes);
        coarse.nodes[i] = static_cast<int>(reference_nodes / 2 + 1);
      }
      Rng grid_rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 41);
      q_star_grid = theory::grid_value_iteration(*setup.domain, grid, static_cast<int>(reference_draws), grid_rng).q;
      const auto q_coarse = theory::grid_value_iteration(*setup.domain, coarse, static_cast<int>(reference_draws), grid_rng).q;
      Rng rho_rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 43);
      for (long i = 0; i < loss_states; ++i) rho_states.push_back(setup.domain->initial_state(rho_rng));
      for (const State& x : rho_states) reference_error += (q_star_grid->values(x) - q_coarse->values(x)).cwiseAbs().mean() / static_cast<double>(loss_states);
    }
    // ν is the law of the data: the same behaviour and episodes, an independent stream.
    Rng rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 17);
    for (const Transition& t : collect_transitions(*setup.domain, behaviour, points, steps, rng)) nu_points.emplace_back(t.state, t.action);
  }
  std::ostringstream csv;
  csv << "n,rep,C,bellman_residual_l2,bellman_residual_l2sq_half,loss,q_norm2,support\n";
  std::vector<double> ns_list;
  std::vector<std::vector<double>> br_reps, loss_reps;
  std::vector<double> support_mean;
  for (long n = n_min; n <= n_max; n *= 2) {
    double C = base.number("svr.C");
    if (c_rule == "lambda") {
      const double lambda = std::pow(1.0 / (static_cast<double>(n) * h_norm2), 1.0 / (1.0 + 2.0 * alpha));
      C = 1.0 / (2.0 * static_cast<double>(n) * lambda);
    }
    std::vector<double> brs, losses;
    double support = 0;
    for (long r = 0; r < reps; ++r) {
      const std::uint64_t seed = static_cast<std::uint64_t>(1000 * n + r + 1);
      Config c = base;
      c.set("svr.C=" + fmt(C));
      c.set("experiment.seed=" + std::to_string(seed));
      const ApiBrmOptions options = api_options(c, finite);
      Rng rng(seed);
      const Dataset data = collect_transitions(*setup.domain, behaviour, n, steps, rng);
      const ApiBrmResult res = offline_api_brm(data, *setup.map, *setup.kernel, setup.domain->discount(), options);
      const PolicyIterationRecord& first = res.iterations.front();
      RateMeasure m;
      m.q_norm2 = first.q->rkhs_norm2();
      m.support = first.svr.n_support();
      if (finite) {
        Vector nu = Vector::Zero(ns * na);
        for (const Transition& t : data) nu(setup.domain->tabular_index(t.state) * na + t.action) += 1.0;
        Matrix nu_mat(ns, na);
        for (Index s = 0; s < ns; ++s)
          for (int a = 0; a < na; ++a) nu_mat(s, a) = nu(s * na + a) / static_cast<double>(n);
        m.residual = theory::bellman_residual(*mdp, tabulate(*first.q, *setup.domain, ns), pi0, nu_mat).l2;
        const Matrix qK = mdp->evaluate(TabularMdp::greedy(tabulate(*res.q, *setup.domain, ns)));
        m.loss = (q_star - qK).cwiseAbs().mean();  // ρ uniform
      } else {
        Rng draw_rng(seed ^ 0x9e3779b97f4a7c15ULL);
        const theory::ResidualEstimate e =
            theory::estimate_bellman_residual(*setup.domain, *first.q, pi0_policy, nu_points, static_cast<int>(draws), draw_rng);
        m.residual = e.l2;
        m.residual_half = e.l2_squared_half;
        if (reference) {
          // ‖Q* − Q^{π_K}‖_{1,ρ}: Q^{π_K} by Monte Carlo until γ^t < 1e-4 or a terminal state.
          const GreedyPolicy pi_k(res.q, na);
          const long horizon = static_cast<long>(std::ceil(std::log(1e-4) / std::log(setup.domain->discount())));
          Rng mc_rng(seed ^ 0x5bd1e995ULL);
          double loss = 0;
          for (const State& x : rho_states) {
            const Vector qs = q_star_grid->values(x);
            for (int a = 0; a < na; ++a)
              loss += std::abs(qs(a) - monte_carlo_q(*setup.domain, pi_k, x, a, loss_rollouts, horizon, mc_rng));
          }
          m.loss = loss / static_cast<double>(rho_states.size() * static_cast<size_t>(na));
        }
      }
      brs.push_back(m.residual);
      losses.push_back(m.loss);
      support += static_cast<double>(m.support) / static_cast<double>(reps);
      csv << n << "," << r << "," << fmt(C) << "," << fmt(m.residual) << "," << fmt(m.residual_half) << "," << csv_number(m.loss) << ","
          << fmt(m.q_norm2) << "," << m.support << "\n";
    }
    ns_list.push_back(static_cast<double>(n));
    br_reps.push_back(brs);
    loss_reps.push_back(losses);
    support_mean.push_back(support);
  }
  Rng brng(7);
  const auto br_fit = bootstrap_slope(ns_list, br_reps, n0, bootstrap, brng);
  const std::array<double, 3> nan3 = {std::nan(""), std::nan(""), std::nan("")};
  const auto loss_fit = finite || reference ? bootstrap_slope(ns_list, loss_reps, n0, bootstrap, brng) : nan3;
  std::ostringstream fit_csv, summary;
  const double e42 = std::isnan(alpha) ? std::nan("") : -1.0 / (1.0 + 2.0 * alpha), e44 = std::isnan(alpha) ? std::nan("") : -1.0 / (2.0 * (1.0 + 2.0 * alpha));
  fit_csv << "quantity,slope,ci_low,ci_high,n0,theorem,bound_exponent\n"
          << "bellman_residual_l2," << csv_number(br_fit[0]) << "," << csv_number(br_fit[1]) << "," << csv_number(br_fit[2]) << "," << fmt(n0)
          << ",4.2," << csv_number(e42) << "\n"
          << "loss," << csv_number(loss_fit[0]) << "," << csv_number(loss_fit[1]) << "," << csv_number(loss_fit[2]) << "," << fmt(n0) << ",4.4,"
          << csv_number(e44) << "\n";
  summary << "apibrm check rate: " << setup.domain->name() << ", n = " << n_min << ".." << n_max << " (x2), " << reps << " repetitions, C "
          << (c_rule == "fixed" ? "fixed at " + fmt(base.number("svr.C")) : "from lambda_n, alpha " + fmt(alpha)) << "; "
          << (finite ? "exact residuals, ||Q^pi0||_H^2 = " + fmt(h_norm2)
                     : "residuals estimated at " + std::to_string(points) + " held-out points from nu, " + std::to_string(draws) + " next-state draws each")
          << "\n       n   mean ||Q1 - T^pi0 Q1||_2,nu   mean loss   mean |S u E|\n";
  for (size_t i = 0; i < ns_list.size(); ++i) {
    const double br_mean = std::accumulate(br_reps[i].begin(), br_reps[i].end(), 0.0) / static_cast<double>(reps);
    const double loss_mean = std::accumulate(loss_reps[i].begin(), loss_reps[i].end(), 0.0) / static_cast<double>(reps);
    char loss_text[32] = "n/a", buf[160];
    if (finite || reference) std::snprintf(loss_text, sizeof loss_text, "%.5g", loss_mean);
    std::snprintf(buf, sizeof buf, "  %6.0f   %-26.5g  %-10s  %.1f\n", ns_list[i], br_mean, loss_text, support_mean[i]);
    summary << buf;
  }
  summary << "  result: Bellman-residual slope " << fmt(br_fit[0]) << " [" << csv_number(br_fit[1]) << ", " << csv_number(br_fit[2]) << "]"
          << (std::isnan(e42) ? "" : " against -1/(1+2 alpha) = " + fmt(e42)) << "; loss slope "
          << (finite || reference ? csv_number(loss_fit[0]) + " [" + csv_number(loss_fit[1]) + ", " + csv_number(loss_fit[2]) + "]" +
                                        (std::isnan(e44) ? "" : " against -1/(2(1+2 alpha)) = " + fmt(e44))
                                  : std::string("not checkable (Q* of a continuous domain is unknown; see --reference-nodes)"))
          << "\n";
  if (reference)
    summary << "  loss against a grid Q* (" << reference_nodes << " nodes per variable, " << reference_draws << " draws per node and action; "
            << "Q^pi_K by " << loss_rollouts << " rollouts at " << loss_states << " initial states x " << na
            << " actions); the grid's own error, mean |Q*_grid - Q*_coarse| over rho, is " << fmt(reference_error) << "\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check rate";
  manifest["config"] = base.to_json();
  manifest["options"] = {{"n_min", n_min}, {"n_max", n_max}, {"reps", reps}, {"bootstrap", bootstrap}, {"n0", n0}, {"c_rule", c_rule},
                         {"points", points}, {"draws", draws},
                         {"reference_box", reference_box}, {"reference_nodes", reference_nodes}, {"reference_draws", reference_draws},
                         {"loss_states", loss_states}, {"loss_rollouts", loss_rollouts}};
  manifest["results"] = {{"bellman_residual_slope", br_fit[0]}, {"bellman_residual_slope_ci", {br_fit[1], br_fit[2]}}, {"exact_residuals", finite}};
  if (finite || reference) manifest["results"]["loss_slope"] = loss_fit[0];
  if (reference) manifest["results"]["reference_error"] = reference_error;
  if (!std::isnan(h_norm2)) manifest["results"]["h_norm2"] = h_norm2;
  const std::string written = write_check_folder(out, "rate", overwrite, {{"rate.csv", csv.str()}, {"rate_fit.csv", fit_csv.str()}}, manifest);
  std::cout << summary.str() << "  wrote " << written << "\n";
  return 0;
}

}  // namespace apibrm::experiments
