#include "theory_checks/mixing_rate_test.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

MixingRateTest test_mixing_rate(const std::vector<Vector>& replicates, const Vector& world, const Vector& beta, const MixingRateNull& null) {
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
  t.statistic = -std::numeric_limits<double>::infinity();
  for (Index a = 0; a < L; ++a) {
    const double bound = null.beta0 * std::exp(-null.b * std::pow(static_cast<double>(a + 1), null.kappa));
    if (const double z = (beta(a) - bound) / sd(a); z > t.statistic) t.statistic = z, t.worst_lag = static_cast<int>(a + 1);
  }
  long above = 0;
  for (const Vector& r : replicates) above += ((r - world).cwiseQuotient(sd).maxCoeff() >= t.statistic);
  t.p_value = static_cast<double>(1 + above) / static_cast<double>(1 + replicates.size());
  return t;
}

}  // namespace apibrm::theory
