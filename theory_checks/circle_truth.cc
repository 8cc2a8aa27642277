#include "theory_checks/circle_truth.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/parallel.h"
#include "core/trig_series.h"

namespace apibrm::theory {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

void check_distribution(const Vector& p, int actions, const char* what) {
  if (p.size() != actions || (p.array() < 0.0).any() || std::abs(p.sum() - 1.0) > 1e-12)
    throw std::invalid_argument(std::string("CircleTruth: ") + what + " is not a distribution over the actions");
}

CircleFunction zeros(int actions, long L) {
  return {std::vector<std::vector<Complex>>(static_cast<size_t>(actions), std::vector<Complex>(static_cast<size_t>(L) + 1)), {}};
}

Complex coefficient(const CircleFunction& f, int a, long j) {
  return j <= f.frequencies() ? f.c[static_cast<size_t>(a)][static_cast<size_t>(j)] : Complex{};
}
}  // namespace

double CircleFunction::tail(const Vector& nu) const {
  double t = 0.0;
  for (size_t a = 0; a < tail2.size(); ++a) t += nu(static_cast<Index>(a)) * tail2[a];
  return t;
}

double CircleFunction::value(double x, Action a) const {
  const std::vector<Complex>& ca = c[static_cast<size_t>(a)];
  const long L = frequencies();
  std::vector<double> cos_part(static_cast<size_t>(L)), sin_part(static_cast<size_t>(L));
  for (long j = 1; j <= L; ++j) {
    cos_part[static_cast<size_t>(j - 1)] = 2.0 * ca[static_cast<size_t>(j)].real();
    sin_part[static_cast<size_t>(j - 1)] = -2.0 * ca[static_cast<size_t>(j)].imag();
  }
  return ca[0].real() + trig_series(cos_part.data(), sin_part.data(), L, x);
}

CircleTruth::CircleTruth(const Circle& domain, Vector policy, Vector behaviour)
    : domain_(domain), p_(std::move(policy)), nu_(std::move(behaviour)) {
  check_distribution(p_, domain.num_actions(), "the policy");
  check_distribution(nu_, domain.num_actions(), "the behaviour");
}

Complex circle_multiplier(const Circle& domain, Action a, long j) {
  const double jd = static_cast<double>(j), sigma = domain.options().noise;
  const double phase = kTwoPi * jd * domain.drift_of(a);
  return std::polar(std::exp(-0.5 * kTwoPi * kTwoPi * sigma * sigma * jd * jd), phase);
}

CircleFunction CircleTruth::reward() const {
  const int na = domain_.num_actions();
  const long J = domain_.options().reward_terms;
  CircleFunction r = zeros(na, J);
  for (int a = 0; a < na; ++a)
    for (long j = 1; j <= J; ++j) {
      const size_t k = static_cast<size_t>(j - 1);
      r.c[static_cast<size_t>(a)][static_cast<size_t>(j)] = 0.5 * Complex(domain_.cos_coefficients(a)[k], -domain_.sin_coefficients(a)[k]);
    }
  return r;
}

CircleFunction CircleTruth::q_pi() const {
  CircleFunction q = reward();
  const int na = domain_.num_actions();
  const double gamma = domain_.discount();
  for (long j = 0; j <= q.frequencies(); ++j) {
    Complex pr{}, pm{};
    for (int a = 0; a < na; ++a) {
      pr += p_(a) * q.c[static_cast<size_t>(a)][static_cast<size_t>(j)];
      pm += p_(a) * multiplier(a, j);
    }
    const Complex s = pr / (1.0 - gamma * pm);
    for (int a = 0; a < na; ++a) q.c[static_cast<size_t>(a)][static_cast<size_t>(j)] += gamma * multiplier(a, j) * s;
  }
  return q;
}

