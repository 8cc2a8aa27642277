#include "theory_checks/mixing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <random>
#include <unordered_map>

#include <Eigen/LU>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "core/names.h"
#include "core/error.h"
#include "core/parallel.h"
#include "theory_checks/mixing_symbols.h"
#include "theory_checks/stationarity.h"
#include "theory_checks/statistics.h"

namespace apibrm::theory {

namespace {

constexpr long kMaxChainStates = 256;

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

using Segment = PathSegment;

// β̂ at one lag from the memory-d blocks of `ids` (ids[s] = the block starting at s), counting only
// pairs (first block ending at t, second block starting at t + lag) inside one segment.
double beta_of_segments(const std::vector<long>& ids, long num_ids, const std::vector<Segment>& segs, int lag, int d) {
  const bool dense = num_ids <= 2000;
  std::vector<double> joint_dense;
  std::unordered_map<std::uint64_t, double> joint_sparse;
  if (dense) joint_dense.assign(static_cast<size_t>(num_ids * num_ids), 0.0);
  std::vector<double> pu(static_cast<size_t>(num_ids), 0.0), pv(static_cast<size_t>(num_ids), 0.0);
  double total = 0.0;
  for (const Segment& sg : segs) {
    // first block [t−d+1, t], second [t+lag, t+lag+d−1], both inside [start, start+length).
    for (long t = sg.start + d - 1; t + lag + d - 1 < sg.start + sg.length; ++t) {
      const long u = ids[static_cast<size_t>(t - d + 1)], v = ids[static_cast<size_t>(t + lag)];
      if (dense) joint_dense[static_cast<size_t>(u * num_ids + v)] += 1.0;
      else joint_sparse[static_cast<std::uint64_t>(u) * static_cast<std::uint64_t>(num_ids) + static_cast<std::uint64_t>(v)] += 1.0;
      pu[static_cast<size_t>(u)] += 1.0;
      pv[static_cast<size_t>(v)] += 1.0;
      total += 1.0;
    }
  }
  if (total == 0) return std::nan("");
  // Σ_{u,v} |p_uv − p_u q_v| = Σ_{observed (u,v)} (|p_uv − p_u q_v| − p_u q_v) + 1.
  double s = 1.0;
  auto cell = [&](long u, long v, double c) {
    const double p = c / total, prod = pu[static_cast<size_t>(u)] * pv[static_cast<size_t>(v)] / (total * total);
    s += std::abs(p - prod) - prod;
  };
  if (dense) {
    for (long u = 0; u < num_ids; ++u)
      for (long v = 0; v < num_ids; ++v)
        if (const double c = joint_dense[static_cast<size_t>(u * num_ids + v)]; c > 0) cell(u, v, c);
  } else {
    for (const auto& [key, c] : joint_sparse)
      cell(static_cast<long>(key / static_cast<std::uint64_t>(num_ids)), static_cast<long>(key % static_cast<std::uint64_t>(num_ids)), c);
  }
  return std::max(0.0, 0.5 * s);
}

// ids[s] = the id of the block (x_s, ..., x_{s+d−1}); the last d − 1 entries are unused (−1 → 0).
std::vector<long> block_ids(const std::vector<long>& symbols, int d, long& num_ids) {
  std::map<std::vector<long>, long> index;
  std::vector<long> ids(symbols.size(), 0);
  for (size_t s = 0; s + static_cast<size_t>(d) <= symbols.size(); ++s) {
    std::vector<long> key(symbols.begin() + static_cast<long>(s), symbols.begin() + static_cast<long>(s) + d);
    const auto [it, fresh] = index.emplace(std::move(key), static_cast<long>(index.size()));
    ids[s] = it->second;
  }
  num_ids = std::max<long>(1, static_cast<long>(index.size()));
  return ids;
}

Vector betas(const std::vector<long>& ids, long num_ids, const std::vector<Segment>& segs, int max_lag, int d) {
  Vector b(max_lag);
  for (int a = 1; a <= max_lag; ++a) b(a - 1) = beta_of_segments(ids, num_ids, segs, a, d);
  return b;
}

// The estimator as a function of a path of fine block ids (mixing_symbols.h): β̂ of the fine ids,
// or the extrapolation from the fine and the coarse ids (merge: fine id → coarse id).
struct BetaFunctional {
  long fine_ids = 0, coarse_ids = 0;
  std::vector<long> merge;
  double step = 0.0;
  int memory = 1;

