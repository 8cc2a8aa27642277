#include "theory_checks/rate_sweep.h"
#include "theory_checks/rate_tables.h"

#include "theory_checks/circle_rate.h"

#include <cmath>

#include "config/learner_options.h"
#include "config/setup.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/rl/api_brm.h"
#include "core/rl/evaluation.h"
#include "core/rl/policy.h"
#include "core/rl/sampling.h"
#include "core/rl/tabulate.h"
#include "core/text.h"
#include "theory_checks/bellman_residual.h"
#include "theory_checks/interpolant.h"
#include "theory_checks/slopes.h"

namespace apibrm::theory {

void RateSweepOptions::validate() const {
  require_option(n_min >= 20, "n_min", static_cast<double>(n_min), ">= 20");
  require_option(n_max >= 2 * n_min, "n_max", static_cast<double>(n_max), ">= 2 x --n-min");
  require_option(reps >= 2, "reps", static_cast<double>(reps), ">= 2");
  require_option(bootstrap >= 0, "bootstrap", static_cast<double>(bootstrap), ">= 0");
  require_option(points >= 10, "points", static_cast<double>(points), ">= 10");
  require_option(draws >= 2, "draws", static_cast<double>(draws), ">= 2 (the unbiased residual needs two independent next states)");
  if (!std::isnan(h_norm2)) require_option(h_norm2 > 0, "h_norm2", h_norm2, "> 0");
  require_option(reference_draws >= 1, "reference_draws", static_cast<double>(reference_draws), ">= 1");
  require_option(loss_states >= 1, "loss_states", static_cast<double>(loss_states), ">= 1");
  require_option(loss_rollouts >= 1, "loss_rollouts", static_cast<double>(loss_rollouts), ">= 1");
  if (epsilon_rule != "fixed" && epsilon_rule != "sqrt")
    throw ConfigError("--epsilon-rule " + epsilon_rule + ": must be fixed (svr.epsilon) or sqrt (svr.epsilon * sqrt(100/n))");
  if (c_rule != "fixed" && c_rule != "lambda")
    throw ConfigError("--c-rule " + c_rule + ": must be fixed (svr.C) or lambda (Theorem 4.2's λ_n)");
  if (!std::isnan(alpha)) require_option(alpha > 0 && alpha < 1, "alpha", alpha, "in (0, 1)");
}

GridSpec parse_grid_box(const std::string& text, int state_dim, const std::string& domain, int nodes) {
  if (text.empty())
    throw ConfigError("--reference-box: --reference-nodes needs the box, lo:hi for each of " + std::to_string(state_dim) +
                      " state variables");
  const std::vector<std::string> parts = split(text, ',');
  if (static_cast<int>(parts.size()) != state_dim)
    throw ConfigError("--reference-box " + text + ": needs lo:hi for each of the " + std::to_string(state_dim) +
                      " state variables of " + domain);
  GridSpec g{Vector(state_dim), Vector(state_dim), std::vector<int>(parts.size(), nodes)};
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::vector<std::string> ends = split(parts[i], ':');
    if (ends.size() != 2) throw ConfigError("--reference-box " + text + ": '" + parts[i] + "' is not lo:hi");
    const auto number = [&](const std::string& t) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
        throw ConfigError("--reference-box " + t + ": must be a finite number");
      return v;
    };
    g.lo(static_cast<Index>(i)) = number(ends[0]);
    g.hi(static_cast<Index>(i)) = number(ends[1]);
    if (!(g.hi(static_cast<Index>(i)) > g.lo(static_cast<Index>(i))))
      throw ConfigError("--reference-box " + text + ": '" + parts[i] + "' needs lo < hi");
  }
  return g;
}