CircleFunction CircleTruth::bellman_image(const CircleFunction& f) const {
  const int na = domain_.num_actions();
  const long L = std::max(f.frequencies(), static_cast<long>(domain_.options().reward_terms));
  const CircleFunction r = reward();
  CircleFunction out = zeros(na, L);
  for (long j = 0; j <= L; ++j) {
    Complex pf{};
    for (int a = 0; a < na; ++a) pf += p_(a) * coefficient(f, a, j);
    for (int a = 0; a < na; ++a)
      out.c[static_cast<size_t>(a)][static_cast<size_t>(j)] = coefficient(r, a, j) + domain_.discount() * multiplier(a, j) * pf;
  }
  // Beyond L the image is γ m_{a,j} Σ_b p_b c_b(j) (the reward has no frequency there), so
  // |.|² ≤ γ² |m_{a,j}|² Σ_b p_b |c_b(j)|² (Jensen) with |m_{a,j}| ≤ e^{−2π²σ²(L+1)²}.
  if (!f.tail2.empty()) {
    const double sigma = domain_.options().noise, m = std::exp(-0.5 * kTwoPi * kTwoPi * sigma * sigma * double(L + 1) * double(L + 1));
    double pt = 0.0;
    for (int a = 0; a < na; ++a) pt += p_(a) * f.tail2[static_cast<size_t>(a)];
    out.tail2.assign(static_cast<size_t>(na), domain_.discount() * domain_.discount() * m * m * pt);
  }
  return out;
}

namespace {

// ½ ∫ |f(y) − 1| dy for the density f of Fourier coefficients coef(j), j = 1..L (f(0) = 1), by the
// trapezoid rule on `quadrature` points.
double tv_from_uniform(const std::vector<Complex>& coef, long L, int quadrature) {
  std::vector<double> cp(static_cast<size_t>(L)), sp(static_cast<size_t>(L));
  for (long j = 1; j <= L; ++j) {
    cp[static_cast<size_t>(j - 1)] = 2.0 * coef[static_cast<size_t>(j)].real();
    sp[static_cast<size_t>(j - 1)] = 2.0 * coef[static_cast<size_t>(j)].imag();  // the density at y: conj(coefficient) e^{2πijy}
  }
  double tv = 0.0;
  for (int i = 0; i < quadrature; ++i) tv += std::abs(trig_series(cp.data(), sp.data(), L, static_cast<double>(i) / quadrature));
  return 0.5 * tv / quadrature;
}

}  // namespace

// The frequencies kept: |coefficient j| ≤ e^{−2π²σ²j² lag}, so those beyond e^{−40} of it are left out.
long CircleTruth::beta_frequencies(long lag, int quadrature) const {
  if (lag < 1 || quadrature < 64) throw std::invalid_argument("CircleTruth::beta: lag >= 1 and quadrature >= 64");
  const double sigma = domain_.options().noise;
  return std::min<long>(quadrature / 4, 1 + static_cast<long>(std::sqrt(40.0 / (0.5 * kTwoPi * kTwoPi * sigma * sigma * lag))));
}

std::vector<Complex> CircleTruth::mean_multipliers(long L) const {
  std::vector<Complex> mu(static_cast<size_t>(L) + 1);
  for (long j = 0; j <= L; ++j)
    for (int a = 0; a < domain_.num_actions(); ++a) mu[static_cast<size_t>(j)] += nu_(a) * multiplier(a, j);
  return mu;
}

double CircleTruth::beta(long lag, int quadrature) const {
  const long L = beta_frequencies(lag, quadrature);
  const std::vector<Complex> mu = mean_multipliers(L);
  double beta = 0.0;
  std::vector<Complex> coef(static_cast<size_t>(L) + 1);
  for (int a0 = 0; a0 < domain_.num_actions(); ++a0) {
    for (long j = 1; j <= L; ++j) coef[static_cast<size_t>(j)] = multiplier(a0, j) * std::pow(mu[static_cast<size_t>(j)], static_cast<double>(lag - 1));
    beta += nu_(a0) * tv_from_uniform(coef, L, quadrature);
  }
  return std::min(1.0, beta);
}

