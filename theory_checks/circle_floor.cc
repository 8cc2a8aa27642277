#include "theory_checks/circle_floor.h"

#include <boost/math/special_functions/erf.hpp>

#include <cmath>
#include <stdexcept>

#include "config/learner_options.h"
#include "config/setup.h"
#include "core/error.h"
#include "core/rl/api_brm.h"
#include "core/text.h"
#include "theory_checks/circle_rate.h"

namespace apibrm::theory {

namespace {
Dataset quadrature_data(const Circle& circle, int states, int nodes) {
  Dataset d;
  for (int i = 0; i < states; ++i) {
    const State x = State::Constant(1, (i + 0.5) / states);
    for (int a = 0; a < circle.num_actions(); ++a)
      for (int m = 0; m < nodes; ++m) {
        const double z = std::sqrt(2.0) * boost::math::erf_inv(2.0 * (m + 0.5) / nodes - 1.0);
        double y = x(0) + circle.drift_of(a) + circle.options().noise * z;
        y -= std::floor(y);
        d.push_back(Transition{x, a, circle.reward(x(0), a), State::Constant(1, y >= 1.0 ? 0.0 : y), false});
      }
  }
  return d;
}
}  // namespace

std::vector<FloorRow> circle_floor(const Config& config, long n, int states, int nodes) {
  if (n < 1 || states < 8 || nodes < 2) throw std::invalid_argument("circle_floor: n >= 1, states >= 8, nodes >= 2");
  Config sampled = config, exact = config;
  sampled.set("api.iterations=1");
  exact.set("api.iterations=1");
  sampled.set("sampling.next_state=sampled");
  exact.set("sampling.next_state=expectation");
  std::vector<FloorRow> rows;
  for (const auto& [name, c, m] : {std::tuple{"one sample", &sampled, nodes}, {"expectation", &exact, 1}}) {
    const Setup setup = make_setup(*c);
    const std::optional<CircleReference> ref = circle_reference(setup);
    if (!ref) throw ConfigError("kernel.type: the floor needs the circle with kernel.type = \"periodic\"");
    const auto& circle = dynamic_cast<const Circle&>(*setup.domain);
    const Dataset data = quadrature_data(circle, states, m);  // "expectation": one (ignored) s′ per (x_i, a)
    const double lambda = std::pow(1.0 / (static_cast<double>(n) * ref->h_norm2), 1.0 / (1.0 + 2.0 * ref->alpha));
    const double C = 1.0 / (2.0 * static_cast<double>(data.size()) * lambda);  // every quadrature sample has weight 1/|data|
    Config ci = *c;
    ci.set("svr.C=" + fmt(C));
    ci.set("api.formulation=per_transition");
    const ApiBrmResult res = offline_api_brm(data, *setup.map, *setup.kernel, circle.discount(), api_options(ci, false));
    const CircleMeasure meas = circle_measure(*ref, setup, res);
    rows.push_back({name, n, lambda, C, meas.residual, meas.q_error});
  }
  return rows;
}

}  // namespace apibrm::theory
