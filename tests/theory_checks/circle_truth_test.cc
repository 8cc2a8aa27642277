// The exact truth of the circle testbed (theory_checks/circle_truth.h, circle_grid.h): Q^π from its
// Fourier blocks against value iteration on a grid and against Monte-Carlo rollouts, β against an
// independent computation and against simulation, Q̂'s Fourier form against Q̂ itself, and the
// exact Bellman residual against its grid quadrature; for the defaults and for other parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include "core/kernels/base_kernel.h"
#include "core/rl/q_function.h"
#include "theory_checks/circle_grid.h"
#include "theory_checks/circle_truth.h"

namespace apibrm::theory {
namespace {

Circle::Options other_options() {
  Circle::Options o;
  o.actions = 4;
  o.drift = 0.2;
  o.noise = 0.1;
  o.reward_decay = 1.5;
  o.reward_terms = 50;
  o.reward_seed = 7;
  o.gamma = 0.8;
  return o;
}

Vector uniform(int n) { return Vector::Constant(n, 1.0 / n); }

TEST(CircleTruth, QPiIsTheFixedPointAndEqualsValueIterationOnAGrid) {
  for (const Circle::Options& o : {Circle::Options{}, other_options()}) {
    const Circle circle(o);
    const int na = circle.num_actions();
    Vector action1 = Vector::Zero(na);
    action1(1) = 1.0;
    for (const Vector& p : {uniform(na), action1}) {
      const CircleTruth truth(circle, p, uniform(na));
      const CircleFunction q = truth.q_pi();
      EXPECT_LT(distance2(truth.bellman_image(q), q, uniform(na)), 1e-26);
      const CircleGrid grid(circle, 4096);
      const Matrix vi = grid.q_of_policy(p.transpose().replicate(4096, 1), 1e-13);
      double worst = 0.0;
      for (int i = 0; i < 4096; i += 7)
        for (int a = 0; a < na; ++a) worst = std::max(worst, std::abs(vi(i, a) - q.value(grid.x(i), a)));
      EXPECT_LT(worst, 1e-8) << "actions " << na;
    }
  }
}

TEST(CircleTruth, QPiEqualsMonteCarloRollouts) {
  Circle::Options o = other_options();
  const Circle circle(o);
  const Vector p = uniform(circle.num_actions());
  const CircleFunction q = CircleTruth(circle, p, p).q_pi();
  Rng rng(11);
  std::uniform_int_distribution<int> pick(0, circle.num_actions() - 1);
  const int runs = 4000, horizon = 160;  // γ^160 = 0.8^160 ≈ 3e-16
  for (const auto& [x0, a0] : {std::pair{0.3, 1}, {0.85, 3}}) {
    double sum = 0.0, sum2 = 0.0;
    for (int r = 0; r < runs; ++r) {
      State s = State::Constant(1, x0);
      double g = 0.0, disc = 1.0;
      for (int t = 0; t < horizon; ++t) {
        const StepResult step = circle.transition(s, t == 0 ? a0 : pick(rng), rng);
        g += disc * step.reward;
        disc *= o.gamma;
        s = step.next_state;
      }
      sum += g;
      sum2 += g * g;
    }
    const double mean = sum / runs, se = std::sqrt((sum2 / runs - mean * mean) / runs);
    EXPECT_NEAR(mean, q.value(x0, a0), 4.0 * se) << "x0 " << x0;
  }
}

// One action and no drift: x_k − x_0 is N(0, kσ²) wrapped, whose density is a sum of images.
TEST(CircleTruth, BetaEqualsTheWrappedGaussiansDistanceFromUniform) {
  Circle::Options o;
  o.actions = 1;
  o.noise = 0.08;
  o.reward_terms = 3;
  const Circle circle(o);
  const CircleTruth truth(circle, uniform(1), uniform(1));
  for (long k : {1L, 2L, 5L, 20L}) {
    const double s = o.noise * std::sqrt(static_cast<double>(k));
    double tv = 0.0;
    const int M = 20000;
    for (int i = 0; i < M; ++i) {
      const double y = (i + 0.5) / M - 0.5;
      double f = 0.0;
      for (int m = -20; m <= 20; ++m) f += std::exp(-0.5 * (y + m) * (y + m) / (s * s)) / (s * std::sqrt(2.0 * std::numbers::pi));
      tv += 0.5 * std::abs(f - 1.0) / M;
    }
    EXPECT_NEAR(truth.beta(k, 8192), tv, 2e-6) << "lag " << k;
  }
}

// The position alone under the default three drifts: x_k − x_0 is a mixture over the 3^k drift sums
// of N(Σ d, kσ²) wrapped; β_x(k) is its distance from uniform, at most β(k) of (x; a).
TEST(CircleTruth, PositionBetaIsTheDriftMixturesDistanceFromUniform) {
  const Circle circle(Circle::Options{});
  const int na = circle.num_actions();
  const CircleTruth truth(circle, uniform(na), uniform(na));
  std::vector<double> drift;
  for (int a = 0; a < na; ++a) drift.push_back(circle.drift_of(a));
  for (long k : {1L, 2L, 3L}) {
    const double s = circle.options().noise * std::sqrt(static_cast<double>(k));
    std::vector<double> sums{0.0};
    for (long step = 0; step < k; ++step) {
      std::vector<double> next;
      for (double x : sums)
        for (double d : drift) next.push_back(x + d);
      sums = next;
    }
    double tv = 0.0;
    const int M = 20000;
    for (int i = 0; i < M; ++i) {
      const double y = (i + 0.5) / M - 0.5;
      double f = 0.0;
      for (double mu : sums)
        for (int m = -20; m <= 20; ++m)
          f += std::exp(-0.5 * (y - mu + m) * (y - mu + m) / (s * s)) / (s * std::sqrt(2.0 * std::numbers::pi)) / static_cast<double>(sums.size());
      tv += 0.5 * std::abs(f - 1.0) / M;
    }
    EXPECT_NEAR(truth.position_beta(k, 8192), tv, 2e-6) << "lag " << k;
    EXPECT_LE(truth.position_beta(k), truth.beta(k) + 1e-12) << "lag " << k;
  }
}

// With drifts: the characteristic function of x_k − x_0 (what β is computed from) and the binned
// distance from uniform, against simulated chains of the behaviour.
TEST(CircleTruth, BetaAgreesWithSimulation) {
  const Circle circle(other_options());
  const int na = circle.num_actions();
  const CircleTruth truth(circle, uniform(na), uniform(na));
  Rng rng(5);
  std::uniform_int_distribution<int> pick(0, na - 1);
  const long k = 3;
  const int n = 100000, bins = 40;  // per first action a_0: β averages the distance over it
  double tv_hist = 0.0;
  for (int a0 = 0; a0 < na; ++a0) {
    std::vector<double> hist(bins, 0.0);
    std::complex<double> phi1{};
    for (int r = 0; r < n; ++r) {
      State s = State::Constant(1, 0.0);
      for (long t = 0; t < k; ++t) s = circle.transition(s, t == 0 ? a0 : pick(rng), rng).next_state;
      hist[static_cast<size_t>(std::min(bins - 1, static_cast<int>(s(0) * bins)))] += 1.0 / n;
      phi1 += std::polar(1.0, 2.0 * std::numbers::pi * s(0)) / static_cast<double>(n);
    }
    std::complex<double> mu{};
    for (int a = 0; a < na; ++a) mu += truth.multiplier(a, 1) / static_cast<double>(na);
    EXPECT_LT(std::abs(phi1 - truth.multiplier(a0, 1) * std::pow(mu, 2.0)), 5.0 / std::sqrt(n)) << "a0 " << a0;
    for (double h : hist) tv_hist += 0.5 * std::abs(h - 1.0 / bins) / na;
  }
  // Binning can only lower the distance; the histogram's noise adds at most about ½ Σ √(p/n).
  const double noise = 0.5 * bins * std::sqrt(1.0 / bins / n);
  EXPECT_LT(tv_hist, truth.beta(k) + noise);
  EXPECT_GT(tv_hist, 0.9 * truth.beta(k));
  EXPECT_GT(truth.beta(1), truth.beta(2));
  EXPECT_GT(truth.beta(2), truth.beta(8));
}

// c(m) = ‖d(ρ(P^π)^m)/dν‖_{2,ν}: with a uniform ρ every law is uniform and c = √(|A| Σ π²); with one
// action, no drift and one-step episodes (ν = ρ), c(m)² = ∫ f_m² / f_0 with f_m the von Mises density
// convolved with the wrapped N(0, mσ²), here by a direct sum over a grid and the Gaussian's images.
TEST(CircleTruth, ConcentrabilityExactly) {
  Circle::Options o = other_options();
  const Circle flat(o);
  const Vector pi = (Vector(4) << 0.7, 0.1, 0.1, 0.1).finished();
  for (long m : {0L, 1L, 5L}) EXPECT_NEAR(circle_concentrability(flat, pi, m, 20), std::sqrt(4.0 * pi.squaredNorm()), 1e-12);
  o.actions = 1;
  o.init_concentration = 4.0;
  o.init_mean = 0.3;
  const Circle circle(o);
  const int N = 1024;
  Vector f0(N);
  for (int i = 0; i < N; ++i) f0(i) = std::exp(4.0 * std::cos(2.0 * std::numbers::pi * (static_cast<double>(i) / N - 0.3))) / std::cyl_bessel_i(0.0, 4.0);
  for (long m : {0L, 1L, 3L}) {
    Vector fm = f0;
    if (m > 0) {
      const double s = o.noise * std::sqrt(static_cast<double>(m));
      for (int i = 0; i < N; ++i) {
        double v = 0.0;
        for (int k = 0; k < N; ++k) {
          double y = static_cast<double>(i - k) / N, g = 0.0;
          for (int w = -5; w <= 5; ++w) g += std::exp(-0.5 * (y + w) * (y + w) / (s * s)) / (s * std::sqrt(2.0 * std::numbers::pi));
          v += f0(k) * g / N;
        }
        fm(i) = v;
      }
    }
    const double direct = std::sqrt((fm.array().square() / f0.array()).mean());
    EXPECT_NEAR(circle_concentrability(circle, Vector::Ones(1), m, 1), direct, 1e-8 * direct) << "m " << m;
    if (m == 0) {
      EXPECT_NEAR(circle_concentrability(circle, Vector::Ones(1), 0, 1), 1.0, 1e-12);  // μ_0 = ν
    } else {
      EXPECT_GT(circle_concentrability(circle, Vector::Ones(1), m, 1), 1.0);  // μ_m ≠ ν: above 1 (Cauchy-Schwarz)
    }
  }
}

KernelQFunction random_q(const Circle& circle, const StateActionMap& map, const BaseKernel& kernel, int points, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), w(-1.0, 1.0);
  Matrix z(points, map.dim());
  Vector alpha(points);
  for (int i = 0; i < points; ++i) {
    z.row(i) = map(State::Constant(1, u(rng)), i % circle.num_actions()).transpose();
    alpha(i) = 0.05 * w(rng);
  }
  return KernelQFunction(map, kernel, z, alpha, 0.3);
}

TEST(CircleTruth, FourierFormOfQHatIsQHat) {
  const Circle circle(Circle::Options{});
  const StateActionMap map(circle);
  for (const auto& [b, terms, L, tol] : {std::tuple{4.0, 1, 4000L, 1e-9}, {3.0, 200, 100000L, 1e-12}}) {
    const KernelQFunction q = random_q(circle, map, StateActionPeriodic(1, 2, PeriodicKernel(b, terms)), 300, 3);
    const CircleFunction f = fourier_of(q, map, L);
    EXPECT_EQ(f.frequencies(), std::min<long>(L, b == 3.0 ? terms : L));
    for (double x : {0.0, 0.137, 0.5, 0.91})
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.value(x, a), q.value(State::Constant(1, x), a), tol) << "b " << b;
    int N = 256;
    while (N <= 2 * f.frequencies()) N *= 2;
    const Matrix g = on_grid(f, N);  // the inverse FFT at the grid points
    for (int i = 0; i < N; i += N / 16)
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(g(i, a), f.value(static_cast<double>(i) / N, a), 1e-10) << "b " << b;
  }
}