double CircleTruth::position_beta(long lag, int quadrature) const {
  const long L = beta_frequencies(lag, quadrature);
  std::vector<Complex> coef = mean_multipliers(L);
  for (Complex& c : coef) c = std::pow(c, static_cast<double>(lag));
  return std::min(1.0, tv_from_uniform(coef, L, quadrature));
}

Matrix on_grid(const CircleFunction& f, int N) {
  const long L = f.frequencies();
  if (N < 2 || (N & (N - 1)) != 0 || 2 * L >= N) throw std::invalid_argument("on_grid: N must be a power of two > 2 L");
  Matrix out(N, static_cast<Index>(f.c.size()));
  thread_local Eigen::FFT<double> fft;  // its plans kept per thread
  for (size_t a = 0; a < f.c.size(); ++a) {
    std::vector<Complex> spec(static_cast<size_t>(N));
    for (long j = 0; j <= L; ++j) {
      spec[static_cast<size_t>(j)] = f.c[a][static_cast<size_t>(j)];
      if (j > 0) spec[static_cast<size_t>(N - j)] = std::conj(f.c[a][static_cast<size_t>(j)]);
    }
    std::vector<Complex> values;
    fft.inv(values, spec);  // (1/N) Σ_j spec_j e^{2πijk/N}
    for (int k = 0; k < N; ++k) out(k, static_cast<Index>(a)) = static_cast<double>(N) * values[static_cast<size_t>(k)].real();
  }
  return out;
}

double distance2(const CircleFunction& f, const CircleFunction& g, const Vector& nu) {
  const long L = std::max(f.frequencies(), g.frequencies());
  double s = 0.0;
  for (Index a = 0; a < nu.size(); ++a) {
    double sa = std::norm(coefficient(f, static_cast<int>(a), 0) - coefficient(g, static_cast<int>(a), 0));
    for (long j = 1; j <= L; ++j) sa += 2.0 * std::norm(coefficient(f, static_cast<int>(a), j) - coefficient(g, static_cast<int>(a), j));
    s += nu(a) * sa;
  }
  const double tail = std::sqrt(f.tail(nu)) + std::sqrt(g.tail(nu));  // ‖(f − g)_tail‖ ≤ ‖f_tail‖ + ‖g_tail‖
  return s + tail * tail;
}

double rkhs_norm2(const CircleFunction& f, double b) {
  double s = 0.0;
  for (const auto& ca : f.c) {
    s += std::norm(ca[0]);
    for (size_t j = 1; j < ca.size(); ++j) s += 2.0 * std::pow(static_cast<double>(j), b) * std::norm(ca[j]);
  }
  return s;
}

}  // namespace apibrm::theory