namespace {

// What every repetition is measured against: π₀, and Q* (exact or on the reference grid) with ρ.
struct Reference {
  TabularPolicy pi0;                            // finite
  Matrix q_star, q_pi0;                         // finite
  std::optional<CircleReference> circle;        // the circle with the periodic kernel
  std::vector<std::pair<State, Action>> nu;     // continuous: a held-out sample from ν
  std::shared_ptr<const GridQFunction> q_grid;  // continuous with a reference grid
  std::vector<State> rho;                       // and the states of ρ
};

Reference finite_reference(const Setup& setup, const TabularMdp& mdp, RateSweep& sweep) {
  const int na = mdp.num_actions();
  Reference r;
  r.pi0 = TabularMdp::to_stochastic(TabularMdp::greedy(Matrix::Zero(mdp.num_states(), na)), na);
  const Matrix q_pi0 = mdp.evaluate(r.pi0);
  r.q_pi0 = q_pi0;
  r.q_star = mdp.policy_iteration().q;
  // ‖Q^{π₀}‖²_H of its minimum-norm interpolant on the state-action points.
  if (std::isnan(sweep.h_norm2)) sweep.h_norm2 = interpolant_norm2(setup, q_pi0);
  return r;
}

Reference continuous_reference(const Setup& setup, const RateSweepOptions& o, int steps, RateSweep& sweep) {
  Reference r;
  const Domain& domain = *setup.domain;
  if (o.reference) {
    // Q* on the grid (and on a coarser one for its error), ρ = initial states × all actions.
    GridSpec coarse = *o.reference;
    for (int& nodes : coarse.nodes) nodes = nodes / 2 + 1;
    Rng grid_rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 41);
    r.q_grid = grid_value_iteration(domain, *o.reference, static_cast<int>(o.reference_draws), grid_rng).q;
    const auto q_coarse = grid_value_iteration(domain, coarse, static_cast<int>(o.reference_draws), grid_rng).q;
    Rng rho_rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 43);
    for (long i = 0; i < o.loss_states; ++i) r.rho.push_back(domain.initial_state(rho_rng));
    for (const State& x : r.rho)
      sweep.reference_error += (r.q_grid->values(x) - q_coarse->values(x)).cwiseAbs().mean() / static_cast<double>(o.loss_states);
  }
  // ν is the law of the data: the same behaviour and episodes, an independent stream.
  Rng rng(static_cast<std::uint64_t>(setup.seed) * 7919ULL + 17);
  const UniformPolicy behaviour(domain.num_actions());
  for (const Transition& t : collect_transitions(domain, behaviour, o.points, steps, rng)) r.nu.emplace_back(t.state, t.action);
  return r;
}

// ‖Q* − Q^{π_K}‖_{1,ρ} on a continuous domain: Q^{π_K} by Monte Carlo until γ^t < 1e-4 or a terminal state.
double grid_loss(const Setup& setup, const Reference& ref, const ApiBrmResult& res, long rollouts, std::uint64_t seed) {
  const int na = setup.domain->num_actions();
  const GreedyPolicy pi_k(res.q, na);
  const long horizon = static_cast<long>(std::ceil(std::log(1e-4) / std::log(setup.domain->discount())));
  Rng mc_rng(seed ^ 0x5bd1e995ULL);
  double loss = 0;
  for (const State& x : ref.rho) {
    const Vector qs = ref.q_grid->values(x);
    for (int a = 0; a < na; ++a) loss += std::abs(qs(a) - monte_carlo_q(*setup.domain, pi_k, x, a, rollouts, horizon, mc_rng));
  }
  return loss / static_cast<double>(ref.rho.size() * static_cast<size_t>(na));
}

struct Size {
  long n;
  double C, epsilon;
};

// 1000 n + rep + 1, or (another stream) its SplitMix64 hash with the stream in [1, 10⁹].
std::uint64_t run_seed(long n, long rep, std::uint64_t stream) {
  std::uint64_t z = static_cast<std::uint64_t>(1000 * n + rep + 1);
  if (stream == 0) return z;
  z ^= stream * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return 1 + (z ^ (z >> 31)) % 1000000000ULL;
}

RateRow measure(const Setup& setup, const std::optional<TabularMdp>& mdp, const Reference& ref, const RateSweepOptions& o,
                const Config& base, long n, long rep, double C, double eps) {
  const std::uint64_t seed = run_seed(n, rep, o.seed_stream);
  Config c = base;
  c.set("svr.C=" + fmt(C));
  c.set("svr.epsilon=" + exact_number(eps));
  c.set("experiment.seed=" + std::to_string(seed));
  const Domain& domain = *setup.domain;
  Rng rng(seed);
  const Dataset data = collect_transitions(domain, UniformPolicy(domain.num_actions()), n, static_cast<int>(base.integer("sampling.steps")), rng,
                                           next_state_draws(base));
  const ApiBrmResult res = offline_api_brm(data, *setup.map, *setup.kernel, domain.discount(), api_options(c, mdp.has_value()));
  const PolicyIterationRecord& first = res.iterations.front();
  RateRow m;
  m.n = n;
  m.rep = rep;
  m.C = C;
  m.epsilon = eps;
  m.q_norm2 = first.q->rkhs_norm2();
  m.support = first.svr.n_support();
  if (mdp) {
    const Index ns = mdp->num_states();
    const int na = mdp->num_actions();
    Matrix nu = Matrix::Zero(ns, na);
    for (const Transition& t : data) nu(domain.tabular_index(t.state), t.action) += 1.0;
    nu /= static_cast<double>(data.size());  // n steps x sampling.next_state_draws
    const Matrix q1 = tabulate(*first.q, domain, ns);
    m.residual = bellman_residual(*mdp, q1, ref.pi0, nu).l2;
    m.q_error = std::sqrt((nu.array() * (q1 - ref.q_pi0).array().square()).sum());
    const Matrix qK = mdp->evaluate(TabularMdp::greedy(tabulate(*res.q, domain, ns)));
    m.loss = (ref.q_star - qK).cwiseAbs().mean();  // ρ uniform
    return m;
  }
  if (ref.circle) {
    const CircleMeasure e = circle_measure(*ref.circle, setup, res);
    m.residual = e.residual;
    m.q_error = e.q_error;
    m.loss = e.loss;
    return m;
  }
  Rng draw_rng(seed ^ 0x9e3779b97f4a7c15ULL);
  const GreedyPolicy pi0(std::make_shared<ZeroQFunction>(domain.num_actions()), domain.num_actions());
  const ResidualEstimate e = estimate_bellman_residual(domain, *first.q, pi0, ref.nu, static_cast<int>(o.draws), draw_rng);
  m.residual = e.l2;
  m.residual_half = e.l2_squared_half;
  if (ref.q_grid) m.loss = grid_loss(setup, ref, res, o.loss_rollouts, seed);
  return m;
}