// With law points (sampling.next_state = "expectation") Q̂'s Fourier form carries the step noise's
// factor e^{−2π²σ²j²} on them: it is still Q̂ at every point.
TEST(CircleTruth, FourierFormOfQHatWithLawPointsIsQHat) {
  const Circle circle(Circle::Options{});
  const StateActionMap map(circle, ActionEncoding::index, true);
  const double v = circle.options().noise * circle.options().noise;
  for (const auto& [b, terms] : {std::pair{4.0, 1}, {3.0, 300}}) {
    const BaseKernel kernel = StateActionPeriodic(1, 3, PeriodicKernel(b, terms), v);
    Rng rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0), w(-1.0, 1.0);
    Matrix z(200, map.dim());
    Vector alpha(200);
    for (int i = 0; i < 200; ++i) {
      const State x = State::Constant(1, u(rng));
      z.row(i) = (i % 2 == 0 ? map(x, i % 3) : map.law_point(x, i % 3)).transpose();
      alpha(i) = 0.05 * w(rng);
    }
    const KernelQFunction q(map, kernel, z, alpha, 0.3);
    const CircleFunction f = fourier_of(q, map, 20000);
    for (double x : {0.0, 0.137, 0.5, 0.91})
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.value(x, a), q.value(State::Constant(1, x), a), 1e-6) << "b " << b;
  }
}

