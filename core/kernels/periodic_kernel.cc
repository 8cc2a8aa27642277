#include "core/kernels/periodic_kernel.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/trig_series.h"

namespace apibrm {

namespace {
bool is_even_integer(double b) { return b == std::floor(b) && static_cast<long>(b) % 2 == 0; }

// B_0..B_n by Σ_{m=0}^{n} C(n+1, m) B_m = 0 (n ≤ 16: exact enough in double).
std::vector<double> bernoulli_numbers(int n) {
  std::vector<double> B(static_cast<size_t>(n) + 1, 0.0);
  B[0] = 1.0;
  for (int k = 1; k <= n; ++k) {
    double s = 0.0, c = 1.0;  // c = C(k+1, m)
    for (int m = 0; m < k; ++m) {
      s += c * B[static_cast<size_t>(m)];
      c = c * (k + 1 - m) / (m + 1);
    }
    B[static_cast<size_t>(k)] = -s / (k + 1);
  }
  return B;
}

// The polynomial 2 Σ_j cos(2πjy)/j^{2k} = (−1)^{k+1} (2π)^{2k} B_{2k}(y)/(2k)! on [0, 1], plus 1,
// as coefficients of y⁰, y¹, …: B_n(y) = Σ_m C(n, m) B_m y^{n−m}.
std::vector<double> closed_form_coefficients(int n) {
  const std::vector<double> B = bernoulli_numbers(n);
  double factor = ((n / 2) % 2 == 1 ? 1.0 : -1.0) * std::pow(2.0 * std::numbers::pi, n);
  for (int i = 2; i <= n; ++i) factor /= i;
  std::vector<double> poly(static_cast<size_t>(n) + 1, 0.0);
  double c = 1.0;  // C(n, m)
  for (int m = 0; m <= n; ++m) {
    poly[static_cast<size_t>(n - m)] = factor * c * B[static_cast<size_t>(m)];
    c = c * (n - m) / (m + 1);
  }
  poly[0] += 1.0;
  return poly;
}
long table_nodes(int terms) {
  long g = 1L << 16;
  while (g < 4L * terms) g *= 2;
  return g;
}

// 1 + 2 Σ_{j≤J} j^{−b} cos 2πjy, or h·d/dy of it, on y_i = i/G: G times the inverse DFT of the
// spectrum X_{±j} = j^{−b} (X_0 = 1), or X_{±j} = ±i 2πj j^{−b}/G (J < G/2: no aliasing).
std::vector<double> on_nodes(double b, int terms, long G, bool slope) {
  std::vector<std::complex<double>> X(static_cast<size_t>(G), 0.0), x;
  if (!slope) X[0] = 1.0;
  for (long j = 1; j <= terms; ++j) {
    const double w = std::pow(static_cast<double>(j), -b);
    const double im = 2.0 * std::numbers::pi * static_cast<double>(j) * w / static_cast<double>(G);
    const std::complex<double> c = slope ? std::complex<double>(0.0, im) : std::complex<double>(w, 0.0);
    X[static_cast<size_t>(j)] = c;
    X[static_cast<size_t>(G - j)] = std::conj(c);
  }
  Eigen::FFT<double> fft;
  fft.inv(x, X);
  std::vector<double> out(static_cast<size_t>(G) + 1);
  for (long i = 0; i < G; ++i) out[static_cast<size_t>(i)] = static_cast<double>(G) * x[static_cast<size_t>(i)].real();
  out[static_cast<size_t>(G)] = out[0];
  return out;
}
}  // namespace

PeriodicKernel::PeriodicKernel(double b, int terms) : b_(b), terms_(terms) {
  require(b > 1.0 && b <= 16.0 && std::isfinite(b), "kernel.b", b, "in (1, 16]");
  require(terms >= 1 && terms <= 1000000, "kernel.terms", terms, "an integer in [1, 1e6]");
  if (is_even_integer(b)) {
    bernoulli_ = closed_form_coefficients(static_cast<int>(b));
  } else {
    const long G = table_nodes(terms);
    table_ = std::make_shared<const Table>(Table{on_nodes(b, terms, G, false), on_nodes(b, terms, G, true)});
  }
}

double PeriodicKernel::operator()(double t) const {
  double y = t - std::floor(t);
  if (!closed_form()) {  // cubic Hermite on the node interval holding y
    const long G = static_cast<long>(table_->value.size()) - 1;
    const double u = y * static_cast<double>(G);
    const long i = std::min(static_cast<long>(u), G - 1);
    const double s = u - static_cast<double>(i), s2 = s * s, s3 = s2 * s;
    const size_t a = static_cast<size_t>(i), c = a + 1;
    return (2 * s3 - 3 * s2 + 1) * table_->value[a] + (s3 - 2 * s2 + s) * table_->slope[a] +
           (3 * s2 - 2 * s3) * table_->value[c] + (s3 - s2) * table_->slope[c];
  }
  y = std::min(y, 1.0 - y);  // B_{2k}(1 − y) = B_{2k}(y): the half nearer 0
  double p = 0.0;
  for (size_t m = bernoulli_.size(); m-- > 0;) p = p * y + bernoulli_[m];
  return p;
}

double PeriodicKernel::truncation_bound() const {
  return closed_form() ? 0.0 : 2.0 * std::pow(static_cast<double>(terms_), 1.0 - b_) / (b_ - 1.0);
}

double PeriodicKernel::interpolation_bound() const {
  if (closed_form()) return 0.0;
  double f4 = 0.0;  // 2(2π)⁴ Σ j^{4−b} ≥ max |f⁗|
  for (long j = 1; j <= terms_; ++j) f4 += std::pow(static_cast<double>(j), 4.0 - b_);
  f4 *= 2.0 * std::pow(2.0 * std::numbers::pi, 4);
  const double h = 1.0 / static_cast<double>(table_->value.size() - 1);
  return std::pow(h, 4) / 384.0 * f4;
}

double PeriodicKernel::series(double b, long terms, double t) {
  std::vector<double> w(static_cast<size_t>(terms));
  for (long j = 1; j <= terms; ++j) w[static_cast<size_t>(j - 1)] = 2.0 * std::pow(static_cast<double>(j), -b);
  return 1.0 + trig_series(w.data(), nullptr, terms, t);
}

std::vector<double> PeriodicKernel::smoothed_weights(double w) const {
  require(w > 0.0 && std::isfinite(w), "sampling.next_state = \"expectation\": the law's variance", w, "> 0 and finite");
  const double c = 2.0 * std::numbers::pi * std::numbers::pi * w;
  const long cap = closed_form() ? 1000000 : terms_;
  std::vector<double> out;
  for (long j = 1; j <= cap; ++j) {
    const double jd = static_cast<double>(j), g = std::exp(-c * jd * jd);
    // the rest after j − 1 is at most 2 e^{−c j²} / (1 − e^{−2cj}) (ratios e^{−c(2i+1)} ≤ e^{−2cj})
    if (2.0 * g / (1.0 - std::exp(-2.0 * c * jd)) < 1e-17) break;
    out.push_back(2.0 * std::pow(jd, -b_) * g);
  }
  return out;
}

StateActionPeriodic::StateActionPeriodic(int state_dim, int dim, PeriodicKernel k, double law_variance)
    : state_dim_(state_dim), dim_(dim), k_(std::move(k)), law_variance_(law_variance) {
  const int law = law_points() ? 1 : 0;
  if (state_dim < 1 || dim <= state_dim + law)
    throw ConfigError("kernel.type = \"periodic\": z = (phi(s), psi(a)) needs at least one state and one action component");
  require(law_variance >= 0.0 && std::isfinite(law_variance), "sampling.next_state = \"expectation\": the law's variance", law_variance,
          ">= 0 and finite");
  if (law_points()) {
    smooth1_ = k_.smoothed_weights(law_variance);
    smooth2_ = k_.smoothed_weights(2.0 * law_variance);
  }
}

double StateActionPeriodic::smoothed(double t, int m) const {
  if (m == 0) return k_(t);
  const std::vector<double>& w = m == 1 ? smooth1_ : smooth2_;
  if (m < 0 || m > 2 || !law_points()) throw std::invalid_argument("StateActionPeriodic: a law point without law_variance");
  return 1.0 + trig_series(w.data(), nullptr, static_cast<long>(w.size()), t);
}

double StateActionPeriodic::operator()(const Eigen::Ref<const Vector>& z1, const Eigen::Ref<const Vector>& z2) const {
  const int action_end = law_points() ? dim_ - 1 : dim_;
  for (int i = state_dim_; i < action_end; ++i)
    if (z1(i) != z2(i)) return 0.0;
  const int m = law_points() ? static_cast<int>(z1(dim_ - 1) + z2(dim_ - 1)) : 0;
  double v = 1.0;
  for (int i = 0; i < state_dim_; ++i) v *= smoothed(z1(i) - z2(i), m);
  return v;
}

void StateActionPeriodic::row(const Eigen::Ref<const Vector>& z, const Matrix& points, Eigen::Ref<Vector> out) const {
  for (Index u = 0; u < points.rows(); ++u) out(u) = (*this)(z, points.row(u).transpose());
}

}  // namespace apibrm