  std::vector<long> coarse(const std::vector<long>& ids) const {
    std::vector<long> c(ids.size());
    for (size_t s = 0; s < ids.size(); ++s) c[s] = merge[static_cast<size_t>(ids[s])];
    return c;
  }
  Vector operator()(const std::vector<long>& ids, const std::vector<Segment>& segs, int first_lag, int lags) const {
    auto of = [&](const std::vector<long>& x, long m) {
      Vector b(lags);
      for (int a = 0; a < lags; ++a) b(a) = beta_of_segments(x, m, segs, first_lag + a, memory);
      return b;
    };
    const Vector fine = of(ids, fine_ids);
    return step == 0.0 ? fine : extrapolate_beta(fine, of(coarse(ids), coarse_ids), step);
  }
  Vector operator()(const std::vector<long>& ids, const std::vector<Segment>& segs, int max_lag) const { return (*this)(ids, segs, 1, max_lag); }
};

}  // namespace

namespace {
constexpr NameTable<MixingInterval, 3> kMixingIntervals{{{MixingInterval::chain, "chain"}, {MixingInterval::basic, "basic"}, {MixingInterval::percentile, "percentile"}}};
}  // namespace

MixingInterval parse_mixing_interval(const std::string& s) { return parse_name(kMixingIntervals, s, "--interval"); }

std::string to_string(MixingInterval i) { return name_of(kMixingIntervals, i); }

Vector stationary_distribution(const Matrix& P) {
  const Index n = P.rows();
  if (n == 0 || P.cols() != n) throw InputError("stationary_distribution: P must be square and non-empty");
  Matrix A = P.transpose() - Matrix::Identity(n, n);
  A.row(n - 1).setOnes();
  Vector b = Vector::Zero(n);
  b(n - 1) = 1.0;
  return A.fullPivLu().solve(b);
}

Vector exact_beta_finite_chain(const Matrix& P, int max_lag) {
  const Vector pi = stationary_distribution(P);
  Vector beta(max_lag);
  Matrix Pa = P;
  for (int a = 1; a <= max_lag; ++a) {
    double s = 0.0;
    for (Index x = 0; x < P.rows(); ++x) s += pi(x) * 0.5 * (Pa.row(x).transpose() - pi).cwiseAbs().sum();
    beta(a - 1) = s;
    Pa = Pa * P;
  }
  return beta;
}

double tv_normals(double m1, double s1, double m2, double s2) {
  if (!(s1 > 0 && s2 > 0)) throw InputError("tv_normals: standard deviations must be > 0");
  if (std::abs(s1 - s2) <= 1e-12 * std::max(s1, s2)) {
    const double x = 0.5 * (m1 + m2);
    return std::abs(normal_cdf((x - m1) / s1) - normal_cdf((x - m2) / s2));
  }
  // log f1 = log f2 ⇔ A x² + B x + C = 0.
  const double A = 1 / (2 * s2 * s2) - 1 / (2 * s1 * s1), B = m1 / (s1 * s1) - m2 / (s2 * s2);
  const double C = m2 * m2 / (2 * s2 * s2) - m1 * m1 / (2 * s1 * s1) + std::log(s2 / s1);
  const double disc = std::sqrt(std::max(0.0, B * B - 4 * A * C));
  double x1 = (-B - disc) / (2 * A), x2 = (-B + disc) / (2 * A);
  if (x1 > x2) std::swap(x1, x2);
  const double p1 = normal_cdf((x2 - m1) / s1) - normal_cdf((x1 - m1) / s1);
  const double p2 = normal_cdf((x2 - m2) / s2) - normal_cdf((x1 - m2) / s2);
  return std::abs(p1 - p2);
}

double exact_beta_gaussian_ar1(double phi, int lag) {
  if (!(std::abs(phi) < 1)) throw InputError("exact_beta_gaussian_ar1: |phi| must be < 1");
  if (lag < 1) throw InputError("exact_beta_gaussian_ar1: lag must be >= 1");
  const double rho = std::pow(phi, lag);
  if (rho == 0.0) return 0.0;
  const double s = std::sqrt(1 - rho * rho);
  auto f = [&](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi) * tv_normals(rho * x, s, 0.0, 1.0); };
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, -12.0, 12.0, 20, 1e-13);
}