// In closed form the frequencies beyond L are summed exactly: the tail at L = 100 is the
// coefficients 100 < j ≤ 50 000 plus the tail at 50 000 (b = 2, whose tail decays only as L^{−3}).
TEST(CircleTruth, FourierTailBeyondLIsExact) {
  const Circle circle(Circle::Options{});
  const StateActionMap map(circle);
  const KernelQFunction q = random_q(circle, map, StateActionPeriodic(1, 2, PeriodicKernel(2.0, 1)), 300, 5);
  const CircleFunction f = fourier_of(q, map, 100), big = fourier_of(q, map, 50000);
  ASSERT_EQ(f.tail2.size(), 3u);
  for (int a = 0; a < 3; ++a) {
    double mid = 0.0;
    for (long j = 101; j <= 50000; ++j) mid += 2.0 * std::norm(big.c[static_cast<size_t>(a)][static_cast<size_t>(j)]);
    EXPECT_NEAR(f.tail2[static_cast<size_t>(a)], mid + big.tail2[static_cast<size_t>(a)], 1e-13) << "a " << a;
    EXPECT_GT(f.tail2[static_cast<size_t>(a)], 1e-9);
    EXPECT_LT(big.tail2[static_cast<size_t>(a)], 1e-3 * f.tail2[static_cast<size_t>(a)]);
  }
}