namespace apibrm::theory {

namespace {
// The action of point u of Q̂'s expansion (−1: its action part is no ψ(a)).
std::vector<int> point_actions(const Matrix& points, const StateActionMap& map) {
  std::vector<int> act(static_cast<size_t>(points.rows()), -1);
  const int fd = map.state_dim();
  for (Index u = 0; u < points.rows(); ++u)
    for (int a = 0; a < map.num_actions() && act[static_cast<size_t>(u)] < 0; ++a)
      if (points.row(u).segment(fd, map.action_dim()).transpose() == map.action_part(a)) act[static_cast<size_t>(u)] = a;
  return act;
}
// Σ_{u,v ∈ a, observed} α_u α_v (k_{2b}(x_u − x_v) − 1) per action, in fixed row blocks each summed
// with Kahan's compensation and combined in block order (the same bits on any thread count).
std::vector<double> full_sums(const KernelQFunction& q, const StateActionMap& map, const std::vector<int>& act, double b) {
  const PeriodicKernel k2b(2.0 * b, 1);
  const int na = map.num_actions();
  std::vector<std::vector<std::pair<double, double>>> pts(static_cast<size_t>(na));  // (x, α) of observed points
  for (Index u = 0; u < q.points().rows(); ++u)
    if (q.alpha()(u) != 0.0 && (!map.law_points() || q.points()(u, map.dim() - 1) == 0.0))
      pts[static_cast<size_t>(act[static_cast<size_t>(u)])].push_back({q.points()(u, 0), q.alpha()(u)});
  std::vector<double> out(static_cast<size_t>(na), 0.0);
  for (int a = 0; a < na; ++a) {
    const auto& p = pts[static_cast<size_t>(a)];
    const long blocks = (static_cast<long>(p.size()) + 255) / 256;
    std::vector<double> part(static_cast<size_t>(blocks), 0.0);
    parallel_for(blocks, [&](long blk) {
      double sum = 0.0, comp = 0.0;
      for (size_t u = static_cast<size_t>(blk) * 256; u < std::min(p.size(), static_cast<size_t>(blk + 1) * 256); ++u)
        for (size_t v = 0; v <= u; ++v) {
          const double term = (u == v ? 1.0 : 2.0) * p[u].second * p[v].second * (k2b(p[u].first - p[v].first) - 1.0) - comp;
          const double t = sum + term;
          comp = (t - sum) - term;
          sum = t;
        }
      part[static_cast<size_t>(blk)] = sum;
    });
    for (double x : part) out[static_cast<size_t>(a)] += x;
  }
  return out;
}

// tail2 of fourier_of in closed form: the observed points' exact tail (full − head, with the head
// 2 Σ_{j≤L} j^{−2b} |S_j|² of their own coefficients), and the law points' bound, combined by the
// triangle inequality.
std::vector<double> exact_tails(const KernelQFunction& q, const StateActionMap& map, const std::vector<int>& act, const CircleFunction& obs,
                                double b, double v) {
  const long L = obs.frequencies();
  const int na = map.num_actions();
  std::vector<double> law_mass(static_cast<size_t>(na), 0.0);
  for (Index u = 0; u < q.points().rows(); ++u)
    if (map.law_points() && q.points()(u, map.dim() - 1) != 0.0) law_mass[static_cast<size_t>(act[static_cast<size_t>(u)])] += std::abs(q.alpha()(u));
  const std::vector<double> full = full_sums(q, map, act, b);
  double law_tail = 0.0;  // Σ_{j>L} j^{−2b} e^{−4π²vj²}, summed until its terms underflow
  for (long j = L + 1; v > 0.0 && j <= L + 1000000; ++j) {
    const double jd = static_cast<double>(j), t = std::pow(jd, -2.0 * b) * std::exp(-kTwoPi * kTwoPi * v * jd * jd);
    law_tail += t;
    if (t < 1e-300) break;
  }
  std::vector<double> tail(static_cast<size_t>(na));
  for (int a = 0; a < na; ++a) {
    double head = 0.0;  // obs holds j^{−b} S_j: |.|² = j^{−2b} |S_j|²
    for (long j = 1; j <= L; ++j) head += 2.0 * std::norm(obs.c[static_cast<size_t>(a)][static_cast<size_t>(j)]);
    const double exact = std::max(0.0, full[static_cast<size_t>(a)] - head);
    const double law = 2.0 * law_mass[static_cast<size_t>(a)] * law_mass[static_cast<size_t>(a)] * law_tail;
    tail[static_cast<size_t>(a)] = std::pow(std::sqrt(exact) + std::sqrt(law), 2);
  }
  return tail;
}
}  // namespace

CircleFunction fourier_of(const KernelQFunction& q, const StateActionMap& map, long L) {
  const StateActionPeriodic* k = q.kernel().periodic();
  if (k == nullptr || k->state_dim() != 1) throw std::invalid_argument("fourier_of: Q-hat is not on the periodic kernel of the circle");
  const PeriodicKernel& kb = k->periodic();
  if (!kb.closed_form()) L = std::min<long>(L, kb.terms());  // the truncated kernel has no higher frequency
  const std::vector<int> act = point_actions(q.points(), map);
  const int na = map.num_actions();
  CircleFunction f = zeros(na, L), obs = zeros(na, kb.closed_form() ? L : 0);  // obs: the observed points' part
  for (Index u = 0; u < q.points().rows(); ++u) {
    const int a = act[static_cast<size_t>(u)];
    if (a < 0) throw std::invalid_argument("fourier_of: a point of Q-hat has no action");
    f.c[static_cast<size_t>(a)][0] += q.alpha()(u);
  }
  for (int a = 0; a < na; ++a) f.c[static_cast<size_t>(a)][0] += q.bias();
  // c_a(j) = Σ_{u: a_u = a} α_u j^{−b} e^{−2πij x_u}, in blocks of kTrigReseed frequencies (each block
  // sums over the points in order: the same bits on any number of threads).
  const long blocks = (L + kTrigReseed - 1) / kTrigReseed;
  parallel_for(blocks, [&](long blk) {
    const long j0 = 1 + blk * kTrigReseed, j1 = std::min(L, j0 + kTrigReseed - 1);
    for (Index u = 0; u < q.points().rows(); ++u) {
      const double x = q.points()(u, 0), alpha = q.alpha()(u);
      const Complex step = std::polar(1.0, -kTwoPi * (x - std::floor(x)));
      const double t = static_cast<double>(j0) * x;
      Complex e = std::polar(1.0, -kTwoPi * (t - std::floor(t)));
      std::vector<Complex>& ca = f.c[static_cast<size_t>(act[static_cast<size_t>(u)])];
      const double m = map.law_points() ? q.points()(u, map.dim() - 1) : 0.0;
      if (m == 0.0) {
        if (obs.frequencies() == 0) {
          for (long j = j0; j <= j1; ++j, e *= step) ca[static_cast<size_t>(j)] += alpha * e;
          continue;
        }
        std::vector<Complex>& oa = obs.c[static_cast<size_t>(act[static_cast<size_t>(u)])];
        for (long j = j0; j <= j1; ++j, e *= step) {
          ca[static_cast<size_t>(j)] += alpha * e;
          oa[static_cast<size_t>(j)] += alpha * e;
        }
        continue;
      }
      // a law point: its embedding's coefficients carry E e^{−2πijξ} = e^{−c j²}, c = 2π² v m, by
      // g_{j+1} = g_j r_j, r_j = e^{−c(2j+1)}, r_{j+1} = r_j e^{−2c} (reseeded every block)
      const double c = 0.5 * kTwoPi * kTwoPi * k->law_variance() * m, jd = static_cast<double>(j0);
      double g = std::exp(-c * jd * jd), r = std::exp(-c * (2.0 * jd + 1.0));
      const double r2 = std::exp(-2.0 * c);
      for (long j = j0; j <= j1 && g > 0.0; ++j, e *= step, g *= r, r *= r2) ca[static_cast<size_t>(j)] += alpha * g * e;
    }
  });
  for (CircleFunction* g : {&f, &obs})
    for (auto& ca : g->c)
      for (long j = 1; j <= g->frequencies(); ++j) ca[static_cast<size_t>(j)] *= std::pow(static_cast<double>(j), -kb.b());
  if (kb.closed_form()) f.tail2 = exact_tails(q, map, act, obs, kb.b(), k->law_variance());
  return f;
}

}  // namespace apibrm::theory