Vector plugin_beta(const std::vector<long>& symbols, int max_lag, int memory) {
  if (memory < 1) throw InputError("plugin_beta: memory must be >= 1");
  long k = 0;
  const std::vector<long> ids = block_ids(symbols, memory, k);
  return betas(ids, k, {{0, static_cast<long>(symbols.size())}}, max_lag, memory);
}

RateFit fit_exponential_rate_over(const Vector& beta, const std::vector<int>& lags) {
  RateFit f;
  f.lags_used = static_cast<int>(lags.size());
  if (lags.empty()) return f;
  if (lags.size() == 1) {  // one point: through β̄₀ = 1
    f.beta0 = 1.0;
    f.beta1 = -std::log(beta(lags[0])) / (lags[0] + 1.0);
    return f;
  }
  const double n = static_cast<double>(lags.size());
  double sa = 0, sy = 0, saa = 0, say = 0;
  for (int i : lags) {
    const double a = i + 1.0, y = std::log(beta(i));
    sa += a;
    sy += y;
    saa += a * a;
    say += a * y;
  }
  const double slope = (n * say - sa * sy) / (n * saa - sa * sa);
  f.beta1 = -slope;
  f.beta0 = std::exp((sy - slope * sa) / n);
  return f;
}

RateFit fit_exponential_rate(const Vector& beta, double floor) {
  std::vector<int> lags;
  for (Index i = 0; i < beta.size(); ++i)
    if (beta(i) > 2 * floor && beta(i) > 0) lags.push_back(static_cast<int>(i));
  return fit_exponential_rate_over(beta, lags);
}

namespace {

// The resampled segment lists of the nonparametric bootstrap, one per replicate, drawn in order
// from one stream: with at least kMinPieces episodes, the episodes resampled with replacement
// (as many as there are); else moving blocks of max(10 (lag + d), n^{1/3}) steps, inside one
// segment each (a segment drawn in proportion to its length, the block uniformly inside it, a
// whole segment when shorter), until they hold n steps. One segment: the path's moving blocks.
std::vector<std::vector<Segment>> block_draws(const std::vector<Segment>& segs, long n, const MixingOptions& o) {
  Rng rng(o.seed);
  std::vector<std::vector<Segment>> draws(static_cast<size_t>(o.bootstrap));
  if (static_cast<long>(segs.size()) >= kMinPieces) {
    std::uniform_int_distribution<size_t> pick(0, segs.size() - 1);
    for (std::vector<Segment>& d : draws)
      for (size_t j = 0; j < segs.size(); ++j) d.push_back(segs[pick(rng)]);
    return draws;
  }
  const long len = std::min(n, std::max<long>(10L * (o.max_lag + o.memory), static_cast<long>(std::ceil(std::cbrt(static_cast<double>(n))))));
  if (segs.size() == 1) {
    const long blocks = (n + len - 1) / len;
    std::uniform_int_distribution<long> start(0, n - len);
    for (std::vector<Segment>& d : draws)
      for (long j = 0; j < blocks; ++j) d.push_back({start(rng), len});
    return draws;
  }
  std::vector<double> weights;
  for (const Segment& sg : segs) weights.push_back(static_cast<double>(sg.length));
  std::discrete_distribution<size_t> which(weights.begin(), weights.end());
  for (std::vector<Segment>& d : draws)
    for (long held = 0; held < n;) {
      const Segment& sg = segs[which(rng)];
      const long l = std::min(len, sg.length);
      const long at = sg.start + std::uniform_int_distribution<long>(0, sg.length - l)(rng);
      d.push_back({at, l});
      held += l;
    }
  return draws;
}

// Reports one more finished bootstrap replicate to o.progress (one call at a time).
class ReplicateCounter {
 public:
  explicit ReplicateCounter(const MixingOptions& o) : o_(o) {}
  void done() {
    if (!o_.progress) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    o_.progress(++done_, o_.bootstrap);
  }

