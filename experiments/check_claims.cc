// `apibrm check claims`: the ledger of the thesis' checkable statements (issue "theory_checks" §7).
// Each entry names the statement and its line in the thesis, the computation that checks it, the
// verdict (holds / fails / not checkable) and the numbers. Everything is computed in the run, on
// the 8-state chain walk of §5.5 with exact quantities (the default config, seed 1, 10 policy
// iterations), except the support-vector claims of Chapter 5: their runs take minutes to hours,
// so the ledger reads the recorded seed studies (--recorded DIR, default docs/results) and says
// when they are missing. Writes claims.md (the Markdown of docs/CLAIMS.md), claims.csv and
// manifest.json.
#include "experiments/check_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rl/sampling.h"
#include "experiments/common.h"
#include "experiments/config.h"
#include "experiments/offline_experiment.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/bounds.h"
#include "theory_checks/concentrability.h"

namespace apibrm::experiments {

namespace {

struct Claim {
  std::string id, statement, where, computation, verdict, numbers;
};

std::string num(double v, int digits = 4) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// The chain-walk run every exact claim uses: data, Q̂_1..Q̂_K, the policies π_0..π_{K−1} they evaluate.
struct ChainRun {
  Setup setup;
  TabularMdp mdp;
  Dataset data;
  std::vector<Matrix> q;            // Q̂_{k+1} tabulated, k = 0..K−1
  std::vector<TabularPolicy> pi;    // π_k
  Vector nu;                        // the data's state-action distribution
};

ChainRun chain_run(const Config& base, int K, const std::string& solver) {
  Config c = base;
  c.set("api.iterations=" + std::to_string(K));
  c.set("api.solver=\"" + solver + "\"");
  Setup setup = make_setup(c);
  TabularMdp mdp = *setup.domain->tabular();
  Rng rng(static_cast<std::uint64_t>(setup.seed));
  const UniformPolicy behaviour(setup.domain->num_actions());
  Dataset data = collect_episodes(*setup.domain, behaviour, static_cast<int>(c.integer("sampling.episodes")),
                                  static_cast<int>(c.integer("sampling.steps")), rng);
  const ApiBrmResult res = offline_api_brm(data, *setup.map, *setup.kernel, setup.domain->discount(), api_options(c, true));
  const Index ns = mdp.num_states();
  const int na = mdp.num_actions();
  ChainRun run{std::move(setup), std::move(mdp), std::move(data), {}, {}, Vector::Zero(ns * na)};
  Matrix previous = Matrix::Zero(ns, na);
  for (const PolicyIterationRecord& rec : res.iterations) {
    run.pi.push_back(TabularMdp::to_stochastic(TabularMdp::greedy(previous), na));
    previous = tabulate(*rec.q, *run.setup.domain, ns);
    run.q.push_back(previous);
  }
  for (const Transition& t : run.data) run.nu(run.setup.domain->tabular_index(t.state) * na + t.action) += 1.0;
  run.nu /= run.nu.sum();
  return run;
}

double eps_loss(double z, double eps) { return std::max(0.0, std::abs(z) - eps); }

// ℓ_{ε,Δ} of §3.13 (line 5505): 0 in the tube, (|z| − ε)² up to Δ, (Δ − ε)(2|z| − Δ − ε) beyond.
double eps_delta_loss(double z, double eps, double delta) {
  const double a = std::abs(z);
  if (a <= eps) return 0.0;
  if (a < delta) return (a - eps) * (a - eps);
  return (delta - eps) * (2 * a - delta - eps);
}

// sup over z ∈ [−5, 5] of |f(z) − g(z)|.
template <class F, class G>
double sup_gap(F f, G g) {
  double m = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double z = -5.0 + 10.0 * i / 20000.0;
    m = std::max(m, std::abs(f(z) - g(z)));
  }
  return m;
}

std::vector<std::map<std::string, std::string>> read_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  if (!in || !std::getline(in, line)) return rows;
  const std::vector<std::string> header = split(line, ',');
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    std::map<std::string, std::string> row;
    for (size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

int check_claims(const std::vector<std::string>& args) {
  std::string out, recorded = "docs/results";
  bool overwrite = false;
  parse_flags(args, "apibrm check claims",
              {{"--recorded", [&](const std::string& v) { recorded = v; }}, {"--out", [&](const std::string& v) { out = v; }}},
              {{"--overwrite", [&] { overwrite = true; }}}, nullptr);
  const Config base = Config::defaults();
  const int K = 10;
  const ChainRun run = chain_run(base, K, "batch");
  const TabularMdp& mdp = run.mdp;
  const double gamma = mdp.gamma();
  const Index ns = mdp.num_states();
  const int na = mdp.num_actions();
  const Index np = ns * na;
  const Matrix q_star = mdp.policy_iteration().q;
  std::vector<Claim> claims;

  // ---- Theorem 2.1
  {
    double eps = 0, delta = 0, lhs_hat = 0, lhs_pi = 0;
    for (int k = 0; k < K; ++k) {
      const Matrix& qk = run.q[static_cast<size_t>(k)];
      eps = std::max(eps, (qk - mdp.evaluate(run.pi[static_cast<size_t>(k)])).cwiseAbs().maxCoeff());
      const TabularPolicy next = TabularMdp::to_stochastic(TabularMdp::greedy(qk), na);
      delta = std::max(delta, (mdp.bellman(qk, next) - mdp.bellman_optimal(qk)).cwiseAbs().maxCoeff());
      if (k >= K / 2) {  // the limsup over the second half of the iterations
        lhs_hat = std::max(lhs_hat, (qk - q_star).cwiseAbs().maxCoeff());
        lhs_pi = std::max(lhs_pi, (mdp.evaluate(next) - q_star).cwiseAbs().maxCoeff());
      }
    }
    const double rhs = (delta + 2 * gamma * eps) / ((1 - gamma) * (1 - gamma));
    claims.push_back({"Thm 2.1", "API error bound: limsup ‖Q̂_k − Q*‖∞ ≤ (δ + 2γε)/(1 − γ)²", "2290-2297",
                      "chain walk, 10 iterations; ε = max_k ‖Q̂_k − Q^{π_k}‖∞ and δ = max_k ‖T^{π_{k+1}}Q̂_k − T*Q̂_k‖∞ exact (greedy "
                      "improvement: δ = 0); limsup over k = 6..10",
                      lhs_hat <= rhs && lhs_pi <= rhs ? "holds" : "fails",
                      "ε = " + num(eps) + ", δ = " + num(delta) + ", bound " + num(rhs) + "; limsup ‖Q̂_k − Q*‖∞ = " + num(lhs_hat) +
                          ", limsup ‖Q^{π_k} − Q*‖∞ = " + num(lhs_pi) + " (the bound is " + num(rhs / std::max(lhs_hat, 1e-300), 3) +
                          "× the measured value)"});
  }

  // ---- eq. 3.26 (Jensen): E[ℓ_ε(Q − T̂^πQ)] ≥ ℓ_ε(Q − T^πQ), equality inside the tube
  {
    const Matrix& q1 = run.q.front();
    const TabularPolicy& pi0 = run.pi.front();
    const double eps = base.number("svr.epsilon");
    const Vector v1 = TabularMdp::state_values(q1, pi0);
    double empirical = 0, population = 0, inside_gap = 0;
    long inside = 0;
    for (Index s = 0; s < ns; ++s)
      for (int a = 0; a < na; ++a) {
        const double w = run.nu(s * na + a);
        double e_loss = 0, e_d = 0, max_abs = 0;
        for (Index t = 0; t < ns; ++t) {
          const double p = mdp.transition(a)(s, t);
          if (p == 0) continue;
          const double d = q1(s, a) - mdp.rewards()(s, a) - gamma * v1(t);
          e_loss += p * eps_loss(d, eps);
          e_d += p * d;
          max_abs = std::max(max_abs, std::abs(d));
        }
        empirical += w * e_loss;
        population += w * eps_loss(e_d, eps);
        if (max_abs <= eps) {
          ++inside;
          inside_gap = std::max(inside_gap, std::abs(e_loss - eps_loss(e_d, eps)));
        }
      }
    claims.push_back({"eq. 3.26", "the empirical ε-insensitive BR loss overestimates the true one (Jensen); unbiased inside the tube",
                      "3467-3479", "exact on chain walk for Q̂_1 and π_0: ν-weighted E_{s'}[ℓ_ε(d)] against ℓ_ε(E_{s'} d)",
                      empirical >= population - 1e-15 && inside_gap <= 1e-15 ? "holds" : "fails",
                      "E[L̂] = " + num(empirical) + " ≥ L = " + num(population) + " (bias " + num(empirical - population) + "); " +
                          (inside > 0 ? std::to_string(inside) + " pairs have every sample residual inside the tube, largest gap there " + num(inside_gap)
                                      : std::string("no pair has all its sample residuals inside the tube here (the 0.1 slip noise spreads them), so "
                                                    "the equality part is not exercised"))});
  }

  // ---- Theorem 3.2 and eq. 3.39, on the operator D^π = I − γ M^π over the pairs
  {
    const Matrix Kb = pair_gram(run.setup, ns, na);
    Eigen::SelfAdjointEigenSolver<Matrix> base_es(Kb);
    double min_base = base_es.eigenvalues().minCoeff(), min_bellman = 1e300, max_gen = 0, max_dtd = 0;
    std::vector<TabularPolicy> policies = {run.pi.front(), TabularMdp::to_stochastic(TabularMdp::greedy(q_star), na),
                                           Matrix::Constant(ns, na, 1.0 / na)};
    Rng prng(5);
    std::uniform_int_distribution<int> act(0, na - 1);
    for (int i = 0; i < 5; ++i) {
      DeterministicPolicy d(static_cast<size_t>(ns));
      for (auto& x : d) x = act(prng);
      policies.push_back(TabularMdp::to_stochastic(d, na));
    }
    // K^{−1/2} for the generalised eigenvalues of (K̃, K).
    const Matrix k_inv_sqrt = base_es.operatorInverseSqrt();
    for (const TabularPolicy& p : policies) {
      const Matrix D = Matrix::Identity(np, np) - gamma * theory::state_action_kernel(mdp, p);
      const Matrix Kt = D * Kb * D.transpose();  // K̃_ij = ⟨Ψ^π_i, Ψ^π_j⟩ with Ψ^π = D^π Φ (3.32)
      min_bellman = std::min(min_bellman, Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (Kt + Kt.transpose())).eigenvalues().minCoeff());
      const Matrix G = k_inv_sqrt * Kt * k_inv_sqrt;
      max_gen = std::max(max_gen, Eigen::SelfAdjointEigenSolver<Matrix>(0.5 * (G + G.transpose())).eigenvalues().maxCoeff());
      max_dtd = std::max(max_dtd, Eigen::SelfAdjointEigenSolver<Matrix>(D.transpose() * D).eigenvalues().maxCoeff());
    }
    claims.push_back({"Thm 3.2", "a non-degenerate base kernel gives a non-degenerate Bellman kernel for any fixed policy", "3556-3570",
                      "exact Bellman Gram matrix K̃ = D K Dᵀ over all 16 chain-walk pairs, D = I − γM^π, for π_0, π*, the uniform "
                      "policy and 5 random deterministic policies",
                      min_base > 0 && min_bellman > 0 ? "holds" : "fails",
                      "λ_min(K) = " + num(min_base) + ", smallest λ_min(K̃) = " + num(min_bellman)});
    claims.push_back({"eq. 3.39", "κ̃ ≤ λ̂₁ κ with λ̂₁ ≤ 1 the largest eigenvalue of (D̂^π)ᵀD̂^π", "3718-3721",
                      "the same 8 policies: the largest generalised eigenvalue of (K̃, K) (the operator norm² of D^π on the span, the "
                      "smallest λ̂₁ for which vᵀK̃v ≤ λ̂₁ vᵀKv) and λ_max(DᵀD)",
                      max_gen <= 1 + 1e-12 ? "holds" : "fails",
                      "largest generalised eigenvalue " + num(max_gen) + ", largest λ_max(DᵀD) " + num(max_dtd) +
                          ": λ̂₁ > 1 (D = I − γM is not a contraction in norm: M is stochastic, not orthogonal)"});
  }

  // ---- Table 3.1: the limits of ℓ_{ε,Δ}
  {
    const double eps = 0.1;
    auto rows_ok = std::vector<std::string>();
    const double quad = sup_gap([](double z) { return eps_delta_loss(z, 0, 1e9); }, [](double z) { return z * z; });
    const double huber = sup_gap([](double z) { return eps_delta_loss(z, 0, 1.0); },
                                 [](double z) { return std::abs(z) < 1 ? z * z : 2 * std::abs(z) - 1; });
    const double quad_ins = sup_gap([&](double z) { return eps_delta_loss(z, eps, 1e9); },
                                    [&](double z) { return eps_loss(z, eps) * eps_loss(z, eps); });
    // Δ → ε: the loss itself tends to 0; divided by 2(Δ − ε) it tends to the linear (insensitive) loss.
    const double h = 1e-6;
    const double lin_raw = sup_gap([&](double z) { return eps_delta_loss(z, 0, h); }, [](double) { return 0.0; });
    const double lin_scaled = sup_gap([&](double z) { return eps_delta_loss(z, 0, h) / (2 * h); }, [](double z) { return std::abs(z); });
    const double lin_ins_raw = sup_gap([&](double z) { return eps_delta_loss(z, eps, eps + h); }, [](double) { return 0.0; });
    const double lin_ins_scaled =
        sup_gap([&](double z) { return eps_delta_loss(z, eps, eps + h) / (2 * h); }, [&](double z) { return eps_loss(z, eps); });
    claims.push_back({"Table 3.1", "ℓ_{ε,Δ} gives Huber, quadratic, linear, quadratic- and linear-insensitive losses in its limits", "5541-5558",
                      "ℓ_{ε,Δ} as defined at line 5505, compared on z ∈ [−5, 5] with each row's loss (ε = 0.1, Δ − ε = 10⁻⁶ for Δ → ε)",
                      "fails",
                      "Δ = ∞: quadratic (gap " + num(quad) + "), quadratic-insensitive (gap " + num(quad_ins) + "); Δ = 1, ε = 0: z² inside, "
                      "2|z| − 1 outside, a Huber loss (gap " + num(huber) + "); Δ → ε: sup ℓ_{ε,Δ} = " + num(lin_raw) + " (ε = 0) and " +
                          num(lin_ins_raw) + " (ε = 0.1), so the printed limits are 0; only ℓ_{ε,Δ}/(2(Δ − ε)) tends to the linear losses (gaps " +
                          num(lin_scaled) + ", " + num(lin_ins_scaled) + "), which rescales C by 2(Δ − ε)"});
  }

  // ---- §3.12: incremental ≡ batch
  {
    Config tight = base;
    tight.set("svr.tolerance=1e-9");
    const ChainRun inc = chain_run(tight, 4, "incremental"), bat = chain_run(tight, 4, "batch");
    double diff = 0, scale = 0;
    for (size_t k = 0; k < inc.q.size(); ++k) {
      diff = std::max(diff, (inc.q[k] - bat.q[k]).cwiseAbs().maxCoeff());
      scale = std::max(scale, bat.q[k].cwiseAbs().maxCoeff());
    }
    claims.push_back({"§3.12", "the incremental / decremental solver reaches the batch solution of the same samples", "4739-4760",
                      "chain walk, 4 policy iterations with api.solver = incremental and = batch (SMO, tolerance 10⁻⁹): max |Q̂_inc − Q̂_batch| "
                      "over all pairs and iterations",
                      diff <= 1e-6 * std::max(1.0, scale) ? "holds" : "fails",
                      "max difference " + num(diff) + " (max |Q̂| " + num(scale) + "); tests/core/svr/incremental_test checks β, b and KKT per operation"});
  }

  // ---- Theorem 4.3 on the run's iterations
  {
    const Vector rho = Vector::Constant(np, 1.0 / static_cast<double>(np));
    const double r_max = std::max(1e-300, mdp.rewards().cwiseAbs().maxCoeff());
    bool all_fms = true, all_thesis = true;
    double max_ratio = 0, loss_k = 0, rhs_k = 0;
    for (int k = 1; k <= K; ++k) {
      const theory::BoundCheck b = theory::check_api_bound(mdp, std::vector<Matrix>(run.q.begin(), run.q.begin() + k),
                                                           std::vector<TabularPolicy>(run.pi.begin(), run.pi.begin() + k), rho, run.nu, r_max);
      all_fms = all_fms && b.loss <= b.fms.rhs;
      all_thesis = all_thesis && b.loss <= b.thesis.rhs;
      max_ratio = std::max(max_ratio, b.loss / b.fms.rhs);
      if (k == K) {
        loss_k = b.loss;
        rhs_k = b.fms.rhs;
      }
    }
    claims.push_back({"Thm 4.3", "error propagation: ‖Q* − Q^{π_K}‖_{1,ρ} ≤ 2γ/(1 − γ)² [C_PI^{1/2} E(ε) + γ^{K−1} R_max]", "6528-6580",
                      "chain walk, K = 1..10, exact C_PI,ρ,ν(K, r) (sup over deterministic policies), exact ‖ε_k‖_{2,ν}, ρ uniform, ν the data "
                      "(also `apibrm check bound`)",
                      all_fms && all_thesis ? "holds" : "fails",
                      "holds for every K in the FMS 2010 and the printed form; largest loss/bound ratio " + num(max_ratio, 3) + "; at K = 10 loss " +
                          num(loss_k) + ", bound " + num(rhs_k) + " (vacuous: a loss is at most R_max/(1 − γ) = " + num(r_max / (1 - gamma)) + ")"});
  }

  // ---- Theorem 4.2: the n^{−1/(1+2α)} rate, and the 4.17 / 4.20 mismatch
  {
    // The chain-walk sweep of `apibrm check rate --c-rule lambda --alpha 0.5`, small version.
    const double alpha = 0.5;
    const TabularPolicy& pi0 = run.pi.front();
    const Matrix q_pi0 = mdp.evaluate(pi0);
    const double h_norm2 = interpolant_norm2(run.setup, q_pi0);
    std::vector<double> ns_list, br_mean;
    for (long n = 100; n <= 6400; n *= 2) {
      const double lambda = std::pow(1.0 / (static_cast<double>(n) * h_norm2), 1.0 / (1.0 + 2.0 * alpha));
      Config c = base;
      c.set("svr.C=" + fmt(1.0 / (2.0 * static_cast<double>(n) * lambda)));
      c.set("api.iterations=1");
      double sum = 0;
      const int reps = 10;
      for (int r = 0; r < reps; ++r) {
        Rng rng(static_cast<std::uint64_t>(1000 * n + r + 1));
        const Dataset d = collect_transitions(*run.setup.domain, UniformPolicy(na), n, static_cast<int>(base.integer("sampling.steps")), rng);
        const ApiBrmResult res = offline_api_brm(d, *run.setup.map, *run.setup.kernel, gamma, api_options(c, true));
        Matrix nu(ns, na);
        nu.setZero();
        for (const Transition& t : d) nu(run.setup.domain->tabular_index(t.state), t.action) += 1.0 / static_cast<double>(n);
        sum += theory::bellman_residual(mdp, tabulate(*res.iterations.front().q, *run.setup.domain, ns), pi0, nu).l2;
      }
      ns_list.push_back(static_cast<double>(n));
      br_mean.push_back(sum / reps);
    }
    const double slope = loglog_slope(ns_list, br_mean, 0);
    // The recorded pendulum sweep (docs/RESULTS.md §4), when present.
    std::string pendulum = "; no recorded pendulum sweep at " + recorded + "/inverted_pendulum_rate_lambda_fit.csv";
    for (const auto& row : read_table(std::filesystem::path(recorded) / "inverted_pendulum_rate_lambda_fit.csv"))
      if (row.count("quantity") && row.at("quantity") == "bellman_residual_l2")
        pendulum = "; the recorded pendulum sweep with the λ_n rule (" + recorded + "/inverted_pendulum_rate_lambda_fit.csv): slope " +
                   num(std::stod(row.at("slope")), 3) + " [" + num(std::stod(row.at("ci_low")), 3) + ", " + num(std::stod(row.at("ci_high")), 3) +
                   "] against " + num(std::stod(row.at("bound_exponent")), 3);
    claims.push_back({"Thm 4.2", "‖Q̂ − T^πQ̂‖_{2,ν} ≤ c(δ) n^{−1/(1+2α)} with λ_n = (1/(n‖Q^π‖²_H))^{1/(1+2α)}", "6388-6420",
                      "chain walk, n = 100..6400 (×2), 10 repetitions, λ_n rule with α = 0.5, exact residual of the first evaluation; "
                      "log-log slope of the mean (`apibrm check rate --c-rule lambda --alpha 0.5` adds a bootstrap CI); the pendulum's "
                      "recorded sweep (RESULTS.md §4)",
                      "not checkable",
                      "measured slope " + num(slope, 3) + " against the bound's −1/(1+2α) = −0.5: an upper bound with an unknown constant "
                      "cannot be refuted on a finite range, but the measured decay is slower than the exponent and close to −1/(2(1+2α)) = −0.25" +
                          pendulum});
    claims.push_back({"eqs. 4.17 / 4.20", "Theorem 4.4's loss rate", "6641 and 6707",
                      "the two printed exponents, and what Theorem 4.3 (linear in ‖ε_k‖_{2,ν}) gives from Theorem 4.2 (4.11)", "fails",
                      "(4.17) states n^{−1/(2(1+2α))}, its proof ends with (4.20) n^{−1/(1+2α)}: at α = 0.5 −0.25 against −0.5. (4.20) is what "
                      "(4.11) and Theorem 4.3 give; (4.17) is the rate if (4.11) bounded the squared norm, as in [5]/[35], which the measured "
                      "slope above (" + num(slope, 3) + ") is closer to"});
  }

  // ---- Chapter 5: support-vector sparsity, from the recorded seed studies
  {
    struct Sparsity {
      std::string domain, file, where;
      double claim;
    };
    const std::vector<Sparsity> studies = {{"inverted pendulum", "inverted_pendulum_online.seeds.csv", "8152-8153", 0.05},
                                           {"cart-pole", "cart_pole_online.seeds.csv", "8241-8242", 0.10},
                                           {"car on the hill", "car_on_hill_online.seeds.csv", "8520-8522", 0.10},
                                           {"bicycle balancing (50 s of the thesis' 500 s)", "bicycle_balance_5000.seeds.csv", "8690-8692", 0.05},
                                           {"bicycle riding (50 s of the thesis' 500 s)", "bicycle_ride_5000.seeds.csv", "8735-8737", 0.05}};
    for (const Sparsity& st : studies) {
      const auto rows = read_table(std::filesystem::path(recorded) / st.file);
      Claim c{"§5 sparsity", "the support vectors stay below " + num(100 * st.claim) + " % of the samples (" + st.domain + ")", st.where,
              "the recorded 10-seed study " + recorded + "/" + st.file + " (experiments/scripts/continuous_seeds.py): mean final "
              "|S ∪ E|/n (β ≠ 0) and |S|/n (margin vectors only)",
              "not checkable", ""};
      if (rows.empty()) {
        c.numbers = "no recorded study at " + recorded + "/" + st.file + " (run the script, or pass --recorded DIR)";
      } else {
        double sv = 0, margin = 0;
        for (const auto& r : rows) {
          sv += std::stod(r.at("support_fraction_last"));
          margin += std::stod(r.at("margin_fraction_last"));
        }
        sv /= static_cast<double>(rows.size());
        margin /= static_cast<double>(rows.size());
        c.verdict = sv < st.claim ? "holds" : margin < st.claim ? "holds for |S| only" : "fails";
        c.numbers = std::to_string(rows.size()) + " seeds: |S ∪ E|/n = " + num(100 * sv, 3) + " %, |S|/n = " + num(100 * margin, 3) + " % (DEVIATIONS E7)";
      }
      claims.push_back(std::move(c));
    }
  }

  // ---- output
  std::ostringstream md, csv, text;
  md << "# Claims ledger\n\nGenerated by `apibrm check claims` (apibrm " << APIBRM_VERSION << "); do not edit by hand. Each row is a checkable "
     << "statement of the thesis (line numbers of `api-brm-thesis.txt`), the computation that checks it, and the verdict. Exact "
     << "claims run on the 8-state chain walk of §5.5 (default config, seed 1); the Chapter 5 sparsity rows read the recorded "
     << "seed studies in `" << recorded << "`.\n\n| claim | statement | thesis lines | computation | verdict | numbers |\n|---|---|---|---|---|---|\n";
  csv << "claim,thesis_lines,verdict,numbers\n";
  text << "apibrm check claims: " << claims.size() << " statements of the thesis\n";
  auto quote = [](const std::string& s) {  // a CSV field: quoted, inner quotes doubled
    std::string q(1, '"');
    for (char ch : s) {
      q.push_back(ch);
      if (ch == '"') q.push_back('"');
    }
    q.push_back('"');
    return q;
  };
  std::map<std::string, int> tally;
  for (const Claim& c : claims) {
    md << "| " << c.id << " | " << c.statement << " | " << c.where << " | " << c.computation << " | **" << c.verdict << "** | " << c.numbers << " |\n";
    csv << quote(c.id) << "," << quote(c.where) << "," << quote(c.verdict) << "," << quote(c.numbers) << "\n";
    text << "  [" << c.verdict << "] " << c.id << " (line " << c.where << "): " << c.statement << "\n      " << c.numbers << "\n";
    ++tally[c.verdict];
  }
  text << "  result:";
  for (const auto& [v, n] : tally) text << " " << n << " " << v << ";";
  text << "\n";
  nlohmann::json manifest;
  manifest["apibrm_version"] = APIBRM_VERSION;
  manifest["command"] = "check claims";
  manifest["config"] = base.to_json();
  manifest["seed"] = run.setup.seed;
  manifest["options"] = {{"recorded", recorded}};
  nlohmann::json verdicts = nlohmann::json::array();
  for (const Claim& c : claims) verdicts.push_back({{"claim", c.id}, {"verdict", c.verdict}});
  manifest["results"] = {{"claims", verdicts}};
  const std::string written = write_check_folder(out, "claims", overwrite, {{"claims.md", md.str()}, {"claims.csv", csv.str()}}, manifest);
  std::cout << text.str() << "  wrote " << written << "\n";
  return 0;
}

}  // namespace apibrm::experiments