// n = n_min, 2 n_min, .. ≤ n_max, the C of each (svr.C, or Theorem 4.2's λ_n: C = 1/(2nMλ_n) for
// the n·M transitions of M = sampling.next_state_draws, so that each of the n merged (s, a)
// samples has the box M·C = 1/(2nλ_n)) and its ε (svr.epsilon, or with --epsilon-rule sqrt
// svr.epsilon·√(100/n)).
std::vector<Size> sizes_and_boxes(const Config& base, const RateSweepOptions& o, const RateSweep& sweep) {
  std::vector<Size> sizes;
  const double draws = next_state_draws(base);
  for (long n = o.n_min; n <= o.n_max; n *= 2) {
    double C = base.number("svr.C");
    if (o.c_rule == "lambda") {
      const double lambda = std::pow(1.0 / (static_cast<double>(n) * sweep.h_norm2), 1.0 / (1.0 + 2.0 * sweep.alpha));
      C = 1.0 / (2.0 * static_cast<double>(n) * draws * lambda);
    }
    const double eps = base.number("svr.epsilon") * (o.epsilon_rule == "sqrt" ? std::sqrt(100.0 / static_cast<double>(n)) : 1.0);
    sizes.push_back({n, C, eps});
  }
  return sizes;
}

// Every (n, repetition) is an independent run on its own seeds: they run in parallel, each into
// its own slot, and are gathered in (n, repetition) order, so the rows do not depend on --threads.
// A run whose row --resume gave (same n, rep and C; same config) is taken from there.
std::vector<RateRow> sweep_runs(const Setup& setup, const std::optional<TabularMdp>& mdp, const Reference& ref, const RateSweepOptions& o,
                                const Config& base, const std::vector<Size>& sizes) {
  if (!o.resume_config_hash.empty() && o.resume_config_hash != base.hash())
    throw ConfigError("--resume: its runs were made with another config (config_hash " + o.resume_config_hash + ", this sweep's " +
                      base.hash() + ")");
  std::vector<RateRow> rows(sizes.size() * static_cast<size_t>(o.reps));
  parallel_for(static_cast<long>(rows.size()), [&](long i) {
    const auto& [n, C, eps] = sizes[static_cast<size_t>(i / o.reps)];
    const long rep = i % o.reps;
    for (const RateRow& r : o.resume_rows)
      if (r.n == n && r.rep == rep && r.C == C && r.epsilon == eps) {
        rows[static_cast<size_t>(i)] = r;
        return;
      }
    rows[static_cast<size_t>(i)] = measure(setup, mdp, ref, o, base, n, rep, C, eps);
  });
  return rows;
}

RateAnalysis analysis(const RateSweep& s, const std::string& quantity, const std::vector<std::vector<double>>& per_n, int power,
                      const std::array<double, 3>& fit, const RateSweepOptions& o, Rng& rng) {
  RateAnalysis a;
  a.quantity = quantity;
  a.power = power;
  const std::vector<std::vector<double>> y = powered(per_n, power);
  a.fit = power == 1 ? fit : bootstrap_slope(s.n, y, o.n0, o.bootstrap, rng);
  a.law = power_law_fit(s.n, y, o.n0);
  a.from = power_law_from(s.n, y);
  a.local = local_slopes(s.n, y);
  return a;
}