 private:
  const MixingOptions& o_;
  std::mutex mutex_;
  long done_ = 0;
};

std::vector<Vector> block_replicates(const std::vector<long>& ids, const BetaFunctional& beta, const std::vector<Segment>& segs, long n,
                                     const MixingOptions& o) {
  // The draws are made first, in replicate order; the replicates then run in parallel into their
  // own slots, so the intervals do not depend on --threads.
  const std::vector<std::vector<Segment>> draws = block_draws(segs, n, o);
  std::vector<Vector> bbs(draws.size());
  ReplicateCounter counter(o);
  parallel_for(o.bootstrap, [&](long b) {
    bbs[static_cast<size_t>(b)] = beta(ids, draws[static_cast<size_t>(b)], o.max_lag);
    counter.done();
  });
  return bbs;
}

// The fitted chain of the block ids: P̂(u, v) = the frequency of id v after id u within a segment
// (an id never left moves to the path's marginal). Empty when its stationary law is not a
// distribution (P̂ reducible).
struct FittedChain {
  Matrix P;
  Vector pi;
};

FittedChain fit_block_chain(const std::vector<long>& ids, long num_ids, const std::vector<Segment>& segs, int d) {
  FittedChain c{Matrix::Zero(num_ids, num_ids), Vector()};
  Vector marginal = Vector::Zero(num_ids);
  for (const Segment& sg : segs) {
    const long end = sg.start + sg.length;
    for (long s = sg.start; s + d <= end; ++s) marginal(ids[static_cast<size_t>(s)]) += 1;
    for (long s = sg.start; s + d < end; ++s) c.P(ids[static_cast<size_t>(s)], ids[static_cast<size_t>(s + 1)]) += 1;
  }
  marginal /= marginal.sum();
  for (Index u = 0; u < num_ids; ++u) {
    const double r = c.P.row(u).sum();
    if (r > 0) c.P.row(u) /= r;
    else c.P.row(u) = marginal.transpose();
  }
  c.pi = stationary_distribution(c.P);
  if (!c.pi.allFinite() || c.pi.minCoeff() < -1e-9) return {};
  c.pi = c.pi.cwiseMax(0.0) / c.pi.cwiseMax(0.0).sum();
  return c;
}

// The parametric bootstrap from the fitted chain: for each segment of the data, a path of its
// length − d + 1 block ids from P̂, started from its stationary law (the world of Assumption 4.2;
// whether the data's episodes start there is the stationarity test's question), each replicate
// estimated as the data were.
std::vector<Vector> chain_replicates(const FittedChain& c, const BetaFunctional& beta, const std::vector<Segment>& segs, long n,
                                     const MixingOptions& o) {
  Rng rng(o.seed);
  std::vector<std::uint64_t> seeds(static_cast<size_t>(o.bootstrap));
  for (std::uint64_t& s : seeds) s = rng();
  std::vector<std::discrete_distribution<long>> rows;
  for (Index u = 0; u < c.P.rows(); ++u) {
    const Vector row = c.P.row(u).transpose();
    rows.emplace_back(row.data(), row.data() + row.size());
  }
  const std::discrete_distribution<long> first(c.pi.data(), c.pi.data() + c.pi.size());
  std::vector<Vector> bbs(seeds.size());
  ReplicateCounter counter(o);
  parallel_for(o.bootstrap, [&](long b) {
    Rng r(seeds[static_cast<size_t>(b)]);
    std::vector<std::discrete_distribution<long>> row = rows;  // a distribution's state is per replicate
    std::discrete_distribution<long> start = first;
    std::vector<long> path(static_cast<size_t>(n), 0);
    for (const Segment& sg : segs) {
      const long m = sg.length - o.memory + 1;
      if (m < 1) continue;
      path[static_cast<size_t>(sg.start)] = start(r);
      for (long t = sg.start + 1; t < sg.start + m; ++t)
        path[static_cast<size_t>(t)] = row[static_cast<size_t>(path[static_cast<size_t>(t - 1)])](r);
    }
    bbs[static_cast<size_t>(b)] = beta(path, segs, o.max_lag);
    counter.done();
  });
  return bbs;
}

// The descriptive fit on the bias-corrected β̃(a) over the lags whose interval excludes 0, and its
// interval: each replicate corrected by the same per-lag bias (mean β̂* − β_world) and fitted over
// the same lags, against the fit of β_world (basic), or the replicates' fits' quantiles (percentile).
// A replicate with a corrected value ≤ 0 at a used lag has no log and is left out.
void corrected_fit(const std::vector<Vector>& bbs, const Vector& world, const MixingOptions& o, MixingEstimate& est) {
  std::vector<int> used;
  for (int a = 0; a < o.max_lag; ++a)
    if (est.ci_low(a) > 0 && est.beta_corrected(a) > 0) used.push_back(a);
  est.fit = fit_exponential_rate_over(est.beta_corrected, used);
  if (used.empty()) return;
  const Vector bias = est.beta - est.beta_corrected;  // mean β̂* − β_world (exact where β̃ was not clamped: every used lag)
  std::vector<double> rates;
  for (const Vector& bb : bbs) {
    const Vector c = bb - bias;
    if (std::all_of(used.begin(), used.end(), [&c](int a) { return c(a) > 0; })) rates.push_back(fit_exponential_rate_over(c, used).beta1);
  }
  if (rates.empty()) return;
  const double lo = 0.5 * (1 - o.level), hi = 1 - lo;
  if (o.interval == MixingInterval::percentile) {
    est.beta1_low = quantile(rates, lo), est.beta1_high = quantile(rates, hi);
    return;
  }
  const double w = std::all_of(used.begin(), used.end(), [&world](int a) { return world(a) > 0; })
                       ? fit_exponential_rate_over(world, used).beta1 : est.fit.beta1;
  est.beta1_low = est.fit.beta1 - (quantile(rates, hi) - w);
  est.beta1_high = est.fit.beta1 - (quantile(rates, lo) - w);
}

// The intervals of β̂(a) and β̄₁ from the replicates; `world[a]`: β(a) of the law the replicates
// are drawn from (the fitted chain's exact β; the empirical law's β̂ for the block bootstrap).
void intervals_of(const std::vector<Vector>& bbs, const Vector& world, const MixingOptions& o, MixingEstimate& est) {
  std::vector<std::vector<double>> reps(static_cast<size_t>(o.max_lag));
  for (const Vector& bb : bbs)
    for (int a = 0; a < o.max_lag; ++a) reps[static_cast<size_t>(a)].push_back(bb(a));
  const double lo = 0.5 * (1 - o.level), hi = 1 - lo;
  for (int a = 0; a < o.max_lag; ++a) {
    const std::vector<double>& r = reps[static_cast<size_t>(a)];
    const double qlo = quantile(r, lo), qhi = quantile(r, hi), b = est.beta(a);
    double mean = 0.0;
    for (double x : r) mean += x / static_cast<double>(r.size());
    est.beta_corrected(a) = std::clamp(b - (mean - world(a)), 0.0, 1.0);
    if (o.interval == MixingInterval::percentile) {
      est.ci_low(a) = qlo, est.ci_high(a) = qhi;
    } else {  // basic: β̂ − (β̂* − β_world) has the law of β̂ − β
      est.ci_low(a) = std::max(0.0, b - (qhi - world(a)));
      est.ci_high(a) = std::max(0.0, b - (qlo - world(a)));
    }
  }
  corrected_fit(bbs, world, o, est);
  if (o.test_rate) est.rate_test = test_mixing_rate(bbs, world, est.beta, *o.test_rate, o.level);
}

// The fitted chain's exact value of the estimator's target: β of its fine ids, extrapolated with β
// of the same chain seen through the merging (mixing_symbols.h), at the lags a + d − 1 of blocks.
Vector chain_world(const FittedChain& c, const BetaFunctional& beta, const MixingOptions& o) {
  const Vector fine = exact_beta_finite_chain(c.P, o.max_lag + o.memory - 1).tail(o.max_lag);
  if (beta.step == 0.0) return fine;
  const Vector coarse = exact_beta_merged(c.P, beta.merge, beta.coarse_ids, o.max_lag + o.memory - 1).tail(o.max_lag);
  return extrapolate_beta(fine, coarse, beta.step);
}

void bootstrap_intervals(const std::vector<long>& ids, const BetaFunctional& beta, const std::vector<Segment>& segs, long n,
                         const MixingOptions& o, MixingEstimate& est) {
  if (o.interval == MixingInterval::chain && beta.fine_ids <= kMaxChainStates) {
    if (const FittedChain c = fit_block_chain(ids, beta.fine_ids, segs, o.memory); c.P.size() > 0) {
      est.interval = MixingInterval::chain;
      return intervals_of(chain_replicates(c, beta, segs, n, o), chain_world(c, beta, o), o, est);
    }
  }
  est.interval = o.interval == MixingInterval::percentile ? MixingInterval::percentile : MixingInterval::basic;
  intervals_of(block_replicates(ids, beta, segs, n, o), est.beta, o, est);
}

// The episodes' segments: maximal runs of equal labels; no labels, one segment.
std::vector<Segment> segments_of(const std::vector<long>& episodes, long n) {
  if (episodes.empty()) return {{0, n}};
  if (static_cast<long>(episodes.size()) != n)
    throw InputError("mixing: " + std::to_string(episodes.size()) + " episode labels for a path of " + std::to_string(n) + " steps");
  std::vector<Segment> segs;
  for (long t = 0; t < n; ++t)
    if (t == 0 || episodes[static_cast<size_t>(t)] != episodes[static_cast<size_t>(t - 1)]) segs.push_back({t, 1});
    else ++segs.back().length;
  return segs;
}

}  // namespace