TEST(CircleTruth, ExactResidualEqualsItsGridQuadrature) {
  const Circle circle(other_options());
  const StateActionMap map(circle);
  const int na = circle.num_actions();
  const KernelQFunction q = random_q(circle, map, StateActionPeriodic(1, 2, PeriodicKernel(4.0, 1)), 200, 9);
  const CircleTruth truth(circle, uniform(na), uniform(na));
  const CircleFunction f = fourier_of(q, map, 2000);
  const double exact = distance2(f, truth.bellman_image(f), uniform(na));
  const CircleGrid grid(circle, 4096);
  Matrix qg(grid.points(), na);
  for (int i = 0; i < grid.points(); ++i) qg.row(i) = q.values(State::Constant(1, grid.x(i))).transpose();
  const Vector v = qg.rowwise().mean();
  double quad = 0.0;
  for (int a = 0; a < na; ++a) quad += (qg.col(a) - grid.reward().col(a) - circle.discount() * grid.apply(a, v)).squaredNorm() / grid.points() / na;
  EXPECT_NEAR(exact, quad, 1e-9 * (1.0 + quad));
  EXPECT_GT(exact, 1e-4);  // a random Q̂ is far from its image
  EXPECT_NEAR(distance2(f, truth.q_pi(), uniform(na)) + 0.0, distance2(truth.q_pi(), f, uniform(na)), 1e-15);
}

TEST(CircleGrid, QStarDominatesAndItsGreedyPolicyAttainsIt) {
  const Circle circle(other_options());
  const int na = circle.num_actions();
  const CircleGrid grid(circle, 1024);
  const Matrix qs = grid.q_star(1e-12);
  Matrix greedy = Matrix::Zero(grid.points(), na);
  for (int i = 0; i < grid.points(); ++i) {
    Index a = 0;
    qs.row(i).maxCoeff(&a);
    greedy(i, a) = 1.0;
  }
  EXPECT_LT((grid.q_of_policy(greedy, 1e-12) - qs).cwiseAbs().maxCoeff(), 1e-9);
  const Matrix qu = grid.q_of_policy(Matrix::Constant(grid.points(), na, 1.0 / na));
  EXPECT_GT((qs - qu).minCoeff(), -1e-9);
  EXPECT_GT((qs - qu).maxCoeff(), 0.01);
  EXPECT_THROW(CircleGrid(circle, 100), std::invalid_argument);
}

}  // namespace
}  // namespace apibrm::theory