// The analyses in their order: the norms first (one row per quantity), then the squares.
void analyse(RateSweep& s, const RateSweepOptions& o) {
  const RateColumns& c = rate_columns();
  Rng rng(8);  // the squares' bootstrap (the norms' slopes are the fits above)
  const bool loss = s.finite || s.reference || s.circle;
  s.analyses.push_back(analysis(s, c.residual.name, s.residuals, 1, s.residual_fit, o, rng));
  if (loss) s.analyses.push_back(analysis(s, c.loss.name, s.losses, 1, s.loss_fit, o, rng));
  if (s.exact()) s.analyses.push_back(analysis(s, c.q_error.name, s.q_errors, 1, s.q_error_fit, o, rng));
  s.analyses.push_back(analysis(s, c.residual.name, s.residuals, 2, {}, o, rng));
  if (s.exact()) s.analyses.push_back(analysis(s, c.q_error.name, s.q_errors, 2, {}, o, rng));
}

}  // namespace

RateSweep rate_sweep(Config base, const RateSweepOptions& o) {
  RateSweep sweep;
  sweep.h_norm2 = o.h_norm2;
  Setup setup = make_setup(base);
  const std::optional<TabularMdp> mdp = setup.domain->tabular();
  sweep.domain = setup.domain->name();
  sweep.num_actions = setup.domain->num_actions();
  sweep.finite = mdp.has_value();
  sweep.reference = !sweep.finite && o.reference.has_value();
  std::optional<CircleReference> circle = sweep.finite ? std::nullopt : circle_reference(setup);
  sweep.circle = circle.has_value();
  if (const auto* c = dynamic_cast<const Circle*>(setup.domain.get()); sweep.circle && c->options().init_concentration > 0.0)
    throw ConfigError("domain.init_concentration: check rate on the circle measures under the behaviour chain's stationary law "
                      "(uniform), which a von Mises initial law does not give its data; check bound measures under the data's law");
  if (sweep.circle && o.reference)
    throw ConfigError("--reference-nodes: the circle with kernel.type = \"periodic\" has its exact Q*; the reference grid is for other continuous domains");
  sweep.alpha = std::isnan(o.alpha) && circle ? circle->alpha : o.alpha;
  if (circle && std::isnan(sweep.h_norm2)) sweep.h_norm2 = circle->h_norm2;
  if (o.c_rule == "lambda" && std::isnan(sweep.alpha))
    throw ConfigError("--alpha: needed by --c-rule lambda (on the circle with kernel.type = \"periodic\" it is 1/b)");
  if (sweep.finite && o.reference)
    throw ConfigError("--reference-nodes: a finite domain has its exact Q*; the reference grid is for continuous domains");
  // Continuous domains without a reference Q*: only Q̂₁ (the evaluation of π₀) is measured.
  if (!sweep.finite && !sweep.reference && !sweep.circle) base.set("api.iterations=1");
  if (!sweep.exact() && o.c_rule == "lambda" && std::isnan(sweep.h_norm2))
    throw ConfigError("--h-norm2: --c-rule lambda on the continuous domain \"" + sweep.domain +
                      "\" needs ||Q^pi0||_H^2 (Q^pi0 is not known exactly; the fixed-C sweep's rate.csv reports q_norm2)");
  Reference ref;
  if (sweep.finite) ref = finite_reference(setup, *mdp, sweep);
  else if (circle) ref.circle = std::move(circle);
  else ref = continuous_reference(setup, o, static_cast<int>(base.integer("sampling.steps")), sweep);
  const std::vector<Size> sizes = sizes_and_boxes(base, o, sweep);
  const std::vector<RateRow> rows = sweep_runs(setup, mdp, ref, o, base, sizes);
  for (size_t k = 0; k < sizes.size(); ++k) {
    std::vector<double> brs, losses, q_errors;
    double support = 0;
    for (long r = 0; r < o.reps; ++r) {
      const RateRow& m = rows[k * static_cast<size_t>(o.reps) + static_cast<size_t>(r)];
      brs.push_back(m.residual);
      losses.push_back(m.loss);
      q_errors.push_back(m.q_error);
      support += static_cast<double>(m.support) / static_cast<double>(o.reps);
      sweep.rows.push_back(m);
    }
    sweep.n.push_back(static_cast<double>(sizes[k].n));
    sweep.residuals.push_back(brs);
    sweep.losses.push_back(losses);
    sweep.q_errors.push_back(q_errors);
    sweep.support_mean.push_back(support);
  }
  Rng brng(7);
  sweep.residual_fit = bootstrap_slope(sweep.n, sweep.residuals, o.n0, o.bootstrap, brng);
  sweep.loss_fit = {std::nan(""), std::nan(""), std::nan("")};
  if (sweep.finite || sweep.reference || sweep.circle) sweep.loss_fit = bootstrap_slope(sweep.n, sweep.losses, o.n0, o.bootstrap, brng);
  sweep.q_error_fit = {std::nan(""), std::nan(""), std::nan("")};
  if (sweep.exact()) sweep.q_error_fit = bootstrap_slope(sweep.n, sweep.q_errors, o.n0, o.bootstrap, brng);
  analyse(sweep, o);
  sweep.base = base;
  return sweep;
}

}  // namespace apibrm::theory