MixingEstimate estimate_mixing(const Eigen::Ref<const Matrix>& path, const MixingOptions& o, const std::vector<long>& episodes) {
  const long n = static_cast<long>(path.rows());
  const int D = static_cast<int>(path.cols());
  if (n == 0 || D == 0) throw InputError("mixing: the path is empty");
  if (!path.allFinite()) throw InputError("mixing: the path has a NaN or infinite value");
  require_option(o.max_lag >= 1, "max_lag", o.max_lag, ">= 1");
  require_option(o.memory >= 1, "memory", o.memory, ">= 1");
  require_option(o.bins >= 0, "bins", o.bins, ">= 0 (0: the rule)");
  require_option(o.bootstrap >= 0, "bootstrap", o.bootstrap, ">= 0");
  require_option(o.level > 0 && o.level < 1, "level", o.level, "in (0, 1)");
  if (n < 4L * (o.max_lag + o.memory))
    throw InputError("mixing: the path has " + std::to_string(n) + " steps, too few for lag " + std::to_string(o.max_lag));
  const std::vector<Segment> segs = segments_of(episodes, n);
  long longest = 0;
  for (const Segment& sg : segs) longest = std::max(longest, sg.length);
  if (longest < o.max_lag + 2L * o.memory)
    throw InputError("mixing: no episode has more than " + std::to_string(longest) + " steps, too few for a pair at lag " +
                     std::to_string(o.max_lag) + " within one (--max-lag)");
  MixingEstimate est;
  est.segments = static_cast<long>(segs.size());
  require_option(o.order > 0, "order", o.order, "> 0");
  const PathSymbols symbols = symbolise_path(path, o.memory, o.bins, o.real, o.order, o.finite_max_values);
  est.finite = symbols.real_columns == 0;
  est.bins = symbols.bins;
  est.real = o.real;
  est.extrapolated = symbols.step > 0;
  BetaFunctional beta;
  beta.memory = o.memory;
  beta.step = symbols.step;
  const std::vector<long> ids = block_ids(symbols.fine, o.memory, beta.fine_ids);
  const std::vector<long> coarse_ids = block_ids(symbols.coarse, o.memory, beta.coarse_ids);
  beta.merge.assign(static_cast<size_t>(beta.fine_ids), 0);
  for (size_t s = 0; s + static_cast<size_t>(o.memory) <= ids.size(); ++s) beta.merge[static_cast<size_t>(ids[s])] = coarse_ids[s];
  est.beta = beta(ids, segs, o.max_lag);
  est.stationarity = test_stationarity(symbols.fine, segs, o.stationarity_flips, o.seed ^ 0x5eed5eedULL);
  for (int a = 1; a <= o.max_lag; ++a) est.lags.push_back(a);
  // Noise floor: the estimator on blocks n/2 apart, i.e. nearly independent pairs.
  est.noise_floor = beta(ids, {{0, n}}, static_cast<int>(n / 2), 1)(0);
  est.fit = fit_exponential_rate(est.beta, est.noise_floor);
  est.ci_low = est.ci_high = est.beta_corrected = Vector::Constant(o.max_lag, std::nan(""));
  est.beta1_low = est.beta1_high = std::nan("");
  if (o.bootstrap > 0) bootstrap_intervals(ids, beta, segs, n, o, est);
  return est;
}

}  // namespace apibrm::theory
