#include "theory_checks/mixing_rate_test.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <stdexcept>
#include <tuple>

#include "core/error.h"
#include "core/text.h"

namespace apibrm::theory {

MixingRateNull parse_mixing_rate_null(const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 3) throw ConfigError("--test-rate " + text + ": needs B0,B,KAPPA (H0: beta(a) <= B0 exp(-B a^KAPPA))");
  std::vector<double> v;
  for (const std::string& p : parts) {
    char* end = nullptr;
    const double x = std::strtod(p.c_str(), &end);
    if (p.empty() || end != p.c_str() + p.size() || !std::isfinite(x)) throw ConfigError("--test-rate " + text + ": '" + p + "' is not a number");
    v.push_back(x);
  }
  if (!(v[0] > 0) || !(v[1] >= 0) || !(v[2] > 0))
    throw ConfigError("--test-rate " + text + ": needs B0 > 0, B >= 0 and KAPPA > 0");
  return {v[0], v[1], v[2]};
}

namespace {
// T(b) = max_a (β̂(a) − β₀ exp(−b a^κ)) / s_a and its lag.
std::pair<double, int> max_t(const Vector& beta, const Vector& sd, double beta0, double b, double kappa) {
  std::pair<double, int> out{-std::numeric_limits<double>::infinity(), 0};
  for (Index a = 0; a < beta.size(); ++a) {
    const double bound = beta0 * std::exp(-b * std::pow(static_cast<double>(a + 1), kappa));
    if (const double z = (beta(a) - bound) / sd(a); z > out.first) out = {z, static_cast<int>(a + 1)};
  }
  return out;
}

// The largest b with T(b) ≤ c (T increasing in b).
double largest_accepted_rate(const Vector& beta, const Vector& sd, double beta0, double kappa, double c) {
  if (max_t(beta, sd, beta0, 0.0, kappa).first > c) return 0.0;
  if ((beta.array() / sd.array()).maxCoeff() <= c) return std::numeric_limits<double>::infinity();
  double lo = 0.0, hi = 1.0;
  while (max_t(beta, sd, beta0, hi, kappa).first <= c) lo = hi, hi *= 2.0;
  for (int k = 0; k < 100 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (max_t(beta, sd, beta0, mid, kappa).first <= c ? lo : hi) = mid;
  }
  return lo;
}
}  // namespace

MixingRateTest test_mixing_rate(const std::vector<Vector>& replicates, const Vector& world, const Vector& beta, const MixingRateNull& null,
                                double level) {
  if (replicates.empty() || world.size() != beta.size()) throw std::invalid_argument("test_mixing_rate: replicates and one world per lag");
  const Index L = beta.size();
  Vector mean = Vector::Zero(L), sd = Vector::Zero(L);
  for (const Vector& r : replicates) mean += r;
  mean /= static_cast<double>(replicates.size());
  for (const Vector& r : replicates) sd += (r - mean).cwiseAbs2();
  sd = (sd / std::max<double>(1.0, static_cast<double>(replicates.size()) - 1.0)).cwiseSqrt().cwiseMax(1e-12);
  MixingRateTest t;
  t.run = true;
  t.null = null;
  // The bias-corrected estimate against the replicates centred at their mean: at every lag the
  // bootstrap's bias (mean − world) is removed from both sides, so the maximum is not taken over lags
  // whose noise bias differs (which on AR(1) made the largest-bias lag set the critical value).
  const Vector corrected = beta - (mean - world);
  std::tie(t.statistic, t.worst_lag) = max_t(corrected, sd, null.beta0, null.b, null.kappa);
  std::vector<double> star;
  for (const Vector& r : replicates) star.push_back((r - mean).cwiseQuotient(sd).maxCoeff());
  long above = 0;
  for (double s : star) above += s >= t.statistic;
  t.p_value = static_cast<double>(1 + above) / static_cast<double>(1 + replicates.size());
  // c: the smallest statistic the test rejects, p < 1 − level ⇔ #{T* ≥ T} < (1 − level)(1 + R) − 1.
  std::sort(star.begin(), star.end(), std::greater<double>());
  const long k = static_cast<long>(std::ceil((1.0 - level) * static_cast<double>(1 + star.size()) - 1.0));  // rejections allow k − 1 above
  const double c = k >= 1 && k <= static_cast<long>(star.size()) ? star[static_cast<size_t>(k - 1)] : std::numeric_limits<double>::infinity();
  t.rate_upper = largest_accepted_rate(corrected, sd, null.beta0, null.kappa, c);
  return t;
}

}  // namespace apibrm::theory