namespace apibrm::theory {

namespace {
// The state density of ρ and of its images, by coefficients c(j) = E e^{−2πijX}, j = 0..L.
std::vector<Complex> initial_coefficients(const Circle& domain, long L) {
  const double kappa = domain.options().init_concentration, mean = domain.options().init_mean;
  if (kappa > 500.0) throw std::invalid_argument("circle concentrability: domain.init_concentration <= 500 (the Bessel functions)");
  std::vector<Complex> c(static_cast<size_t>(L) + 1);
  const double i0 = kappa > 0.0 ? std::cyl_bessel_i(0.0, kappa) : 1.0;
  for (long j = 0; j <= L; ++j) {
    const double ratio = kappa > 0.0 ? std::cyl_bessel_i(static_cast<double>(j), kappa) / i0 : (j == 0 ? 1.0 : 0.0);
    c[static_cast<size_t>(j)] = std::polar(ratio, -kTwoPi * static_cast<double>(j) * mean);
  }
  return c;
}

void step_coefficients(const Circle& domain, const Vector& p, std::vector<Complex>& c) {
  for (size_t j = 0; j < c.size(); ++j) {
    Complex mu{};
    for (Index a = 0; a < p.size(); ++a) mu += p(a) * std::conj(circle_multiplier(domain, static_cast<Action>(a), static_cast<long>(j)));
    c[j] *= mu;
  }
}

// The density Σ_j c(j) e^{2πijx} at the grid points: a one-action CircleFunction's values.
Vector density(const std::vector<Complex>& c, int N) {
  const CircleFunction f{{c}, {}};
  Vector out(N);
  for (int i = 0; i < N; ++i) out(i) = f.value(static_cast<double>(i) / N, 0);
  return out;
}
}  // namespace

namespace {
// ν's state law by its coefficients j = 0..L: the mean of the episode's step laws.
std::vector<Complex> data_coefficients(const Circle& domain, int steps, long L) {
  const Vector uniform = Vector::Constant(domain.num_actions(), 1.0 / domain.num_actions());
  std::vector<Complex> g = initial_coefficients(domain, L), nu(g.size());
  for (int t = 0; t < steps; ++t) {
    for (size_t j = 0; j < g.size(); ++j) nu[j] += g[j] / static_cast<double>(steps);
    step_coefficients(domain, uniform, g);
  }
  return nu;
}
}  // namespace

Vector circle_initial_weights(const Circle& domain, int N) {
  if (N < 64) throw std::invalid_argument("circle_initial_weights: N >= 64");
  const double kappa = domain.options().init_concentration, mean = domain.options().init_mean;
  Vector w(N);
  for (int i = 0; i < N; ++i) w(i) = kappa == 0.0 ? 1.0 : std::exp(kappa * (std::cos(kTwoPi * (static_cast<double>(i) / N - mean)) - 1.0));
  return w / w.sum();
}

Vector circle_data_weights(const Circle& domain, int steps, int N) {
  if (N < 64 || steps < 1) throw std::invalid_argument("circle_data_weights: N >= 64, steps >= 1");
  const Vector g = density(data_coefficients(domain, steps, N / 4), N);
  return g / g.sum();
}

double circle_concentrability(const Circle& domain, const Vector& policy, long m, int steps, int quadrature) {
  if (m < 0 || steps < 1 || quadrature < 256) throw std::invalid_argument("circle_concentrability: m >= 0, steps >= 1, quadrature >= 256");
  const int na = domain.num_actions();
  check_distribution(policy, na, "the policy");
  const long L = quadrature / 4;
  const std::vector<Complex> nu = data_coefficients(domain, steps, L);
  std::vector<Complex> f = initial_coefficients(domain, L);
  for (long k = 0; k < m; ++k) step_coefficients(domain, policy, f);
  const Vector fx = density(f, quadrature), gx = density(nu, quadrature);
  if (gx.minCoeff() <= 0.0) return std::numeric_limits<double>::infinity();  // ν has no mass there (within rounding)
  const double integral = (fx.array().square() / gx.array()).mean();
  return std::sqrt(static_cast<double>(na) * policy.squaredNorm() * integral);
}

}  // namespace apibrm::theory
