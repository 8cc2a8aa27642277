#include "core/svr/problem.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace apibrm::svr {

void Problem::validate() const {
  const Index n = size();
  if (n == 0) throw ConfigError("svr: empty data set: at least one sample is needed");
  if (box.size() != n) throw ConfigError("svr: box bounds C_t must have one entry per sample");
  if (bias_coef.size() != n) throw ConfigError("svr: bias coefficients c_t must have one entry per sample");
  settings.validate();
  for (Index t = 0; t < n; ++t) {
    require(std::isfinite(target(t)), "svr target[" + std::to_string(t) + "]", target(t), "finite");
    require(box(t) > 0.0 && std::isfinite(box(t)), "svr.C (sample " + std::to_string(t) + ")", box(t), "> 0 and finite");
    require(bias_coef(t) > 0.0 && std::isfinite(bias_coef(t)), "svr bias coefficient c[" + std::to_string(t) + "]",
            bias_coef(t), "> 0");
  }
}

Problem Problem::uniform(Vector target, double C, double epsilon, bool use_bias) {
  Problem p;
  const Index n = target.size();
  p.target = std::move(target);
  p.bias_coef = Vector::Ones(n);
  p.box = Vector::Constant(n, C);
  p.settings.epsilon = epsilon;
  p.settings.use_bias = use_bias;
  require(C > 0.0 && std::isfinite(C), "svr.C", C, "> 0 and finite");
  return p;
}

}  // namespace apibrm::svr
